#pragma once
/// @file
/// The gouge-shear experiment driver: set-up, the step loop with its observers (time series,
/// streaming avalanche detection, VTK snapshots, checkpoints), resume and failure handling.
/// See docs/shear.md for the outputs and the choices made.

#include <gouge/io/config.hpp>
#include <gouge/io/files.hpp>

#include <filesystem>
#include <string>

namespace gouge::shear {

/// Exit status of gouge-shear.
enum ExitCode : int {
  exit_ok = 0,          ///< the run finished
  exit_io = 1,          ///< a file could not be read or written (checkpoint, output directory)
  exit_usage = 2,       ///< bad command line or configuration; nothing was written
  exit_simulation = 3,  ///< the simulation failed (non-finite value, containment); state saved
};

/// One invocation of the driver.
struct Request {
  io::ExperimentConfig config;  ///< validated, fully resolved configuration
  std::filesystem::path dir;    ///< output directory
  io::ExistingRun mode = io::ExistingRun::refuse;  ///< fresh run, --force or --resume
};

/// Runs or resumes the experiment and returns the exit code. Set-up problems (a sample or a Δt
/// that the simulation refuses) throw std::invalid_argument before anything is written; output
/// problems throw io::IoError, unreadable checkpoints io::ArchiveError.
int run_experiment(const Request& request);

}  // namespace gouge::shear
