#pragma once
/// \file
/// The subcommand registry of gouge-stats: each cmd_*.cpp registers its subcommands at namespace
/// scope, main.cpp builds the CLI11 application from the registry.

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include <functional>
#include <memory>
#include <string>
#include <vector>

namespace gouge::stats::cli {

/// One subcommand of gouge-stats.
struct Command {
  std::string name;                          ///< subcommand name, e.g. "powerlaw"
  std::string description;                   ///< one line for --help
  std::function<void(CLI::App& sub)> setup;  ///< adds options and sets sub.callback(...), which prints one JSON object
};

/// Adds a command to the registry; use at namespace scope:
/// `[[maybe_unused]] static const bool registered = register_command({...});`
bool register_command(Command c);

/// The registered commands, sorted by name.
[[nodiscard]] std::vector<Command> commands();

/// Output options shared by every subcommand (`--json`).
struct Output {
  bool json = false;  ///< print one JSON object instead of the human-readable summary
  /// Prints the result: compact JSON on one line, or one "key: value" line per entry.
  void print(const nlohmann::json& result) const;
};

/// Adds `--json` to a subcommand; keep the pointer in the callback.
[[nodiscard]] std::shared_ptr<Output> add_output_options(CLI::App& sub);

}  // namespace gouge::stats::cli
