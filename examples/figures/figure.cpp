#include "figure.hpp"

#include <gouge/io/files.hpp>

#include <fmt/format.h>

#include <cmath>
#include <iostream>
#include <stdexcept>
#include <system_error>

namespace gouge::figures {

namespace {

std::string program_name = "figure";

std::string quoted(const std::string& s) {
  if (s.find_first_of(",\"\n") == std::string::npos) return s;
  std::string out = "\"";
  for (char c : s) out += c == '"' ? std::string("\"\"") : std::string(1, c);
  return out + "\"";
}

}  // namespace

CsvTable::CsvTable(std::vector<Column> columns) : columns_(std::move(columns)) {}

void CsvTable::add(std::vector<Cell> cells) {
  if (cells.size() != columns_.size())
    throw std::logic_error(fmt::format("CSV row of {} cells for {} columns", cells.size(), columns_.size()));
  rows_.push_back(std::move(cells));
}

std::string CsvTable::text() const {
  std::string out, units = "# ";
  for (std::size_t c = 0; c < columns_.size(); ++c) {
    out += (c ? "," : "") + columns_[c].name;
    units += (c ? "," : "") + columns_[c].unit;
  }
  out += "\n" + units + "\n";
  for (const auto& row : rows_) {
    for (std::size_t c = 0; c < row.size(); ++c) {
      if (c) out += ',';
      if (const double* d = std::get_if<double>(&row[c])) {
        if (std::isfinite(*d)) out += fmt::format("{:.17g}", *d);
      } else if (const std::int64_t* i = std::get_if<std::int64_t>(&row[c])) {
        out += fmt::format("{}", *i);
      } else {
        out += quoted(std::get<std::string>(row[c]));
      }
    }
    out += '\n';
  }
  return out;
}

void Outputs::add(std::string name, const CsvTable& table) { files_.emplace_back(std::move(name), table.text()); }

void Outputs::write() const {
  std::error_code ec;
  std::filesystem::create_directories(dir_, ec);
  if (!std::filesystem::is_directory(dir_))
    throw io::IoError(fmt::format("{}: cannot create the output directory: {}", dir_.string(), ec.message()));
  for (const auto& [name, text] : files_) {
    io::write_file_atomic(dir_ / name, text);
    std::cout << (dir_ / name).string() << '\n';
  }
}

void warn(std::string_view text) { std::cerr << program_name << ": warning: " << text << '\n'; }

std::vector<std::size_t> selected_events(const Run& run, bool only_steady) {
  const stats::Table& events = run.reader.events();
  std::vector<std::size_t> rows;
  const bool filter = only_steady && experiment::has_column(events, "steady");
  if (only_steady && !filter)
    warn(fmt::format("{}: no column 'steady'; --only-steady keeps all {} events", events.source, events.rows()));
  const std::vector<double>* steady = filter ? &column(events, "steady") : nullptr;
  for (std::size_t i = 0; i < events.rows(); ++i)
    if (steady == nullptr || (*steady)[i] == 1.0) rows.push_back(i);
  return rows;
}

const std::vector<double>& column(const stats::Table& table, std::string_view name) { return table.column(name); }

std::vector<double> pick(const std::vector<double>& values, std::span<const std::size_t> rows) {
  std::vector<double> out;
  out.reserve(rows.size());
  for (const std::size_t r : rows) out.push_back(values.at(r));
  return out;
}

int figure_main(const Program& program, int argc, char** argv) {
  program_name = program.name;
  CLI::App app(program.description, program.name);
  std::vector<std::string> dirs;
  std::string out;
  std::vector<std::string> labels;
  if (program.many_runs) {
    app.add_option("RUN_DIR", dirs, "Run directories of gouge-shear (one curve each)")->required();
  } else {
    app.add_option("RUN_DIR", dirs, "Run directory of gouge-shear")->required()->expected(1);
  }
  app.add_option("--out", out, "Directory for the CSV files (created)")->required();
  app.add_option("--labels", labels, "Legend labels, one per run, comma-separated (default: from config.toml)")
      ->delimiter(',');
  if (program.options) program.options(app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    (void)app.exit(e);
    return 2;
  }
  try {
    if (!labels.empty() && labels.size() != dirs.size())
      throw stats::InputError(fmt::format("--labels: {} labels for {} runs", labels.size(), dirs.size()));
    std::vector<Run> runs;
    std::vector<experiment::RunInfo> infos;
    for (std::size_t i = 0; i < dirs.size(); ++i) {
      runs.push_back(Run{i, experiment::RunReader(dirs[i]), {}, {}});
      infos.push_back(runs.back().reader.info());
    }
    const std::vector<std::string> auto_labels = experiment::distinguishing_labels(infos);
    for (std::size_t i = 0; i < runs.size(); ++i) {
      runs[i].label = labels.empty() ? auto_labels[i] : labels[i];
      runs[i].configuration = infos[i].label();
    }
    Outputs outputs(out);
    program.body(runs, outputs);
    outputs.write();
  } catch (const std::exception& e) {
    std::cerr << program.name << ": " << e.what() << '\n';
    return 1;
  }
  return 0;
}

}  // namespace gouge::figures
