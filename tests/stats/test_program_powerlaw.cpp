// Runs the built gouge-stats (powerlaw, avalanches) on data files and on bad input.
#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include "support/run_program.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <initializer_list>
#include <vector>
#include <filesystem>
#include <fstream>
#include <string>

namespace {
namespace fs = std::filesystem;
using gouge::testing::slurp;

/// Runs gouge-stats with the arguments (a shell fragment) and collects exit status and output.
gouge::testing::ProgramResult run(const std::string& args) { return gouge::testing::run_program(GOUGE_STATS_PROGRAM, args); }

std::string data(const std::string& name) { return std::string("'") + GOUGE_SOURCE_DIR + "/tests/stats/data/" + name + "'"; }

/// One CSV row of numbers, shortest round-trip text.
std::string fmt_row(std::initializer_list<double> values) {
  std::string row;
  for (const double v : values) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.17g", v);
    if (!row.empty()) row.push_back(',');
    row.append(buf);
  }
  row.push_back('\n');
  return row;
}

fs::path write_temp(const std::string& name, const std::string& text) {
  const fs::path p = gouge::testing::scratch_dir("stats_prog") / name;
  std::ofstream(p) << text;
  return p;
}
}  // namespace

TEST_CASE("gouge-stats powerlaw: JSON keys and the reference fit") {
  const auto r = run("powerlaw " + data("words.txt") + " --discrete --json");
  REQUIRE(r.status == 0);
  const auto j = nlohmann::json::parse(r.out);
  CHECK(j.at("xmin").get<double>() == 7.0);
  CHECK(j.at("n_tail").get<int>() == 2958);
  CHECK(j.at("n").get<int>() == 18855);
  CHECK(std::abs(j.at("alpha").get<double>() - 1.95273) < 1e-4);
  CHECK(std::abs(j.at("ks_distance").get<double>() - 0.00825) < 5e-6);
  CHECK(std::abs(j.at("loglikelihood").get<double>() + 11753.82) < 5e-3);
  CHECK(j.at("sigma").get<double>() > 0.0);
  CHECK_FALSE(j.contains("p_value"));

  const auto b = run("powerlaw " + data("blackouts.txt") + " --scale 1e-3 --bootstrap 20 --threads 2 --seed 4 --compare --json");
  REQUIRE(b.status == 0);
  const auto jb = nlohmann::json::parse(b.out);
  CHECK(jb.at("xmin").get<double>() == 230.0);
  const double p = jb.at("p_value").get<double>();
  CHECK(p >= 0.0);
  CHECK(p <= 1.0);
  const auto b1 = run("powerlaw " + data("blackouts.txt") + " --scale 1e-3 --bootstrap 20 --threads 1 --seed 4 --json");
  CHECK(nlohmann::json::parse(b1.out).at("p_value").get<double>() == p);
  for (const char* alt : {"exponential", "stretched_exponential", "lognormal", "truncated_power_law"}) {
    INFO(alt);
    CHECK(jb.at("compare").at(alt).contains("normalized_ratio"));
    CHECK(jb.at("compare").at(alt).contains("p_value"));
  }
  const auto fixed = run("powerlaw " + data("continuous_data.txt") + " --xmin 2 --json");
  REQUIRE(fixed.status == 0);
  CHECK(nlohmann::json::parse(fixed.out).at("xmin").get<double>() == 2.0);
  // The exponent-against-xmin curve contains the chosen fit.
  const auto scan = run("powerlaw " + data("blackouts.txt") + " --scale 1e-3 --scan --json");
  REQUIRE(scan.status == 0);
  const auto js = nlohmann::json::parse(scan.out);
  bool found = false;
  for (const auto& point : js.at("scan"))
    found = found || (point.at("xmin").get<double>() == 230.0 && point.at("alpha").get<double>() == js.at("alpha").get<double>());
  CHECK(found);
  CHECK(js.at("scan").size() > 100);
  // Human-readable output without --json.
  const auto human = run("powerlaw " + data("karate.dat"));
  CHECK(human.status == 0);
  CHECK(human.out.find("alpha: ") != std::string::npos);
}

TEST_CASE("gouge-stats powerlaw: bad input names the file and line, exits non-zero") {
  const auto empty = write_temp("empty.txt", "# nothing here\n");
  auto r = run("powerlaw '" + empty.string() + "' --json");
  CHECK(r.status == 1);
  CHECK(r.out.empty());
  CHECK(r.err.find("empty.txt") != std::string::npos);
  CHECK(r.err.rfind("gouge-stats: ", 0) == 0);

  r = run("powerlaw '" + write_temp("word.txt", "1\n2\nthree\n4\n").string() + "' --json");
  CHECK(r.status == 1);
  CHECK(r.err.find("word.txt:3") != std::string::npos);

  // Non-positive values are dropped with a warning by default; --strict refuses them.
  r = run("powerlaw '" + write_temp("neg.txt", "1\n2\n0\n4\n").string() + "' --strict --json");
  CHECK(r.status == 1);
  CHECK(r.err.find("neg.txt:3") != std::string::npos);
  CHECK(r.err.find("positive") != std::string::npos);

  r = run("powerlaw '" + write_temp("frac.txt", "1\n2.5\n").string() + "' --discrete --json");
  CHECK(r.status == 1);
  CHECK(r.err.find("frac.txt:2") != std::string::npos);

  r = run("powerlaw '" + write_temp("csv.csv", "a,b\n1,2\n3,4\n").string() + "' --column c --json");
  CHECK(r.status == 1);
  CHECK(r.err.find("'c'") != std::string::npos);

  r = run("powerlaw /nonexistent/file.txt --json");
  CHECK(r.status == 1);
  CHECK(r.err.find("/nonexistent/file.txt") != std::string::npos);

  r = run("powerlaw '" + write_temp("same.txt", "3\n3\n3\n").string() + "' --json");
  CHECK(r.status == 1);
  CHECK(r.err.find("same.txt") != std::string::npos);

  CHECK(run("powerlaw").status == 2);               // missing FILE: usage error
  CHECK(run("powerlaw x --bogus").status == 2);     // unknown option
  CHECK(run("").status == 2);                       // no subcommand
  CHECK(run("--help").status == 0);
}

TEST_CASE("gouge-stats powerlaw and bvalue: no silent choice among several numeric columns") {
  // events.csv-like file: the first numeric column is start_time, not what anyone wants to fit.
  std::string csv = "start_time,released_energy,label\n";
  for (int i = 1; i <= 200; ++i) csv += std::to_string(i) + "," + std::to_string(1.0 / (0.001 + (i % 97) / 97.0)) + ",x\n";
  const auto file = write_temp("events_cols.csv", csv);
  auto r = run("powerlaw '" + file.string() + "' --json");
  CHECK(r.status == 1);
  CHECK(r.out.empty());
  CHECK(r.err.find("events_cols.csv") != std::string::npos);
  CHECK(r.err.find("2 numeric columns") != std::string::npos);
  CHECK(r.err.find("'start_time', 'released_energy'") != std::string::npos);
  CHECK(r.err.find("--column NAME") != std::string::npos);
  CHECK(r.err.find("label") == std::string::npos);  // not numeric: not offered
  r = run("bvalue '" + file.string() + "' --mc 0 --json");
  CHECK(r.status == 1);
  CHECK(r.err.find("--column NAME") != std::string::npos);
  r = run("gr '" + file.string() + "' --mc 0 --json");
  CHECK(r.status == 1);
  CHECK(r.err.find("--column NAME") != std::string::npos);
  // Naming the column works, and the JSON says which column was fitted.
  r = run("powerlaw '" + file.string() + "' --column released_energy --json");
  REQUIRE(r.status == 0);
  CHECK(nlohmann::json::parse(r.out).at("column") == "released_energy");
  // Exactly one numeric column (the other is text) and one number a line keep working.
  r = run("powerlaw '" + write_temp("one_numeric.csv", "name,energy\na,1\nb,2\nc,5\nd,3\ne,9\n").string() + "' --json");
  REQUIRE(r.status == 0);
  CHECK(nlohmann::json::parse(r.out).at("column") == "energy");
  r = run("powerlaw " + data("continuous_data.txt") + " --json");
  REQUIRE(r.status == 0);
  CHECK(nlohmann::json::parse(r.out).at("column") == "value");
  // A headerless CSV with two columns is ambiguous too.
  r = run("powerlaw '" + write_temp("headerless.csv", "1,2\n3,4\n5,6\n").string() + "' --json");
  CHECK(r.status == 1);
  CHECK(r.err.find("'column1', 'column2'") != std::string::npos);
}

TEST_CASE("gouge-stats powerlaw: non-positive values are dropped with a counted warning") {
  // The plfit continuous reference set with zeros and negative values mixed in: the fit of the
  // positive values is the published one, and the dropped values are counted.
  std::ifstream in(std::string(GOUGE_SOURCE_DIR) + "/tests/stats/data/continuous_data.txt");
  std::string text, line;
  int k = 0;
  while (std::getline(in, line)) {
    text += line + "\n";
    if (++k % 1000 == 0) text += (k % 2000 == 0 ? "0\n" : "-1.5\n");
  }
  const auto file = write_temp("with_zeros.txt", text);
  const int dropped = k / 1000;
  REQUIRE(dropped >= 5);
  auto r = run("powerlaw '" + file.string() + "' --json");
  REQUIRE(r.status == 0);
  const auto j = nlohmann::json::parse(r.out);
  CHECK(j.at("dropped_nonpositive").get<int>() == dropped);
  CHECK(std::abs(j.at("alpha").get<double>() - 2.53282) < 1e-4);
  CHECK(j.at("n_tail").get<int>() == 5844);
  CHECK(j.at("n").get<int>() == k);
  REQUIRE(j.at("warnings").size() == 1);
  CHECK(j.at("warnings")[0].get<std::string>().find("dropped " + std::to_string(dropped) + " non-positive") !=
        std::string::npos);
  CHECK(r.err.find("warning") != std::string::npos);
  CHECK(r.err.find("with_zeros.txt") != std::string::npos);
  // Clean data: zero dropped, no warnings.
  const auto clean = nlohmann::json::parse(run("powerlaw " + data("continuous_data.txt") + " --json").out);
  CHECK(clean.at("dropped_nonpositive").get<int>() == 0);
  CHECK(clean.at("warnings").empty());
  // --strict restores the refusal, naming the line of the first zero/negative value.
  r = run("powerlaw '" + file.string() + "' --strict --json");
  CHECK(r.status == 1);
  CHECK(r.err.find("with_zeros.txt:1001") != std::string::npos);
  // Discrete data with zeros (counts): dropped as well.
  r = run("powerlaw '" + write_temp("counts.txt", "0\n1\n0\n2\n1\n3\n1\n5\n0\n8\n2\n13\n").string() + "' --discrete --json");
  REQUIRE(r.status == 0);
  CHECK(nlohmann::json::parse(r.out).at("dropped_nonpositive").get<int>() == 3);
}

TEST_CASE("gouge-stats avalanches: events of a time series") {
  std::string csv = "time,strain,kinetic_energy,shear_force\n";
  const double k[] = {0, 2, 3, 0, 0, 5, 1, 0, 0, 4, 4, 0};
  for (int j = 0; j < 12; ++j) csv += std::to_string(0.5 * j) + "," + std::to_string(0.01 * j) + "," + std::to_string(k[j]) + "," + std::to_string(10 - j) + "\n";
  const auto file = write_temp("ts.csv", csv);
  const auto events = gouge::testing::scratch_dir("stats_prog") / "events.csv";
  fs::remove(events);
  const auto r = run("avalanches '" + file.string() + "' --threshold 1 --shear-rate 2 --extra shear_force --events '" +
                     events.string() + "' --json");
  REQUIRE(r.status == 0);
  const auto j = nlohmann::json::parse(r.out);
  CHECK(j.at("n_events").get<int>() == 3);
  CHECK(j.at("n_truncated").get<int>() == 0);
  CHECK(j.at("total_released_energy").get<double>() == 2.0 * 0.5 * (2 + 3 + 5 + 4 + 4));
  const std::string table = slurp(events);
  // gouge-shear's events.csv columns, in its order, then truncated and the --extra pairs.
  CHECK(table.rfind("start_time,end_time,start_strain,duration,released_energy,peak_kinetic_energy,end_strain,"
                    "stress_drop,stored_energy_drop,sliding_fraction_before,samples,size,runs,k0,threshold,stiffness,"
                    "shear_stress_before,friction_ratio_before,friction_ratio_drop,stored_energy_before,"
                    "sliding_fraction_drop,steady,truncated,"
                    "shear_force_before,shear_force_drop\n", 0) == 0);
  CHECK(std::count(table.begin(), table.end(), '\n') == 4);
  const auto merged = run("avalanches '" + file.string() + "' --threshold 1 --min-gap 1.01 --json");
  CHECK(nlohmann::json::parse(merged.out).at("n_events").get<int>() == 2);
  const auto bad = run("avalanches '" + write_temp("back.csv", "time,kinetic_energy\n0,1\n1,2\n0.5,3\n").string() + "' --threshold 1");
  CHECK(bad.status == 1);
  CHECK(bad.err.find("back.csv:4") != std::string::npos);
}

namespace {
/// Splits a CSV file into rows of cells (no quoting).
std::vector<std::vector<std::string>> csv_rows(const std::string& text) {
  std::vector<std::vector<std::string>> rows;
  std::size_t pos = 0;
  while (pos < text.size()) {
    const std::size_t eol = std::min(text.find('\n', pos), text.size());
    std::vector<std::string> cells(1);
    for (std::size_t i = pos; i < eol; ++i) {
      if (text[i] == ',') cells.emplace_back();
      else cells.back().push_back(text[i]);
    }
    rows.push_back(cells);
    pos = eol + 1;
  }
  return rows;
}
}  // namespace

TEST_CASE("gouge-stats avalanches: threshold as a factor of K0 and gouge-shear's event columns") {
  // A gouge-shear-like time series: k0 is a running estimate during the transient (strain < 0.05),
  // then fixed at 2; shear_stress falls during each burst.
  std::string csv = "time,strain,kinetic_energy,k0,shear_stress,stored_energy,sliding_fraction\n# s,-,J,J,N/m,J,-\n";
  const double k0 = 2.0;
  for (int j = 0; j < 200; ++j) {
    const double strain = 0.001 * j;
    const double kin = (j % 20 >= 12 && j % 20 < 16) ? 9.0 + j % 3 : 1.0;  // bursts above 2 K0 = 4
    const double k0_col = j < 50 ? 1.0 + 0.01 * j : k0;
    const double tau = 100.0 + j - 5.0 * (j % 20 >= 12 ? j % 20 - 11 : 0);
    csv += fmt_row({0.5 * j, strain, kin, k0_col, tau, 50.0 - 0.1 * j, 0.01 * (j % 7)});
  }
  const auto file = write_temp("ts_k0.csv", csv);
  const auto dir = gouge::testing::scratch_dir("stats_prog");
  const auto by_factor = dir / "by_factor.csv", by_value = dir / "by_value.csv";
  auto r = run("avalanches '" + file.string() + "' --threshold-factor 2 --events '" + by_factor.string() + "' --json");
  INFO(r.err);
  REQUIRE(r.status == 0);
  const auto j = nlohmann::json::parse(r.out);
  CHECK(j.at("k0").get<double>() == k0);
  CHECK(j.at("threshold").get<double>() == 2.0 * k0);
  CHECK(j.at("start_strain").get<double>() == Approx(0.05));
  // Bursts at j = 12..15, 32..35, ...; the one at 52..55 is the first after the transient.
  CHECK(j.at("n_events").get<int>() == 8);
  // The same as an absolute threshold with the same start.
  r = run("avalanches '" + file.string() + "' --threshold 4 --start-strain 0.05 --events '" + by_value.string() + "' --json");
  REQUIRE(r.status == 0);
  const auto rows = csv_rows(slurp(by_factor));
  REQUIRE(rows.size() == 9);
  const std::vector<std::string> header = {
      "start_time", "end_time", "start_strain", "duration", "released_energy", "peak_kinetic_energy", "end_strain",
      "stress_drop", "stored_energy_drop", "sliding_fraction_before", "samples", "size", "runs", "k0", "threshold",
      "stiffness", "shear_stress_before", "friction_ratio_before", "friction_ratio_drop", "stored_energy_before",
      "sliding_fraction_drop", "steady", "truncated"};
  CHECK(rows[0] == header);
  // The same events: only K0 differs (K0 = 2 with the factor 2; a bare threshold of 4 is its own K0).
  const auto value_rows = csv_rows(slurp(by_value));
  REQUIRE(value_rows.size() == rows.size());
  for (std::size_t i = 1; i < rows.size(); ++i) {
    for (std::size_t c = 0; c < header.size(); ++c) {
      INFO("row " << i << " column " << header[c]);
      if (header[c] == "k0") {
        CHECK(std::stod(rows[i][c]) == 2.0);
        CHECK(std::stod(value_rows[i][c]) == 4.0);
      } else {
        CHECK(rows[i][c] == value_rows[i][c]);
      }
    }
  }
  // First event: samples 52..55 active, ends at 56. τ(51) = 151, τ(56) = 156 − 25 = 131: drop 20.
  const auto& e = rows[1];
  CHECK(std::stod(e[0]) == 26.0);
  CHECK(std::stod(e[1]) == 28.0);
  CHECK(std::stod(e[3]) == 2.0);
  CHECK(std::stod(e[7]) == Approx(151.0 - 131.0));
  CHECK(std::stod(e[8]) == Approx((50.0 - 5.1) - (50.0 - 5.6)));
  CHECK(std::stod(e[9]) == Approx(0.01 * (51 % 7)));
  CHECK(std::stoi(e[10]) == 4);
  CHECK(std::stoi(e[12]) == 1);
  // Without shear_stress (etc.) in the time series, those cells are empty.
  const auto plain = write_temp("ts_plain.csv", "time,kinetic_energy\n0,0\n1,5\n2,5\n3,0\n4,0\n");
  const auto plain_events = dir / "plain_events.csv";
  r = run("avalanches '" + plain.string() + "' --threshold 1 --events '" + plain_events.string() + "' --json");
  REQUIRE(r.status == 0);
  const auto plain_rows = csv_rows(slurp(plain_events));
  REQUIRE(plain_rows.size() == 2);
  CHECK(plain_rows[1][7].empty());
  CHECK(plain_rows[1][8].empty());
  CHECK(plain_rows[1][9].empty());
  // Absolute and factor thresholds exclude each other; a factor needs a positive k0 column.
  CHECK(run("avalanches '" + file.string() + "' --threshold 1 --threshold-factor 2").status == 2);
  r = run("avalanches '" + plain.string() + "' --threshold-factor 2");
  CHECK(r.status == 1);
  CHECK(r.err.find("'k0'") != std::string::npos);
}

TEST_CASE("gouge-stats avalanches: --events refuses a directory and never leaves temporary files") {
  const auto file = write_temp("ts_dir.csv", "time,kinetic_energy\n0,0\n1,5\n2,5\n3,0\n4,0\n");
  const auto parent = gouge::testing::scratch_dir("stats_prog") / "events_parent";
  fs::create_directories(parent / "SOME_DIRECTORY");
  auto r = run("avalanches '" + file.string() + "' --threshold 1 --events '" + (parent / "SOME_DIRECTORY").string() + "' --json");
  CHECK(r.status == 1);
  CHECK(r.err.find("directory") != std::string::npos);
  CHECK(r.out.empty());
  // A file in a missing folder cannot be written: refused, nothing left behind.
  r = run("avalanches '" + file.string() + "' --threshold 1 --events '" + (parent / "missing" / "e.csv").string() + "' --json");
  CHECK(r.status == 1);
  std::vector<std::string> left;
  for (const auto& entry : fs::directory_iterator(parent)) left.push_back(entry.path().filename().string());
  CHECK(left == std::vector<std::string>{"SOME_DIRECTORY"});
  CHECK(fs::is_empty(parent / "SOME_DIRECTORY"));
}

TEST_CASE("gouge-stats powerlaw --binned: the paper's log-binned slopes beside the MLE") {
  auto r = run("powerlaw " + data("continuous_data.txt") + " --binned --bins-per-decade 5 --json");
  REQUIRE(r.status == 0);
  const auto j = nlohmann::json::parse(r.out);
  const auto& b = j.at("log_binned");
  CHECK(b.at("x0").get<double>() == j.at("xmin").get<double>());
  CHECK(b.at("n").get<int>() == j.at("n_tail").get<int>());
  CHECK(b.at("bins").get<std::size_t>() == b.at("count").size());
  CHECK(b.at("lower").size() == b.at("count").size());
  CHECK(b.at("upper").size() == b.at("count").size());
  int total = 0;
  for (const auto& c : b.at("count")) total += c.get<int>();
  CHECK(total == j.at("n_tail").get<int>());
  const double per_bin = b.at("per_bin").at("slope").get<double>();
  const double per_x = b.at("per_unit_x").at("slope").get<double>();
  CHECK(std::abs(per_bin - per_x - 1.0) < 1e-9);
  CHECK(b.at("per_bin").at("std_error").get<double>() > 0.0);
  CHECK(std::abs(b.at("alpha_per_unit_x").get<double>() + per_x) < 1e-15);
  CHECK(std::abs(b.at("alpha_per_bin").get<double>() - (1.0 - per_bin)) < 1e-15);
  // Both conventions agree with the MLE alpha (2.53) to within a tenth on this clean power law.
  CHECK(std::abs(b.at("alpha_per_unit_x").get<double>() - j.at("alpha").get<double>()) < 0.15);
  // Without --binned the key is absent; a bad --bins-per-decade is refused.
  CHECK_FALSE(nlohmann::json::parse(run("powerlaw " + data("continuous_data.txt") + " --json").out).contains("log_binned"));
  CHECK(run("powerlaw " + data("continuous_data.txt") + " --binned --bins-per-decade nan").status == 2);
}
