#pragma once
/// @file
/// The run directory of an experiment: the names of its files, how an existing run is treated
/// (refused, overwritten, resumed) and the lock that keeps one run per directory.

#include <cstdint>
#include <filesystem>
#include <span>
#include <string>
#include <string_view>

namespace gouge::experiment {

/// What to do with an output directory that already holds a run.
enum class ExistingRun {
  refuse,     ///< stop with an io::IoError (the default)
  overwrite,  ///< `--force`: remove the previous run's files (run_files() and snapshots/)
  resume,     ///< `--resume`: the directory must hold a run
};

/// Names of the files whose presence marks a directory as holding a run.
[[nodiscard]] std::span<const std::string_view> run_files() noexcept;

/// The files of one run directory, so that every program names them the same way.
struct RunPaths {
  /// The paths inside `run_dir`.
  explicit RunPaths(const std::filesystem::path& run_dir);
  std::filesystem::path dir;                 ///< the run directory
  std::filesystem::path config;              ///< config.toml: the fully resolved configuration
  std::filesystem::path timeseries;          ///< timeseries.csv
  std::filesystem::path events;              ///< events.csv
  std::filesystem::path summary;             ///< summary.json
  std::filesystem::path checkpoint;          ///< checkpoint.bin: the latest exact checkpoint
  std::filesystem::path failure_checkpoint;  ///< failure_checkpoint.bin: the state a failed run stopped in
  std::filesystem::path pvd;                 ///< snapshots.pvd: the ParaView collection of scheduled snapshots
  std::filesystem::path events_pvd;          ///< events.pvd: the snapshots just before the largest events
  std::filesystem::path snapshots;           ///< snapshots/: the .vtp files
  std::filesystem::path lock;                ///< .lock: held by the process running in the directory
};

/// Creates `dir` (and its parents) if needed and checks that it is a writable directory and that
/// its state fits `mode` (overwrite removes the previous run's files). Throws io::IoError naming
/// the directory, what was found and what to do.
void prepare_output_dir(const std::filesystem::path& dir, ExistingRun mode);

/// An exclusive lock on a run directory (flock(2) on DIR/.lock, which records the holder's PID),
/// held for the lifetime of the object and released by the kernel if the process dies.
class RunLock {
 public:
  /// Takes the lock at once or throws io::IoError naming the directory and the holder's PID.
  explicit RunLock(const std::filesystem::path& dir);
  RunLock(const RunLock&) = delete;
  RunLock& operator=(const RunLock&) = delete;
  ~RunLock();

 private:
  int fd_ = -1;
};

}  // namespace gouge::experiment
