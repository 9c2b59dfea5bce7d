// Atomic writes (POSIX: open O_EXCL, write, fsync, rename).
#include <gouge/io/files.hpp>

#include <fmt/format.h>

#include <array>
#include <atomic>
#include <cerrno>
#include <cstring>
#include <fstream>
#include <sstream>
#include <system_error>

#include <fcntl.h>
#include <unistd.h>

namespace gouge::io {
namespace fs = std::filesystem;

namespace {

std::string errno_text(int err) { return std::generic_category().message(err); }

/// Closes a descriptor and removes a temporary file unless released.
struct TempFile {
  fs::path path;
  int fd = -1;
  bool keep = false;
  ~TempFile() {
    if (fd >= 0) ::close(fd);
    if (!keep) {
      std::error_code ignored;
      fs::remove(path, ignored);
    }
  }
};

}  // namespace

fs::path unique_temp_name(const fs::path& target) {
  static std::atomic<unsigned> counter{0};
  return fs::path(target).concat(fmt::format(".tmp.{}.{}", ::getpid(), counter++));
}

void write_file_atomic(const fs::path& path, std::span<const std::byte> content) {
  TempFile tmp{unique_temp_name(path)};
  tmp.fd = ::open(tmp.path.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0644);
  if (tmp.fd < 0)
    throw IoError(fmt::format("{}: cannot create a temporary file: {}", path.string(), errno_text(errno)));
  const auto* data = reinterpret_cast<const char*>(content.data());
  std::size_t left = content.size();
  while (left > 0) {
    const ssize_t n = ::write(tmp.fd, data, left);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) throw IoError(fmt::format("{}: write failed: {}", path.string(), errno_text(errno)));
    data += n;
    left -= static_cast<std::size_t>(n);
  }
  if (::fsync(tmp.fd) != 0) throw IoError(fmt::format("{}: fsync failed: {}", path.string(), errno_text(errno)));
  const int fd = tmp.fd;
  tmp.fd = -1;
  if (::close(fd) != 0) throw IoError(fmt::format("{}: close failed: {}", path.string(), errno_text(errno)));
  if (::rename(tmp.path.c_str(), path.c_str()) != 0) {
    throw IoError(fmt::format("{}: cannot replace the file: {}", path.string(), errno_text(errno)));
  }
  tmp.keep = true;
}

void write_file_atomic(const fs::path& path, std::string_view content) {
  write_file_atomic(path, std::as_bytes(std::span(content.data(), content.size())));
}

std::string read_file(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw IoError(fmt::format("{}: cannot open for reading: {}", path.string(), errno_text(errno)));
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad()) throw IoError(fmt::format("{}: read error", path.string()));
  return text.str();
}

}  // namespace gouge::io
