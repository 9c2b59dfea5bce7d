#pragma once
/// @file
/// Atomic file writes: a file is either absent, its old version, or
/// complete, never half-written (temporary file in the same directory, fsync, rename).

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <span>
#include <stdexcept>
#include <string>
#include <string_view>

namespace gouge::io {

/// Any file-system problem of the output side; `what()` names the path and the reason.
class IoError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// A fresh name next to `target` ("TARGET.tmp.PID.N"), unique within this process and across
/// processes, for a temporary file that is renamed over `target` or removed.
[[nodiscard]] std::filesystem::path unique_temp_name(const std::filesystem::path& target);

/// Writes `content` to `path` atomically: a fresh temporary file next to it, flushed and synced,
/// then renamed over `path`. On any failure the temporary file is removed, `path` is untouched
/// and an IoError naming `path` is thrown.
void write_file_atomic(const std::filesystem::path& path, std::span<const std::byte> content);

/// Text overload of write_file_atomic.
void write_file_atomic(const std::filesystem::path& path, std::string_view content);

/// Reads a whole file. Throws IoError naming `path` when it cannot be read.
[[nodiscard]] std::string read_file(const std::filesystem::path& path);

}  // namespace gouge::io
