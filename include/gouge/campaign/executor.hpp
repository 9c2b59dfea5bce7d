#pragma once
/// @file
/// Who runs what: a local pool of worker processes, or the share of one MPI rank; and the
/// campaign's progress line. Both executors make every run through campaign::execute(), the pool
/// in a child process per run (`PROGRAM CAMPAIGN --out DIR --only ID`), an MPI rank in its own
/// process one run after the other, so the runs' files do not depend on the executor.

#include <gouge/campaign/campaign.hpp>

#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

namespace gouge::campaign {

/// A run that did not end well.
struct Failure {
  std::string id;  ///< the run
  int status = 0;  ///< its exit status (experiment::ExitCode), or 128 + signal when killed
};

/// The indices of the runs not yet done, in campaign order (the file's order is the priority),
/// except that the runs already started come first: a session that ends early then leaves
/// finished runs rather than many started ones.
[[nodiscard]] std::vector<std::size_t> runs_to_do(const std::filesystem::path& dir, const Campaign& campaign);

/// "3 of 11 runs done, 2 running; strain 34.5 of 110 (31 %); about 2.4 h left": the state on disk,
/// with the time left estimated from `work_per_second` (cell-steps per second; 0: not given).
[[nodiscard]] std::string progress_line(const std::filesystem::path& dir, const Campaign& campaign, std::size_t running,
                                        double work_per_second);

/// Options of the local pool.
struct PoolOptions {
  std::size_t jobs = 1;                   ///< processes at a time
  std::filesystem::path program;          ///< the worker executable
  std::vector<std::string> arguments;     ///< its arguments before "--only ID"
  double progress_every = 60;             ///< seconds between progress lines (0: only when a run ends)
  std::FILE* out = stdout;                ///< where progress goes
};

/// Runs `todo` (indices into campaign.runs, in that order) in worker processes, at most
/// `options.jobs` at a time, each worker's stdout and stderr appended to DIR/logs/ID.log.
/// SIGINT or SIGTERM stops the workers (they resume from their checkpoints next time) and
/// returns at once, the unfinished runs listed as failures with status 128 + the signal.
[[nodiscard]] std::vector<Failure> run_pool(const std::filesystem::path& dir, const Campaign& campaign,
                                            const std::vector<std::size_t>& todo, const PoolOptions& options);

/// Whether this process was started by an MPI launcher (mpirun, srun: OpenMPI's, PMIx's or
/// PMI's environment variables).
[[nodiscard]] bool launched_by_mpi() noexcept;

/// Whether gouge-campaign was built with MPI (GOUGE_MPI).
[[nodiscard]] bool mpi_built() noexcept;

/// MPI_COMM_WORLD for the lifetime of the object (MPI_Init … MPI_Finalize).
class MpiWorld {
 public:
  /// Initialises MPI; throws std::runtime_error when gouge was built without it.
  MpiWorld(int& argc, char**& argv);
  MpiWorld(const MpiWorld&) = delete;
  MpiWorld& operator=(const MpiWorld&) = delete;
  ~MpiWorld();
  [[nodiscard]] int rank() const noexcept { return rank_; }  ///< this process's rank
  [[nodiscard]] int size() const noexcept { return size_; }  ///< number of ranks
  /// The largest of every rank's `value` (MPI_Allreduce with MPI_MAX), on every rank.
  [[nodiscard]] int max(int value) const;

 private:
  int rank_ = 0;
  int size_ = 1;
};

}  // namespace gouge::campaign
