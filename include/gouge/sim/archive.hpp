#pragma once
/// @file
/// The checkpoint visitation protocol and an in-memory archive pair implementing it.
///
/// A checkpointable type has `template <class Archive> void serialize(Archive& ar)` that calls
/// `ar(name, value)` for every piece of state, where value is an arithmetic or enum scalar or a
/// std::vector of a trivially copyable type. The same function writes (the archive reads the
/// values) and restores (the archive overwrites them). File archives (gouge::io) follow the same
/// protocol; MemoryWriter/MemoryReader serve tests and in-process snapshots.

#include <cstddef>
#include <cstdint>
#include <cstring>
#include <stdexcept>
#include <string>
#include <string_view>
#include <type_traits>
#include <vector>

namespace gouge {

/// Records every visited value as bytes, with its name and size.
class MemoryWriter {
 public:
  template <class T>
    requires std::is_trivially_copyable_v<T>
  void operator()(std::string_view name, const T& value) {
    header(name, sizeof(T));
    append(&value, sizeof(T));
  }
  template <class T>
    requires std::is_trivially_copyable_v<T>
  void operator()(std::string_view name, const std::vector<T>& values) {
    header(name, values.size() * sizeof(T));
    append(values.data(), values.size() * sizeof(T));
  }
  /// The bytes written so far.
  [[nodiscard]] const std::vector<std::byte>& bytes() const noexcept { return bytes_; }

 private:
  void header(std::string_view name, std::size_t size) {
    const std::uint64_t n = name.size(), s = size;
    append(&n, sizeof n);
    append(name.data(), name.size());
    append(&s, sizeof s);
  }
  void append(const void* p, std::size_t n) {
    const auto* b = static_cast<const std::byte*>(p);
    bytes_.insert(bytes_.end(), b, b + n);
  }
  std::vector<std::byte> bytes_;
};

/// Restores values from MemoryWriter bytes; throws std::runtime_error naming the entry on a
/// name mismatch, a size mismatch of a scalar or truncated data.
class MemoryReader {
 public:
  explicit MemoryReader(const std::vector<std::byte>& bytes) : bytes_(bytes) {}

  template <class T>
    requires std::is_trivially_copyable_v<T>
  void operator()(std::string_view name, T& value) {
    const std::size_t size = header(name);
    if (size != sizeof(T))
      throw std::runtime_error("checkpoint entry '" + std::string(name) + "' has " + std::to_string(size) +
                               " bytes, expected " + std::to_string(sizeof(T)));
    take(&value, size, name);
  }
  template <class T>
    requires std::is_trivially_copyable_v<T>
  void operator()(std::string_view name, std::vector<T>& values) {
    const std::size_t size = header(name);
    if (size % sizeof(T) != 0)
      throw std::runtime_error("checkpoint entry '" + std::string(name) + "' is not a whole number of elements");
    if (size > bytes_.size() - pos_)  // before allocating: a stored size may be anything
      throw std::runtime_error("checkpoint truncated in entry '" + std::string(name) + "'");
    values.resize(size / sizeof(T));
    take(values.data(), size, name);
  }
  /// True when every byte was read.
  [[nodiscard]] bool done() const noexcept { return pos_ == bytes_.size(); }

 private:
  std::size_t header(std::string_view name) {
    std::uint64_t n = 0, s = 0;
    take(&n, sizeof n, name);
    if (n > bytes_.size() - pos_) throw std::runtime_error("checkpoint truncated in entry '" + std::string(name) + "'");
    std::string stored(n, '\0');
    take(stored.data(), stored.size(), name);
    if (stored != name)
      throw std::runtime_error("checkpoint entry '" + stored + "' found where '" + std::string(name) + "' was expected");
    take(&s, sizeof s, name);
    return s;
  }
  void take(void* p, std::size_t n, std::string_view name) {
    if (n > bytes_.size() - pos_)
      throw std::runtime_error("checkpoint truncated in entry '" + std::string(name) + "'");
    if (n > 0) std::memcpy(p, bytes_.data() + pos_, n);
    pos_ += n;
  }
  const std::vector<std::byte>& bytes_;
  std::size_t pos_ = 0;
};

}  // namespace gouge
