#pragma once
/// @file
/// A campaign: a grid of shear experiments, each an independent run of the experiment module in
/// its own directory DIR/runs/ID, resumable and extendable, with the merged tables of all runs.
///
/// The campaign file (TOML, docs/campaign.md) names a base experiment, keys set in every run,
/// and one or more grids (each with its own strain and keys if need be); a grid is the product of its axes, an axis a list of points, a point
/// one value for each of the axis' keys (several keys move together, e.g. λ with its
/// orientation). Every value goes through the experiment's own schema (experiment::apply_overrides),
/// so a campaign accepts exactly the keys and values of `gouge-shear --set`. A run is named by the
/// values of its grid's axes ("lambda=2.3_orientation=H_friction=0.5", "seed=2"); an experiment
/// that two grids list is made once, under the first grid's name. Adding a grid, or a point to
/// an axis, keeps the names of the runs already made.
///
/// The executors (a local process pool, campaign/pool.hpp; MPI ranks, campaign/mpi.hpp) only
/// decide who runs what: execute() is the one way a run is made, and merge() the one way the
/// tables are written, so the catalogue is the same whatever ran it.

#include <gouge/experiment/config.hpp>

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <span>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace gouge::campaign {

/// A problem with a campaign file: "SOURCE[:LINE]: KEY: what was expected".
class CampaignError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// One grid point: an experiment and its directory name.
struct Run {
  std::string id;                            ///< directory name under DIR/runs: its grid's "key=value" parts
  std::vector<std::string> values;           ///< value of each Campaign::keys entry, as config.toml writes it
  std::vector<std::string> assignments;      ///< "table.key=value" applied to the base, in order
  experiment::ExperimentConfig config;       ///< the resolved configuration of the run
  /// Lattice cells of the sample (its cost per step is about proportional to them).
  [[nodiscard]] double cells() const noexcept {
    return static_cast<double>(config.sample.nx) * static_cast<double>(config.sample.ny);
  }
};

/// A parsed campaign file.
struct Campaign {
  std::string text;                          ///< the file as read (copied to DIR/campaign.toml)
  std::vector<std::string> keys;             ///< every key an axis varies, in order of first appearance
  std::vector<Run> runs;                     ///< grid points in file order, duplicates removed
  double dgamma = 0.0016;                    ///< strain per interval of DIR/intervals.csv
};

/// Parses a campaign text. Relative paths (campaign.base) are resolved against `base_dir`.
/// Throws CampaignError naming the source, the key and the line, or the run and the key whose
/// value the experiment's schema refuses.
[[nodiscard]] Campaign parse_campaign(std::string_view text, std::string_view source, const std::filesystem::path& base_dir);

/// Reads and parses a campaign file. Throws CampaignError (also when the file cannot be read).
[[nodiscard]] Campaign load_campaign(const std::filesystem::path& path);

/// The miniature campaign of `gouge-campaign --print-example`: two configurations (λ = 1 and
/// λ = 2.3 H) × two seeds of an 8×8 sample sheared at 10× the default rate to strain 0.5
/// (10–20 events per run), about 20 s on one core.
[[nodiscard]] std::string_view example_campaign_text();

/// Where a run stands.
enum class RunStatus {
  pending,  ///< nothing on disk yet
  partial,  ///< started (a checkpoint or at least the directory), short of its strain
  done,     ///< at its strain
};

/// Name of a status as runs.csv writes it: "pending", "partial", "done".
[[nodiscard]] std::string_view status_name(RunStatus s) noexcept;

/// A run's state on disk, read from its summary.json (written with every checkpoint).
struct RunProgress {
  RunStatus status = RunStatus::pending;
  std::uint64_t steps = 0;         ///< steps done
  std::uint64_t target_steps = 0;  ///< steps of the run's strain
  double strain = 0;               ///< strain reached
  std::uint64_t n_events = 0;      ///< rows of events.csv at the last checkpoint
  double wall_seconds = 0;         ///< stepping wall time of all sessions (s)
  /// The part of the run still to do, in cell-steps (the executors' unit of work).
  [[nodiscard]] double remaining_work(const Run& run) const noexcept {
    return run.cells() * static_cast<double>(target_steps > steps ? target_steps - steps : 0);
  }
};

/// The directory of `run` inside the campaign directory `dir`: dir/runs/ID.
[[nodiscard]] std::filesystem::path run_dir(const std::filesystem::path& dir, const Run& run);

/// Reads the state of `run` in the campaign directory `dir`. Throws CampaignError when its
/// summary.json cannot be parsed.
[[nodiscard]] RunProgress inspect(const std::filesystem::path& dir, const Run& run);

/// Makes or continues `run` in this process (a fresh run, or a resume from its checkpoint; the
/// checkpoint's configuration must be the run's, except its strain), then appends the session to
/// the run's sessions.csv (machine, steps, wall and CPU seconds). Returns the experiment's exit
/// code (experiment::ExitCode); the experiment's messages go to stdout and stderr. `threads`:
/// Simulation::set_threads for the run (the results do not depend on it).
int execute(const std::filesystem::path& dir, const Run& run, unsigned threads = 1);

/// Appends a session of `run` to its sessions.csv: from `before` (its state when the session
/// started) to its last checkpoint now, with the CPU seconds the session spent (those after the
/// last checkpoint included, as a session killed midway spent them too). Nothing when neither
/// steps were made nor CPU time spent.
void record_session(const std::filesystem::path& dir, const Run& run, const RunProgress& before, double cpu_seconds);

/// Writes, each atomically, DIR/catalogue.csv (every event of every run, the run's id and key
/// values first), DIR/intervals.csv (per run and interval of Campaign::dgamma: stiffness Δτ/Δγ,
/// F_s/F_n at its end, whether an avalanche starts in it) and DIR/runs.csv (one row per run:
/// status, strain, events, wall and CPU time, machine). Runs not started are listed in runs.csv
/// only. Returns the warnings (e.g. a run too short for one interval), one line each.
std::vector<std::string> merge(const std::filesystem::path& dir, const Campaign& campaign);

/// Longest-processing-time partition: assigns the items (by decreasing `work`, ties by index) one
/// by one to the least loaded of `parts` parts (ties to the lowest); each part lists its items in
/// the order assigned. Deterministic, and within 4/3 of the best makespan.
[[nodiscard]] std::vector<std::vector<std::size_t>> partition(std::span<const double> work, std::size_t parts);

/// A one-line description of the machine: CPU model and logical cores ("unknown" parts left out).
[[nodiscard]] std::string machine_description();

}  // namespace gouge::campaign
