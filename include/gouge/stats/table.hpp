#pragma once
/// \file
/// Reading numeric columns from text files: CSV with a header line, or one number a line.

#include <cstddef>
#include <filesystem>
#include <span>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace gouge::stats {

/// Bad input: the message names the file, the line (1-based) and what was expected.
struct InputError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

/// Numeric columns of a CSV file with a header line, or of a file with one number a line
/// (then a single column named "value"). Blank lines and lines starting with '#' are skipped.
///
/// A header line is recognised as a first line that is not entirely numeric; header names may be
/// double-quoted. A headerless file with several comma-separated columns gets the names
/// "column1", "column2", ... Cells must be finite numbers (std::from_chars syntax, surrounding
/// blanks allowed). A column with a cell that is not a finite number (a date, a word, an empty
/// cell) does not make reading fail: it is kept as "not numeric", with no values, and only
/// requesting it throws, naming the first offending line.
struct Table {
  std::string source;                       ///< file name, for messages
  std::vector<std::string> names;           ///< column names, in file order
  std::vector<std::vector<double>> columns; ///< values of each column (empty when not numeric)
  std::vector<std::string> problems;        ///< per column: empty if numeric, else why it is not
  std::vector<std::size_t> lines;           ///< file line (1-based) of each data row

  /// The column with this name; throws InputError naming the file and the available columns,
  /// or the line of the first non-numeric cell when the column exists but is not numeric.
  [[nodiscard]] const std::vector<double>& column(std::string_view name) const;
  /// Number of data rows.
  [[nodiscard]] std::size_t rows() const noexcept { return lines.size(); }
};

/// Reads a table; throws InputError when the file cannot be read, has no data rows, or has a
/// row with a different number of cells than the header (naming the line).
[[nodiscard]] Table read_table(const std::filesystem::path& path);

/// Options of read_table().
struct TableOptions {
  /// A file with a header line and no data rows (an events.csv of a run without events) gives a
  /// table with its column names and no rows instead of an error.
  bool allow_empty = false;
  /// A last line without its newline (a file still being written, or whose writer was stopped
  /// in the middle of a row) is left out instead of being read as a row.
  bool complete_lines_only = false;
};

/// read_table() with options.
[[nodiscard]] Table read_table(const std::filesystem::path& path, const TableOptions& options);

/// One column of a file: by name, or the only column (or the first numeric one) when name is
/// empty. Throws InputError as read_table and Table::column do.
[[nodiscard]] std::vector<double> read_column(const std::filesystem::path& path, std::string_view name = {});

/// Throws InputError naming source and line (1-based data line) of the first value that is
/// <= 0 or not finite; `what` names the quantity ("event sizes").
void require_positive(std::span<const double> values, std::string_view source, std::string_view what);

/// As above for a column of a table, naming the file line of the offending value.
void require_positive(const Table& table, std::string_view name, std::string_view what);

}  // namespace gouge::stats
