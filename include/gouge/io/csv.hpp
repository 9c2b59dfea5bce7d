#pragma once
/// @file
/// Streaming CSV tables with a fixed column set (the experiment's tables are experiment/columns.hpp).
///
/// Layout: line 1 holds the column names, line 2 is a comment "# unit,unit,..." (one unit per
/// column), then one row per record, every number with 17 significant digits (exact round trip).
/// pandas reads it with `read_csv(path, comment="#")`.

#include <gouge/io/files.hpp>

#include <array>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <span>
#include <string>
#include <vector>

namespace gouge::io {

/// One column: its name (the header), its unit and what it holds (for docs/io.md and `--help`).
struct Column {
  std::string name;     ///< header name, no comma
  std::string unit;     ///< SI unit, "-" when dimensionless
  std::string meaning;  ///< one line
};

/// Where a CSV file stands: recorded in a checkpoint, given back to CsvWriter::resume.
struct CsvPosition {
  std::uint64_t bytes = 0;  ///< file size after the last complete row
  std::uint64_t rows = 0;   ///< data rows written

  /// Archive visitation (see archive.hpp).
  template <class Archive>
  void serialize(Archive& ar) {
    ar(bytes, rows);
  }
  /// Field-wise equality.
  friend bool operator==(const CsvPosition&, const CsvPosition&) = default;
};

/// Appends rows of numbers to a CSV file. Not copyable; the file is closed on destruction.
class CsvWriter {
 public:
  /// Creates (or truncates) `path` and writes the two header lines. Throws IoError.
  static CsvWriter create(const std::filesystem::path& path, std::vector<Column> columns);

  /// Reopens `path` written by create() with the same columns, truncates it to `at` (a position
  /// taken from position() before a checkpoint) and appends from there. Throws IoError when the
  /// header differs or the file is shorter than `at`.
  static CsvWriter resume(const std::filesystem::path& path, std::vector<Column> columns, CsvPosition at);

  CsvWriter(CsvWriter&& other) noexcept;
  CsvWriter& operator=(CsvWriter&& other) noexcept;
  CsvWriter(const CsvWriter&) = delete;
  CsvWriter& operator=(const CsvWriter&) = delete;
  ~CsvWriter();

  /// Writes one row; `values.size()` must equal the column count (else std::invalid_argument)
  /// and every value must be finite (else IoError naming the file, row and column).
  void write_row(std::span<const double> values);

  /// Flushes and returns the position after the last row (to store in a checkpoint).
  [[nodiscard]] CsvPosition position();

  /// Flushes the stdio buffer and fsyncs the file. Throws IoError.
  void sync();

  /// The column set.
  [[nodiscard]] const std::vector<Column>& columns() const noexcept { return columns_; }
  /// The file.
  [[nodiscard]] const std::filesystem::path& path() const noexcept { return path_; }

 private:
  CsvWriter(std::filesystem::path path, std::vector<Column> columns, std::FILE* file, CsvPosition at);
  void flush();

  std::filesystem::path path_;
  std::vector<Column> columns_;
  std::FILE* file_ = nullptr;
  CsvPosition position_;
  std::string line_;  ///< reused row buffer: no allocation per row once warmed up
};

/// The two header lines (names, then "# units") that CsvWriter writes for `columns`.
[[nodiscard]] std::string csv_header(std::span<const Column> columns);

}  // namespace gouge::io
