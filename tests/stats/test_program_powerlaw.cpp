// Runs the built gouge-stats (powerlaw, avalanches) on data files and on bad input.
#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include "support/run_program.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>

namespace {
namespace fs = std::filesystem;
using gouge::testing::slurp;

/// Runs gouge-stats with the arguments (a shell fragment) and collects exit status and output.
gouge::testing::ProgramResult run(const std::string& args) { return gouge::testing::run_program(GOUGE_STATS_PROGRAM, args); }

std::string data(const std::string& name) { return std::string("'") + GOUGE_SOURCE_DIR + "/tests/stats/data/" + name + "'"; }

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

  r = run("powerlaw '" + write_temp("neg.txt", "1\n2\n0\n4\n").string() + "' --json");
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
  CHECK(table.rfind("start_time,end_time,start_strain,end_strain,duration,released_energy", 0) == 0);
  CHECK(std::count(table.begin(), table.end(), '\n') == 4);
  const auto merged = run("avalanches '" + file.string() + "' --threshold 1 --min-gap 1.01 --json");
  CHECK(nlohmann::json::parse(merged.out).at("n_events").get<int>() == 2);
  const auto bad = run("avalanches '" + write_temp("back.csv", "time,kinetic_energy\n0,1\n1,2\n0.5,3\n").string() + "' --threshold 1");
  CHECK(bad.status == 1);
  CHECK(bad.err.find("back.csv:4") != std::string::npos);
}
