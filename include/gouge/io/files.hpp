#pragma once
/// @file
/// Output directories and atomic file writes: a file is either absent, its old version, or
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

/// What to do with an output directory that already holds a run.
enum class ExistingRun {
    refuse,     ///< stop with an IoError (the default)
    overwrite,  ///< `--force`: remove the previous run's files (run_files() and snapshots/)
    resume,     ///< `--resume`: the directory must hold a run
};

/// Names of the files whose presence marks a directory as holding a run.
[[nodiscard]] std::span<const std::string_view> run_files() noexcept;

/// The files of one run directory, so that every program names them the same way.
struct RunPaths {
    /// The paths inside `run_dir`.
    explicit RunPaths(const std::filesystem::path& run_dir);

    std::filesystem::path dir;         ///< the run directory
    std::filesystem::path config;      ///< config.toml: the fully resolved configuration
    std::filesystem::path timeseries;  ///< timeseries.csv
    std::filesystem::path events;      ///< events.csv
    std::filesystem::path summary;     ///< summary.json
    std::filesystem::path checkpoint;  ///< checkpoint.bin: the latest exact checkpoint
    std::filesystem::path pvd;         ///< snapshots.pvd: the ParaView collection
    std::filesystem::path snapshots;   ///< snapshots/: the .vtp files

    /// "snapshots/particles_NNNNNNNNNN.vtp" relative to dir (as the .pvd lists it), by step.
    [[nodiscard]] static std::string particles_snapshot(std::uint64_t step);
    /// "snapshots/contacts_NNNNNNNNNN.vtp" relative to dir, by step.
    [[nodiscard]] static std::string contacts_snapshot(std::uint64_t step);
};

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
