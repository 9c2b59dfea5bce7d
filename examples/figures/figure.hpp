#pragma once
/// @file
/// What every figure program of examples/figNN_*/ shares: the command line (RUN_DIR... --out DIR
/// [--labels ...]), the runs it reads (experiment::RunReader with a legend label), the CSV tables
/// it writes (names, then a "# units" line, as timeseries.csv) and the error handling: a bad input
/// stops the program with a message naming the file and column before any output is written, and
/// every output file is written atomically at the end.

#include <gouge/experiment/run_reader.hpp>

#include <CLI/CLI.hpp>

#include <cstdint>
#include <filesystem>
#include <functional>
#include <limits>
#include <span>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

namespace gouge::figures {

/// NaN: an empty cell of a CsvTable, a result that could not be computed.
inline constexpr double missing = std::numeric_limits<double>::quiet_NaN();

/// A table built in memory and written as CSV: line 1 the names, line 2 "# unit,unit,...", then
/// one row per record. Numbers have 17 significant digits; NaN is an empty cell; text is quoted
/// when it holds a comma or a quote.
class CsvTable {
 public:
  /// One column: name and unit ("-" for dimensionless, "" for text).
  struct Column {
    std::string name;  ///< header name
    std::string unit;  ///< unit
  };
  /// A cell: a number, an integer or text.
  using Cell = std::variant<double, std::int64_t, std::string>;

  /// A table with these columns.
  explicit CsvTable(std::vector<Column> columns);
  /// Appends a row; throws std::logic_error when the number of cells is not the number of columns.
  void add(std::vector<Cell> cells);
  /// Number of rows.
  [[nodiscard]] std::size_t rows() const noexcept { return rows_.size(); }
  /// The CSV text.
  [[nodiscard]] std::string text() const;

 private:
  std::vector<Column> columns_;
  std::vector<std::vector<Cell>> rows_;
};

/// One run given on the command line.
struct Run {
  std::size_t index = 0;          ///< position on the command line (0-based)
  experiment::RunReader reader;   ///< its files
  std::string label;              ///< legend label (experiment::distinguishing_labels, or --labels)
  std::string configuration;      ///< the full label (experiment::RunInfo::label)
};

/// The output files of a figure, kept in memory until write().
class Outputs {
 public:
  /// Files go to `dir` (created when written).
  explicit Outputs(std::filesystem::path dir) : dir_(std::move(dir)) {}
  /// Adds a CSV file `name` (e.g. "fig09_series.csv").
  void add(std::string name, const CsvTable& table);
  /// Creates the directory and writes every file atomically; prints each path on stdout.
  void write() const;
  /// The output directory.
  [[nodiscard]] const std::filesystem::path& dir() const noexcept { return dir_; }

 private:
  std::filesystem::path dir_;
  std::vector<std::pair<std::string, std::string>> files_;
};

/// Prints "NAME: warning: TEXT" on stderr (NAME is the program's name).
void warn(std::string_view text);

/// Row indices of the events of `run` to use: all of them, or with `only_steady` those whose
/// `steady` column is 1 (a warning, and all events, when events.csv has no such column).
[[nodiscard]] std::vector<std::size_t> selected_events(const Run& run, bool only_steady);

/// A column of `table` that must exist (stats::InputError naming the file and the column otherwise).
[[nodiscard]] const std::vector<double>& column(const stats::Table& table, std::string_view name);

/// Copies the values of `values` at `rows`.
[[nodiscard]] std::vector<double> pick(const std::vector<double>& values, std::span<const std::size_t> rows);

/// How a figure program is called.
struct Program {
  std::string name;          ///< program name, for messages ("fig09_time_series")
  std::string description;   ///< one line for --help
  bool many_runs = true;     ///< RUN_DIR... (true) or a single RUN_DIR
  /// Adds the figure's own options to the application (optional).
  std::function<void(CLI::App&)> options;
  /// Computes the figure from the runs and adds its files to the outputs.
  std::function<void(std::span<const Run>, Outputs&)> body;
};

/// The main() of a figure program: parses RUN_DIR... --out DIR [--labels A,B,...] and the
/// figure's options, opens the runs, runs the body and writes its outputs. Exit status 0, 1 on
/// bad input (message on stderr, nothing written), 2 on a usage error.
int figure_main(const Program& program, int argc, char** argv);

}  // namespace gouge::figures
