#pragma once
/// \file
/// The subcommand registry of gouge-stats: each cmd_*.cpp registers its subcommands at namespace
/// scope, main.cpp builds the CLI11 application from the registry.

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include <cstddef>
#include <functional>
#include <ostream>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include <gouge/stats/table.hpp>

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

/// Largest number of bins (histogram, magnitude or conditioning bins, Mc candidates) any
/// subcommand builds; options that would need more are refused (memory stays bounded).
inline constexpr std::size_t max_bins = 1'000'000;

/// Validators of numeric options. Each refuses a value that is not a finite number (nan, inf)
/// with a message that CLI11 prefixes with the option name, and exits with status 2.
[[nodiscard]] CLI::Validator finite_number();
/// A finite number in [lo, hi].
[[nodiscard]] CLI::Validator finite_in(double lo, double hi);
/// A finite number > 0.
[[nodiscard]] CLI::Validator finite_positive();
/// A finite number >= 0.
[[nodiscard]] CLI::Validator finite_non_negative();

/// The one column to analyse: `requested` when given (it must exist and be numeric), else the
/// only numeric column. Throws InputError listing the numeric columns when there are several
/// ("choose one with --column NAME"), or the first problem when none is numeric.
[[nodiscard]] std::string choose_column(const Table& table, const std::string& requested);

/// Writes a file through a uniquely named temporary file beside it (`PATH.tmp.PID.N`) renamed into
/// place, so that a reader never sees a half-written file; on any failure the temporary file is
/// removed and InputError names the path (`what` says which option gave it). A directory is refused.
void write_file_atomically(const std::string& path, const std::string& what,
                           const std::function<void(std::ostream&)>& write);

/// Warnings of one command run: each is printed on stderr as "gouge-stats: warning: ..." and kept
/// for the JSON key `warnings`.
struct Warnings {
  std::vector<std::string> items;  ///< in the order they were raised
  /// Records and prints one warning.
  void add(std::string text);
  /// The warnings as a JSON array of strings.
  [[nodiscard]] nlohmann::json json() const;
};

}  // namespace gouge::stats::cli
