// Runs the built gouge-stats seismic subcommands (bvalue, gr, omori, etas, aftershocks,
// conditional) on data files and on bad input; results must equal the library's.
#include <gouge/stats/bvalue.hpp>
#include <gouge/stats/omori.hpp>
#include <gouge/stats/random.hpp>
#include <gouge/stats/table.hpp>

#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include "support/run_program.hpp"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace {
namespace fs = std::filesystem;
namespace gs = gouge::stats;
using nlohmann::json;

using Result = gouge::testing::ProgramResult;

/// Runs gouge-stats with the arguments (a shell fragment); exit status, stdout, stderr.
Result run(const std::string& args) { return gouge::testing::run_program(GOUGE_STATS_PROGRAM, args); }

std::string data(const std::string& name) { return std::string("'") + GOUGE_SOURCE_DIR + "/tests/stats/data/" + name + "'"; }

std::string write_temp(const std::string& name, const std::string& text) {
  const fs::path p = gouge::testing::scratch_dir("seismic_prog") / name;
  std::ofstream(p) << text;
  return std::string("'").append(p.string()).append("'");
}

json run_json(const std::string& args) {
  const Result r = run(args + " --json");
  INFO(args << "\n" << r.err);
  REQUIRE(r.status == 0);
  return json::parse(r.out);
}
}  // namespace

TEST_CASE("gouge-stats bvalue and gr: reference b-values and the documented keys") {
  const std::string file = data("simulated_magnitudes.csv");
  const std::string col = " --column 'b_value = 1'";  // the file has three numeric columns
  const json c = run_json("bvalue " + file + col + " --mc 0 --dm 0.1");
  CHECK(std::abs(c.at("b").get<double>() - 0.9985052730956719) < 1e-7);
  CHECK(c.at("n").get<int>() == 6278);
  CHECK(c.at("method") == "classic");
  for (const char* key : {"std", "a", "mc", "aki_std", "energy_pdf_exponent"}) CHECK(c.contains(key));
  const json mp = run_json("bvalue " + file + " --column 'b_value = 1' --mc 0 --dm 0.1 --dmc 0.3 --method more-positive");
  CHECK(std::abs(mp.at("b").get<double>() - 1.03259579513585) < 1e-7);
  const json u = run_json("bvalue " + file + col + " --mc 0 --dm 0.1 --method utsu");
  CHECK(std::abs(u.at("b").get<double>() - 0.9941299341459253) < 1e-7);
  const json mx = run_json("bvalue " + file + col + " --mc maxc --mc-correction 0.2 --dm 0.1");
  const auto m = gs::read_column(std::string(GOUGE_SOURCE_DIR) + "/tests/stats/data/simulated_magnitudes.csv");
  CHECK(mx.at("mc").get<double>() == Approx(gs::mc_max_curvature(m, 0.1, 0.2)));
  CHECK(mx.at("b").get<double>() == Approx(gs::b_value(m, {.mc = gs::mc_max_curvature(m, 0.1, 0.2), .dm = 0.1}).b));
  const json g = run_json("gr " + file + col + " --mc 0 --dm 0.1");
  CHECK(g.at("b").get<double>() == Approx(c.at("b").get<double>()));
  std::size_t total = 0;
  for (const auto& bin : g.at("bins")) total += bin.at("count").get<std::size_t>();
  CHECK(total == 6278);
  CHECK(g.at("bins").front().at("cumulative").get<std::size_t>() == 6278);
}

TEST_CASE("gouge-stats omori and etas on the SAPP catalogue") {
  const std::string file = data("main2003JUL26.csv");
  const json e = run_json("etas " + file + " --mag-threshold 2.5 --mz 6.2 --start 0.01 --end 18.68 --no-background");
  CHECK(e.at("K").get<double>() == Approx(69.845).epsilon(1e-3));
  CHECK(e.at("c").get<double>() == Approx(0.040761).epsilon(1e-3));
  CHECK(e.at("alpha").get<double>() == Approx(2.8263).epsilon(1e-3));
  CHECK(e.at("p").get<double>() == Approx(1.0024).epsilon(1e-3));
  CHECK(e.at("loglikelihood").get<double>() == Approx(1806.1607).margin(1e-3));
  CHECK(e.at("mu").get<double>() == 0.0);
  const json o = run_json("omori " + file + " --mag-threshold 2.5 --start 0.01 --end 18.68");
  for (const char* key : {"K", "c", "p", "loglikelihood", "aic", "K_std", "c_std", "p_std", "n", "ks_p_value"})
    CHECK(o.contains(key));
  CHECK(o.at("n").get<int>() == 536);
  CHECK(o.at("p").get<double>() > 0.8);
  CHECK(o.at("p").get<double>() < 1.2);
}

TEST_CASE("gouge-stats aftershocks and conditional on gouge-shear style files") {
  gs::Rng rng(5);
  std::ostringstream events;
  events << "start_time,end_time,start_strain,duration,released_energy,peak_kinetic_energy\n";
  std::vector<double> starts;
  double t0 = 0.0;
  for (int s = 0; s < 40; ++s) {
    events << t0 << ',' << t0 + 0.1 << ",0,0.1,1000000,1\n";
    starts.push_back(t0);
    for (double dt : gs::sample_omori(rng, 30.0, 1.0, 1.2, 0.5, 400.0)) {
      events << t0 + dt << ',' << t0 + dt + 0.1 << ",0,0.1," << 1.0 + gs::uniform01(rng) << ",1\n";
      starts.push_back(t0 + dt);
    }
    t0 += 400.0;
  }
  const std::string ev = write_temp("events.csv", events.str());
  const json a = run_json("aftershocks " + ev + " --start 0.5");
  CHECK(a.at("n_sequences").get<int>() == 40);
  CHECK(a.at("p").get<double>() == Approx(1.2).margin(0.2));
  CHECK(a.at("mle").at("p").get<double>() == Approx(1.2).margin(4.0 * a.at("mle").at("p_std").get<double>()));
  for (const char* key : {"d", "histogram", "bath", "productivity"}) CHECK(a.contains(key));

  // A run sheared at 1e-3 per unit time, friction ratio rising towards each event.
  std::ostringstream ts;
  ts << "time,strain,kinetic_energy,k0,shear_force,normal_force,stored_energy,sliding_fraction\n";
  for (int i = 0; i <= 16000; ++i) {
    const double t = i;
    ts << t << ',' << 1e-3 * t << ",0,0," << 0.3 + 0.1 * std::sin(t / 50.0) << ",1,0,0\n";
  }
  const std::string series = write_temp("timeseries.csv", ts.str());
  const json c = run_json("conditional " + series + " " + ev + " --dgamma 0.016 --variable friction --bins 8");
  CHECK(c.at("dt").get<double>() == Approx(16.0));
  CHECK(c.at("n_intervals").get<int>() == 999);
  const auto& bayes = c.at("bins").at("p_a_given_x_bayes");
  const auto& direct = c.at("bins").at("p_a_given_x_direct");
  REQUIRE(bayes.size() == 8);
  for (std::size_t b = 0; b < 8; ++b)
    if (!bayes[b].is_null()) CHECK(bayes[b].get<double>() == Approx(direct[b].get<double>()).epsilon(1e-12));
  for (const char* key : {"p_a", "q", "normal"}) CHECK(c.contains(key));
  const json k = run_json("conditional " + series + " " + ev + " --variable stiffness");
  CHECK(k.at("shear_column") == "shear_force");
}

TEST_CASE("gouge-stats seismic subcommands refuse bad input with a message naming the file and line") {
  const std::string empty = write_temp("empty.txt", "");
  Result r = run("bvalue " + empty + " --json");
  CHECK(r.status == 1);
  CHECK_THAT(r.err, Catch::Contains("empty.txt"));
  CHECK(r.out.empty());
  r = run("bvalue " + write_temp("word.txt", "1.0\n1.2\nabc\n") + " --mc 1 --json");
  CHECK(r.status == 1);
  CHECK_THAT(r.err, Catch::Contains("word.txt:3"));
  r = run("aftershocks " + write_temp("ev0.csv", "start_time,released_energy\n1,5\n2,0\n3,1\n") + " --json");
  CHECK(r.status == 1);
  CHECK_THAT(r.err, Catch::Contains("ev0.csv:3"));
  r = run("omori " + write_temp("unsorted.csv", "time\n1\n3\n2\n4\n") + " --json");
  CHECK(r.status == 1);
  CHECK_THAT(r.err, Catch::Contains("unsorted.csv:4"));
  r = run("etas " + write_temp("nomag.csv", "time\n1\n2\n3\n") + " --json");
  CHECK(r.status == 1);
  CHECK_THAT(r.err, Catch::Contains("magnitude"));
  r = run("bvalue " + data("simulated_magnitudes.csv") + " --column 'b_value = 1' --method aki --json");
  CHECK(r.status == 2);
  r = run("bvalue " + data("simulated_magnitudes.csv") + " --column 'b_value = 1' --mc high --json");
  CHECK(r.status == 2);
  r = run("omori " + write_temp("few.csv", "time\n1\n") + " --json");
  CHECK(r.status == 1);
  CHECK_THAT(r.err, Catch::Contains("few.csv"));
  // Too few aftershocks for the fits: null results with a warning, not a failure.
  r = run("aftershocks " + write_temp("ev1.csv", "start_time,released_energy\n1,100\n2,1\n3,100\n") + " --json");
  CHECK(r.status == 0);
  CHECK_THAT(r.err, Catch::Contains("warning") && Catch::Contains("ev1.csv"));
  const json j = json::parse(r.out);
  CHECK(j.at("mle").is_null());
  CHECK(j.at("p").is_null());
  CHECK(j.at("warnings").size() == 2);
  CHECK(j.at("n_sequences").get<int>() == 2);
}
