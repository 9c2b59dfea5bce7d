#pragma once
/// @file
/// The command line of an experiment program, for any law: gouge-shear is
/// `experiment::main(argc, argv, DefaultLawSpec{}, {"gouge-shear", ...})`, and a user's program
/// with its own LawSpec gets the same options and outputs, its [law] keys listed by --help:
///
///   PROGRAM [CONFIG.toml] [--set key=value]... [--steps N | --strain G] --out DIR [--force]
///   PROGRAM --resume DIR [--steps N | --strain G]

#include <gouge/experiment/experiment.hpp>

#include <cstdio>
#include <exception>
#include <optional>
#include <span>
#include <stdexcept>
#include <string>

namespace gouge::experiment {

/// How a program built on the experiment presents itself.
struct Program {
  std::string name = "gouge-shear";  ///< in messages and --help
  std::string description = "one shear experiment on a packing of convex polygons";  ///< first line of --help
};

/// What the command line asked for: a request to run, or the exit code of a command line that
/// ended early (--help printed: 0; bad usage or configuration reported on stderr: exit_usage;
/// an unreadable run directory: exit_io).
struct CommandLine {
  std::optional<Request> request;  ///< set when there is a run to do
  int exit_code = exit_ok;         ///< otherwise, the exit code
};

/// Parses the command line (CLI11), reads and checks the configuration with the law's keys.
/// Reports problems on stderr, prefixed by the program's name; never throws.
[[nodiscard]] CommandLine parse_command_line(int argc, const char* const* argv, const Program& program,
                                             std::span<const LawKey> law_keys);

/// The whole program: parses the command line, runs the experiment with the law of `spec`,
/// reports any failure on stderr and returns the exit code (ExitCode).
template <LawSpec Spec>
int main(int argc, const char* const* argv, const Spec& spec, const Program& program = {}) {
  const std::vector<LawKey> keys = spec.keys();
  const CommandLine cl = parse_command_line(argc, argv, program, keys);
  if (!cl.request) return cl.exit_code;
  try {
    return run(*cl.request, spec, program.name);
  } catch (const std::invalid_argument& e) {
    std::fprintf(stderr, "%s: %s\n", program.name.c_str(), e.what());
    return exit_usage;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "%s: %s\n", program.name.c_str(), e.what());
    return exit_io;
  }
}

}  // namespace gouge::experiment
