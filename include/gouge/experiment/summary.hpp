#pragma once
/// @file
/// summary.json: one JSON object with the counts, timings and the resolved parameters of a run.

#include <gouge/experiment/config.hpp>

#include <cstdint>
#include <filesystem>
#include <string>
#include <utility>
#include <vector>

namespace gouge::experiment {

/// What a finished (or interrupted) run reports.
struct RunSummary {
  std::uint64_t steps = 0;             ///< "steps": steps done in total (over resumes)
  double wall_seconds = 0.0;           ///< "wall_seconds": wall-clock time of the stepping (s)
  double steps_per_second = 0.0;       ///< "steps_per_second": of the last session
  std::uint64_t n_particles = 0;       ///< "n_particles": all particles, walls included
  std::uint64_t n_wall = 0;            ///< "n_wall": wall particles
  double contacts_per_particle = 0.0;  ///< "contacts_per_particle": mean over the run
  std::uint64_t n_events = 0;          ///< "n_events": rows of events.csv
  double simulated_time = 0.0;         ///< "simulated_time" (s)
  double final_strain = 0.0;           ///< "final_strain"
  bool completed = false;              ///< "completed": false when stopped early
  std::vector<std::pair<std::string, double>> extra;  ///< further numbers, written in this order
};

/// The JSON text: the fields above, the `extra` numbers, "version" (the library version) and
/// "parameters" (to_json(config)). A non-finite number is written as null; the driver never
/// passes one for a documented key.
[[nodiscard]] std::string summary_json(const RunSummary& summary, const ExperimentConfig& config);

/// Writes summary_json() to `path` atomically. Throws io::IoError.
void write_summary(const std::filesystem::path& path, const RunSummary& summary, const ExperimentConfig& config);

}  // namespace gouge::experiment
