#pragma once
/// @file
/// Output directories and atomic file writes: a file is either absent, its old version, or
/// complete, never half-written (temporary file in the same directory, fsync, rename).

#include <cstddef>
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

/// What to do with an output directory that already holds a run.
enum class ExistingRun {
    refuse,     ///< stop with an IoError (the default)
    overwrite,  ///< `--force`: remove the previous run's files (run_files()), start afresh
    resume,     ///< `--resume`: the directory must hold a run
};

/// Names of the files whose presence marks a directory as holding a run.
[[nodiscard]] std::span<const std::string_view> run_files() noexcept;

/// Creates `dir` (and its parents) if needed and checks that it is a writable directory and that
/// its state fits `mode`. Throws IoError naming the directory, what was found and what to do.
void prepare_output_dir(const std::filesystem::path& dir, ExistingRun mode);

/// Writes `content` to `path` atomically: a fresh temporary file next to it, flushed and synced,
/// then renamed over `path`. On any failure the temporary file is removed, `path` is untouched
/// and an IoError naming `path` is thrown.
void write_file_atomic(const std::filesystem::path& path, std::span<const std::byte> content);

/// Text overload of write_file_atomic.
void write_file_atomic(const std::filesystem::path& path, std::string_view content);

/// Reads a whole file. Throws IoError naming `path` when it cannot be read.
[[nodiscard]] std::string read_file(const std::filesystem::path& path);

}  // namespace gouge::io
