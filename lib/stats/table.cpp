#include <gouge/stats/table.hpp>

#include <fmt/format.h>

#include <charconv>
#include <cmath>
#include <fstream>
#include <system_error>

namespace gouge::stats {
namespace {

std::string_view trim(std::string_view s) noexcept {
  const auto first = s.find_first_not_of(" \t\r");
  if (first == std::string_view::npos) return {};
  const auto last = s.find_last_not_of(" \t\r");
  return s.substr(first, last - first + 1);
}

/// Splits one CSV line at commas outside double quotes; quotes around a cell are removed.
std::vector<std::string> split_csv(std::string_view line) {
  std::vector<std::string> cells(1);
  bool quoted = false;
  for (const char c : line) {
    if (c == '"') {
      quoted = !quoted;
    } else if (c == ',' && !quoted) {
      cells.emplace_back();
    } else {
      cells.back().push_back(c);
    }
  }
  for (auto& cell : cells) cell = std::string(trim(cell));
  return cells;
}

/// A finite number filling the whole cell, or false.
bool parse_number(std::string_view cell, double& value) noexcept {
  cell = trim(cell);
  if (!cell.empty() && cell.front() == '+') cell.remove_prefix(1);
  if (cell.empty()) return false;
  const auto [end, ec] = std::from_chars(cell.data(), cell.data() + cell.size(), value);
  return ec == std::errc{} && end == cell.data() + cell.size() && std::isfinite(value);
}

std::string describe(std::string_view cell) {
  if (trim(cell).empty()) return "an empty cell";
  return fmt::format("'{}'", trim(cell));
}

}  // namespace

const std::vector<double>& Table::column(std::string_view name) const {
  for (std::size_t i = 0; i < names.size(); ++i) {
    if (names[i] != name) continue;
    if (!problems[i].empty()) throw InputError(problems[i]);
    return columns[i];
  }
  std::string available;
  for (const auto& n : names) available += fmt::format("{}'{}'", available.empty() ? "" : ", ", n);
  throw InputError(fmt::format("{}: no column named '{}' (columns: {})", source, name, available));
}

Table read_table(const std::filesystem::path& path) { return read_table(path, TableOptions{}); }

Table read_table(const std::filesystem::path& path, const TableOptions& options) {
  Table table;
  table.source = path.string();
  std::ifstream in(path);
  if (!in) throw InputError(fmt::format("{}: cannot open the file for reading", table.source));
  std::string line;
  std::size_t number = 0;
  bool have_header = false;
  std::vector<std::string> cells;
  while (std::getline(in, line)) {
    ++number;
    if (options.complete_lines_only && in.eof()) break;  // getline reached the end before a newline
    const std::string_view body = trim(line);
    if (body.empty() || body.front() == '#') continue;
    cells = split_csv(body);
    if (!have_header) {
      have_header = true;
      double scratch = 0.0;
      bool numeric = true;
      for (const auto& cell : cells) numeric = numeric && parse_number(cell, scratch);
      const std::size_t width = cells.size();
      table.columns.assign(width, {});
      table.problems.assign(width, {});
      if (!numeric) {
        table.names = cells;
        for (std::size_t i = 0; i < width; ++i)
          if (table.names[i].empty()) table.names[i] = fmt::format("column{}", i + 1);
        continue;
      }
      if (width == 1) {
        table.names = {"value"};
      } else {
        for (std::size_t i = 0; i < width; ++i) table.names.push_back(fmt::format("column{}", i + 1));
      }
    }
    if (cells.size() != table.names.size())
      throw InputError(fmt::format("{}:{}: expected {} comma-separated values, found {}", table.source, number,
                                   table.names.size(), cells.size()));
    table.lines.push_back(number);
    for (std::size_t i = 0; i < cells.size(); ++i) {
      if (!table.problems[i].empty()) continue;
      double value = 0.0;
      if (parse_number(cells[i], value)) {
        table.columns[i].push_back(value);
      } else {
        table.problems[i] = fmt::format("{}:{}: expected a finite number in column '{}', found {}", table.source,
                                        number, table.names[i], describe(cells[i]));
        table.columns[i].clear();
        table.columns[i].shrink_to_fit();
      }
    }
  }
  if (in.bad()) throw InputError(fmt::format("{}: read error", table.source));
  if (table.lines.empty() && !(options.allow_empty && !table.names.empty()))
    throw InputError(fmt::format("{}: no data (expected numbers, one a line, or CSV rows)", table.source));
  return table;
}

std::vector<double> read_column(const std::filesystem::path& path, std::string_view name) {
  Table table = read_table(path);
  if (!name.empty()) return table.column(name);
  for (std::size_t i = 0; i < table.names.size(); ++i)
    if (table.problems[i].empty()) return std::move(table.columns[i]);
  throw InputError(table.problems.front());
}

void require_positive(std::span<const double> values, std::string_view source, std::string_view what) {
  for (std::size_t i = 0; i < values.size(); ++i)
    if (!(values[i] > 0.0) || !std::isfinite(values[i]))
      throw InputError(fmt::format("{}: data line {}: {} must be positive and finite, found {}", source, i + 1,
                                   what, values[i]));
}

void require_positive(const Table& table, std::string_view name, std::string_view what) {
  const auto& values = table.column(name);
  for (std::size_t i = 0; i < values.size(); ++i)
    if (!(values[i] > 0.0))
      throw InputError(fmt::format("{}:{}: {} must be positive, found {}", table.source, table.lines[i], what,
                                   values[i]));
}

}  // namespace gouge::stats
