// Binary archive container: magic, byte-order mark, kind, version, size, checksum, payload.
#include <gouge/io/archive.hpp>
#include <gouge/io/files.hpp>

#include <fmt/format.h>

#include <bit>
#include <fstream>
#include <iterator>

namespace gouge::io {

namespace {
constexpr std::array<char, 8> magic{'G', 'O', 'U', 'G', 'E', 'A', 'R', 'C'};
constexpr std::uint32_t byte_order_mark = 0x01020304U;
constexpr std::uint32_t container_version = 1;
static_assert(std::endian::native == std::endian::little, "gouge archives assume a little-endian host");

void put(std::vector<std::byte>& out, const void* data, std::size_t size) {
  const auto* p = static_cast<const std::byte*>(data);
  out.insert(out.end(), p, p + size);
}
}  // namespace

std::uint64_t fnv1a64(std::span<const std::byte> bytes) noexcept {
  std::uint64_t h = 14695981039346656037ULL;
  for (std::byte b : bytes) {
    h ^= static_cast<std::uint64_t>(b);
    h *= 1099511628211ULL;
  }
  return h;
}

BinaryWriter::BinaryWriter(std::string_view kind, std::uint32_t version) : kind_(kind), version_(version) {}

void BinaryWriter::raw(const void* data, std::size_t size) { put(payload_, data, size); }

std::vector<std::byte> BinaryWriter::bytes() const {
  std::vector<std::byte> out;
  out.reserve(payload_.size() + 64 + kind_.size());
  const auto kind_size = static_cast<std::uint32_t>(kind_.size());
  const std::uint64_t size = payload_.size();
  const std::uint64_t sum = fnv1a64(payload_);
  put(out, magic.data(), magic.size());
  put(out, &byte_order_mark, 4);
  put(out, &container_version, 4);
  put(out, &kind_size, 4);
  put(out, kind_.data(), kind_.size());
  put(out, &version_, 4);
  put(out, &size, 8);
  put(out, &sum, 8);
  out.insert(out.end(), payload_.begin(), payload_.end());
  return out;
}

void BinaryWriter::commit(const std::filesystem::path& path) const { write_file_atomic(path, bytes()); }

BinaryReader::BinaryReader(const std::filesystem::path& path, std::string_view kind, std::uint32_t version)
    : BinaryReader(
          [&] {
            std::ifstream in(path, std::ios::binary);
            if (!in) throw ArchiveError(fmt::format("{}: cannot open the checkpoint for reading", path.string()));
            std::vector<char> chars((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
            if (in.bad()) throw ArchiveError(fmt::format("{}: read error", path.string()));
            std::vector<std::byte> bytes(chars.size());
            std::memcpy(bytes.data(), chars.data(), chars.size());
            return bytes;
          }(),
          path.string(), kind, version) {}

BinaryReader::BinaryReader(std::vector<std::byte> bytes, std::string name, std::string_view kind, std::uint32_t version)
    : name_(std::move(name)), bytes_(std::move(bytes)) {
  auto header = [&](void* out, std::size_t size, std::string_view what) {
    if (bytes_.size() - pos_ < size) {
      fail(fmt::format("truncated: the file ends inside the header ({}; {} bytes)", what, bytes_.size()));
    }
    std::memcpy(out, bytes_.data() + pos_, size);
    pos_ += size;
  };
  std::array<char, 8> m{};
  header(m.data(), m.size(), "magic");
  if (m != magic) fail("not a gouge archive (bad magic)");
  std::uint32_t bom = 0;
  std::uint32_t container = 0;
  std::uint32_t kind_size = 0;
  header(&bom, 4, "byte order");
  if (bom != byte_order_mark) fail("written with another byte order");
  header(&container, 4, "container version");
  if (container != container_version) {
    fail(fmt::format("archive container version {}, this program reads version {}", container, container_version));
  }
  header(&kind_size, 4, "kind");
  if (kind_size > 256) fail("corrupt header (kind name too long)");
  std::string file_kind(kind_size, '\0');
  header(file_kind.data(), kind_size, "kind");
  if (file_kind != kind) fail(fmt::format("is a \"{}\" archive, expected \"{}\"", file_kind, kind));
  std::uint32_t file_version = 0;
  std::uint64_t size = 0;
  std::uint64_t sum = 0;
  header(&file_version, 4, "version");
  if (file_version != version) {
    fail(fmt::format("\"{}\" version {}, this program reads version {}", kind, file_version, version));
  }
  header(&size, 8, "payload size");
  header(&sum, 8, "checksum");
  if (bytes_.size() - pos_ != size) {
    fail(fmt::format("truncated or padded: the header announces {} payload bytes, the file holds {}", size,
                     bytes_.size() - pos_));
  }
  if (fnv1a64(std::span(bytes_).subspan(pos_)) != sum) fail("checksum mismatch: the file is corrupt");
}

void BinaryReader::raw(void* data, std::size_t size) {
  if (bytes_.size() - pos_ < size) {
    fail(
        fmt::format("the payload ends early: {} bytes wanted at offset {}, {} left (written by another program "
                    "version?)",
                    size, pos_, bytes_.size() - pos_));
  }
  if (size > 0) std::memcpy(data, bytes_.data() + pos_, size);
  pos_ += size;
}

std::size_t BinaryReader::checked_count(std::uint64_t n, std::size_t min_element_size) const {
  if (n > (bytes_.size() - pos_) / std::max<std::size_t>(min_element_size, 1)) {
    fail(fmt::format("a stored count of {} exceeds the {} bytes left", n, bytes_.size() - pos_));
  }
  return n;
}

void BinaryReader::finish() const {
  if (pos_ != bytes_.size()) fail(fmt::format("{} payload bytes left unread", bytes_.size() - pos_));
}

void BinaryReader::expect_name(std::string_view name) {
  std::uint32_t n = 0;
  raw(&n, sizeof n);
  std::string stored(checked_count(n, 1), '\0');
  raw(stored.data(), stored.size());
  if (stored != name) fail(fmt::format("entry \"{}\" found where \"{}\" was expected", stored, name));
  entry_ = name;
}

void BinaryReader::fail(std::string_view message) const {
  throw ArchiveError(entry_.empty() ? fmt::format("{}: {}", name_, message)
                                    : fmt::format("{}: entry \"{}\": {}", name_, entry_, message));
}

}  // namespace gouge::io
