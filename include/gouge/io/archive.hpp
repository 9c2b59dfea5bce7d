#pragma once
/// @file
/// Exact binary archives for checkpoints: every value stored bit for bit (little-endian host
/// layout), a header with a magic, a format name and version, the payload size and a 64-bit
/// FNV-1a checksum. One visitation function serves both directions:
///
/// @code
/// struct State {
///     double time; std::vector<double> x; std::string name;
///     template <class Archive> void serialize(Archive& ar) { ar(time, x, name); }
/// };
/// gouge::io::BinaryWriter w("gouge-shear checkpoint", 1);  w(state);  w.commit(path);
/// gouge::io::BinaryReader r(path, "gouge-shear checkpoint", 1); r(state); r.finish();
/// @endcode
///
/// Entries may be named, as in the simulation's protocol (Simulation::serialize): `ar("sim.step", step)`
/// stores the name before the value, and reading checks it, so that a checkpoint of another layout
/// is refused with the name of the first entry that differs. A call with exactly two arguments of
/// which the first is a string literal, `const char*` or `std::string_view` is a named entry;
/// anything else is a list of values.
///
/// Supported: arithmetic types, enums and other trivially copyable types (raw bytes),
/// std::string, std::vector<T>, std::array<T, N>, std::pair, fixed-size Eigen matrices,
/// std::mersenne_twister_engine (through its standard text form), and any type with a member
/// `serialize(Archive&)` or a free `serialize(Archive&, T&)` found by ADL.

#include <Eigen/Core>

#include <array>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <random>
#include <span>
#include <sstream>
#include <stdexcept>
#include <string>
#include <string_view>
#include <tuple>
#include <type_traits>
#include <utility>
#include <vector>

namespace gouge::io {

/// A checkpoint that cannot be read: missing, truncated, corrupt, of another kind or version.
/// `what()` names the file.
class ArchiveError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// 64-bit FNV-1a hash of a byte range (the archive checksum).
[[nodiscard]] std::uint64_t fnv1a64(std::span<const std::byte> bytes) noexcept;

class BinaryWriter;
class BinaryReader;

namespace detail {
template <class Ar, class T>
concept MemberSerializable = requires(Ar& ar, T& t) {
  t.serialize(ar);
};
template <class Ar, class T>
concept FreeSerializable = requires(Ar& ar, T& t) {
  serialize(ar, t);
};
/// A string literal, `const char*` or `std::string_view` naming an entry.
template <class T>
concept EntryName = std::is_same_v < std::decay_t<T>,
const char* > || std::is_same_v<std::decay_t<T>, char*> || std::is_same_v<std::remove_cvref_t<T>, std::string_view>;
/// `ar(name, value)`: two arguments, the first a name.
template <class... T>
concept NamedEntry = sizeof...(T) == 2 && EntryName<std::tuple_element_t<0, std::tuple<T...>>>;

template <class T>
struct IsVector : std::false_type {};
template <class T, class A>
struct IsVector<std::vector<T, A>> : std::true_type {};
template <class T>
struct IsStdArray : std::false_type {};
template <class T, std::size_t N>
struct IsStdArray<std::array<T, N>> : std::true_type {};
template <class T>
struct IsPair : std::false_type {};
template <class A, class B>
struct IsPair<std::pair<A, B>> : std::true_type {};
template <class T>
struct IsMersenne : std::false_type {};
template <class U, std::size_t W, std::size_t N, std::size_t M, std::size_t R, U A, std::size_t Us, U D, std::size_t S,
          U B, std::size_t T, U C, std::size_t L, U F>
struct IsMersenne<std::mersenne_twister_engine<U, W, N, M, R, A, Us, D, S, B, T, C, L, F>> : std::true_type {};
template <class T>
concept FixedEigen = std::is_base_of_v<Eigen::PlainObjectBase<T>, T> && T::SizeAtCompileTime != Eigen::Dynamic;

/// The fewest bytes that one stored T takes: a lower bound by which a stored element count is
/// checked against the bytes left before a container is allocated. A type with its own
/// serialize() counts as 1 byte (it may store little).
template <class Ar, class T>
constexpr std::size_t min_stored_size() {
  if constexpr (MemberSerializable<Ar, T> || FreeSerializable<Ar, T>) {
    return 1;
  } else if constexpr (std::is_same_v<T, std::string> || IsVector<T>::value || IsMersenne<T>::value) {
    return sizeof(std::uint64_t);  // the count
  } else if constexpr (IsStdArray<T>::value) {
    return std::tuple_size_v<T> * min_stored_size<Ar, typename T::value_type>();
  } else if constexpr (IsPair<T>::value) {
    return min_stored_size<Ar, typename T::first_type>() + min_stored_size<Ar, typename T::second_type>();
  } else if constexpr (FixedEigen<T>) {
    return sizeof(typename T::Scalar) * static_cast<std::size_t>(T::SizeAtCompileTime);
  } else {
    return sizeof(T);
  }
}

/// Dispatch of one value for either archive (`Ar::reading` tells the direction).
template <class Ar, class T>
void visit(Ar& ar, T& x) {
  if constexpr (MemberSerializable<Ar, T>) {
    x.serialize(ar);
  } else if constexpr (FreeSerializable<Ar, T>) {
    serialize(ar, x);
  } else if constexpr (std::is_same_v<T, std::string>) {
    std::uint64_t n = x.size();
    ar.raw(&n, sizeof n);
    if constexpr (Ar::reading) x.resize(ar.checked_count(n, 1));
    ar.raw(x.data(), x.size());
  } else if constexpr (IsVector<T>::value) {
    using E = typename T::value_type;
    std::uint64_t n = x.size();
    ar.raw(&n, sizeof n);
    if constexpr (Ar::reading) x.resize(ar.checked_count(n, min_stored_size<Ar, E>()));
    if constexpr (std::is_trivially_copyable_v<E> && !std::is_same_v<E, bool> && !MemberSerializable<Ar, E> &&
                  !FreeSerializable<Ar, E>) {
      ar.raw(x.data(), x.size() * sizeof(E));
    } else {
      if constexpr (std::is_same_v<E, bool>) {
        for (auto&& e : x) {  // std::vector<bool> hands out proxies
          bool b = e;
          visit(ar, b);
          e = b;
        }
      } else {
        for (E& e : x) visit(ar, e);
      }
    }
  } else if constexpr (IsStdArray<T>::value) {
    for (auto& e : x) visit(ar, e);
  } else if constexpr (IsPair<T>::value) {
    visit(ar, x.first);
    visit(ar, x.second);
  } else if constexpr (FixedEigen<T>) {
    ar.raw(x.data(), sizeof(typename T::Scalar) * static_cast<std::size_t>(T::SizeAtCompileTime));
  } else if constexpr (IsMersenne<T>::value) {
    std::string state;
    if constexpr (!Ar::reading) {
      std::ostringstream out;
      out << x;
      state = out.str();
    }
    visit(ar, state);
    if constexpr (Ar::reading) {
      std::istringstream in(state);
      in >> x;
      if (!in) ar.fail("random engine state does not parse");
    }
  } else {
    static_assert(std::is_trivially_copyable_v<T> && !std::is_pointer_v<T>,
                  "archive: give this type a serialize(Archive&) member");
    ar.raw(&x, sizeof x);
  }
}
}  // namespace detail

/// Collects values in memory, then writes them with header and checksum atomically.
class BinaryWriter {
 public:
  /// Direction tag for visitation code.
  static constexpr bool reading = false;

  /// `kind` names the format (e.g. "gouge-shear checkpoint"); `version` its layout version.
  BinaryWriter(std::string_view kind, std::uint32_t version);

  /// Appends the values in order. Values are not changed (the const is cast away only so that one
  /// non-const `serialize` serves both directions).
  template <class... T>
  BinaryWriter& operator()(const T&... values) {
    if constexpr (detail::NamedEntry<T...>) {
      write_entry(values...);
    } else {
      (detail::visit(*this, const_cast<T&>(values)), ...);
    }
    return *this;
  }

  /// The payload so far (without header).
  [[nodiscard]] std::span<const std::byte> payload() const noexcept { return payload_; }

  /// Header + payload as they go to the file.
  [[nodiscard]] std::vector<std::byte> bytes() const;

  /// Writes bytes() to `path` atomically (temporary file + rename). Throws IoError.
  void commit(const std::filesystem::path& path) const;

  /// Raw bytes (used by the visitation).
  void raw(const void* data, std::size_t size);

 private:
  template <class T>
  void write_entry(std::string_view name, const T& value) {
    const auto n = static_cast<std::uint32_t>(name.size());
    raw(&n, sizeof n);
    raw(name.data(), name.size());
    detail::visit(*this, const_cast<T&>(value));
  }

  std::string kind_;
  std::uint32_t version_;
  std::vector<std::byte> payload_;
};

/// Reads and verifies an archive file, then hands out its values in the order written.
class BinaryReader {
 public:
  /// Direction tag for visitation code.
  static constexpr bool reading = true;

  /// Loads `path` and checks magic, byte order, kind, version, size and checksum. Throws
  /// ArchiveError naming the file and what is wrong.
  BinaryReader(const std::filesystem::path& path, std::string_view kind, std::uint32_t version);

  /// Same checks on bytes in memory; `name` stands for the file in messages.
  BinaryReader(std::vector<std::byte> bytes, std::string name, std::string_view kind, std::uint32_t version);

  /// Reads the values in order (a named entry checks its name first). Throws ArchiveError when
  /// the payload ends early or a name differs.
  template <class... T>
  BinaryReader& operator()(T&&... values) {
    if constexpr (detail::NamedEntry<T...>) {
      read_entry(values...);
    } else {
      (detail::visit(*this, values), ...);
    }
    return *this;
  }

  /// Throws ArchiveError unless every payload byte has been read.
  void finish() const;

  /// Raw bytes (used by the visitation).
  void raw(void* data, std::size_t size);
  /// A stored element count, checked against the bytes left (no huge allocation on corrupt input).
  [[nodiscard]] std::size_t checked_count(std::uint64_t n, std::size_t min_element_size) const;
  /// Throws ArchiveError "NAME: MESSAGE".
  [[noreturn]] void fail(std::string_view message) const;

 private:
  template <class T>
  void read_entry(std::string_view name, T& value) {
    expect_name(name);
    detail::visit(*this, value);
    entry_ = {};
  }
  void expect_name(std::string_view name);

  std::string name_;
  std::string_view entry_;  ///< the named entry being read, for messages
  std::vector<std::byte> bytes_;
  std::size_t pos_ = 0;  ///< read cursor in bytes_
};

}  // namespace gouge::io
