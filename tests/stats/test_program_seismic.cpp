// Runs the built gouge-stats seismic subcommands (bvalue, gr, omori, etas, aftershocks,
// conditional) on data files and on bad input; results must equal the library's.
#include <gouge/stats/bvalue.hpp>
#include <gouge/stats/omori.hpp>
#include <gouge/stats/random.hpp>
#include <gouge/stats/table.hpp>

#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include "support/run_program.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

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
  CHECK(a.at("mle").at("converged").get<bool>());  // a true Omori sequence: inside the bounds
  CHECK(a.at("warnings").empty());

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

TEST_CASE("gouge-stats: numeric options are validated, naming the option") {
  const std::string ts = write_temp("ts_opts.csv", "time,strain,kinetic_energy,k0\n0,0,0,1\n1,0.1,5,1\n2,0.2,5,1\n3,0.3,0,1\n4,0.4,0,1\n");
  const std::string ev = write_temp("ev_opts.csv", "start_time,released_energy\n1,100\n2,1\n3,100\n4,2\n");
  const std::string sapp = data("main2003JUL26.csv");
  const std::string mags = data("simulated_magnitudes.csv") + " --column 'b_value = 1'";
  struct Case {
    std::string args, option;
  };
  const std::vector<Case> cases = {
      {"avalanches " + ts + " --threshold nan", "--threshold"},
      {"avalanches " + ts + " --threshold inf", "--threshold"},
      {"avalanches " + ts + " --threshold-factor nan", "--threshold-factor"},
      {"avalanches " + ts + " --threshold-factor -1", "--threshold-factor"},
      {"avalanches " + ts + " --threshold 1 --shear-rate nan", "--shear-rate"},
      {"avalanches " + ts + " --threshold 1 --min-gap nan", "--min-gap"},
      {"avalanches " + ts + " --sweep nan,1", "--sweep"},
      {"avalanches " + ts + " --sweep 1,2 --sweep-gaps 0,nan", "--sweep-gaps"},
      {"etas " + sapp + " --mz nan", "--mz"},
      {"etas " + sapp + " --start nan", "--start"},
      {"omori " + sapp + " --end nan", "--end"},
      {"omori " + sapp + " --mag-threshold nan", "--mag-threshold"},
      {"aftershocks " + ev + " --start nan", "--start"},
      {"aftershocks " + ev + " --ratio nan", "--ratio"},
      {"aftershocks " + ev + " --bins-per-decade 1e300", "--bins-per-decade"},
      {"bvalue " + mags + " --dm nan", "--dm"},
      {"bvalue " + mags + " --dmc nan", "--dmc"},
      {"bvalue " + mags + " --mc-correction nan", "--mc-correction"},
      {"bvalue " + mags + " --mc nan", "--mc"},
      {"conditional " + ts + " " + ev + " --dgamma nan", "--dgamma"},
      {"conditional " + ts + " " + ev + " --bins 4000000000", "--bins"},
      {"powerlaw " + data("continuous_data.txt") + " --xmin nan", "--xmin"},
      {"powerlaw " + data("continuous_data.txt") + " --scale nan", "--scale"},
      {"powerlaw " + data("continuous_data.txt") + " --bootstrap 100000000000", "--bootstrap"},
  };
  for (const auto& c : cases) {
    INFO(c.args);
    const Result r = run(c.args + " --json");
    CHECK(r.status == 2);
    CHECK(r.out.empty());
    CHECK_THAT(r.err, Catch::Contains(c.option));
  }
  // The messages say what is wrong.
  CHECK_THAT(run("avalanches " + ts + " --threshold nan").err, Catch::Contains("not a finite number"));
  CHECK_THAT(run("powerlaw " + data("continuous_data.txt") + " --xmin 0").err,
             Catch::Contains("--xmin") && Catch::Contains("must be > 0"));
}

TEST_CASE("gouge-stats: no option makes memory grow without bound; misleading messages fixed") {
  const std::string mags = data("simulated_magnitudes.csv") + " --column 'b_value = 1'";
  // gr with a tiny bin width would need ~10^9 bins: refused with the limit named.
  for (const char* dm : {"1e-8", "1e-9"}) {
    const Result r = run("gr " + mags + " --mc 0 --dm " + dm + " --json");
    CHECK(r.status == 1);
    CHECK_THAT(r.err, Catch::Contains("limit") && Catch::Contains("dm"));
  }
  const Result st = run("bvalue " + mags + " --mc stability --dm 1e-9 --json");
  CHECK(st.status == 1);
  CHECK_THAT(st.err, Catch::Contains("limit"));
  // bvalue with a bin width far below the resolution of the data is the continuous estimate (the
  // bin index used to overflow a 64-bit integer and give a wrong Mc and b).
  const json continuous = run_json("bvalue " + mags + " --mc 0 --dm 0");
  const json tiny = run_json("bvalue " + mags + " --mc 0 --dm 1e-20");
  CHECK(tiny.at("b").get<double>() == Approx(continuous.at("b").get<double>()).epsilon(1e-9));
  CHECK(tiny.at("n").get<int>() == continuous.at("n").get<int>());
  const auto m = gs::read_table(std::string(GOUGE_SOURCE_DIR) + "/tests/stats/data/simulated_magnitudes.csv").column("b_value = 1");
  const json maxc = run_json("bvalue " + mags + " --mc maxc --dm 1e-20");
  // Every magnitude is its own bin: maximum curvature picks the smallest (first mode).
  CHECK(maxc.at("mc").get<double>() == Approx(*std::min_element(m.begin(), m.end())).epsilon(1e-12));
  CHECK(std::isfinite(maxc.at("b").get<double>()));
  // conditional: a bin count above 10^6 is refused (usage error), 10^6 itself is accepted by the option.
  // omori/etas: start after end says so; an absurd end is refused; all times equal is refused with the reason.
  const std::string sapp = data("main2003JUL26.csv");
  Result r = run("omori " + sapp + " --start 5 --end 2 --json");
  CHECK(r.status == 1);
  CHECK_THAT(r.err, Catch::Contains("start > end"));
  CHECK_THAT(r.err, !Catch::Contains("at least 3"));
  r = run("etas " + sapp + " --mag-threshold 2.5 --start 5 --end 2 --json");
  CHECK(r.status == 1);
  CHECK_THAT(r.err, Catch::Contains("start > end"));
  r = run("etas " + sapp + " --mag-threshold 2.5 --mz 6.2 --start 0.01 --end 1e300 --json");
  CHECK(r.status == 1);
  CHECK_THAT(r.err, Catch::Contains("--end") && Catch::Contains("unreasonable"));
  r = run("omori " + sapp + " --mag-threshold 2.5 --start 0.01 --end 1e300 --json");
  CHECK(r.status == 1);
  CHECK_THAT(r.err, Catch::Contains("unreasonable"));
  r = run("omori " + write_temp("same_times.csv", "time\n5\n5\n5\n5\n5\n") + " --json");
  CHECK(r.status == 1);
  CHECK_THAT(r.err, Catch::Contains("same_times.csv") && Catch::Contains("all 5 event times are equal"));
}

TEST_CASE("gouge-stats: fits at a bound or not converged say so") {
  // An accelerating cluster after one event: the Omori rate wants to increase (p runs to its
  // lower bound -2, c to 0); ETAS with mu = 0 pushes p to its upper bound 10.
  std::string csv = "time,magnitude\n0,6\n100,1\n";
  double t = 100.0;
  for (int i = 0; i < 40; ++i) {
    t += 0.02 * std::pow(1.15, i);
    csv += std::to_string(t) + ",1\n";
  }
  const std::string file = write_temp("cluster.csv", csv);
  Result r = run("omori " + file + " --json");
  REQUIRE(r.status == 0);
  json o = json::parse(r.out);
  CHECK_FALSE(o.at("converged").get<bool>());
  REQUIRE_FALSE(o.at("warnings").empty());
  CHECK_THAT(o.at("warnings")[0].get<std::string>(), Catch::Contains("p = -2 at its bound -2"));
  CHECK_THAT(r.err, Catch::Contains("warning") && Catch::Contains("cluster.csv"));
  r = run("etas " + file + " --start 100.001 --mz 1 --no-background --json");
  REQUIRE(r.status == 0);
  const json e = json::parse(r.out);
  CHECK_FALSE(e.at("converged").get<bool>());
  bool names_p = false;
  for (const auto& w : e.at("warnings")) names_p = names_p || w.get<std::string>().find("p = 10 at its bound 10") != std::string::npos;
  CHECK(names_p);
  // The published fits converge inside their bounds and carry no warning.
  const json ref = run_json("etas " + data("main2003JUL26.csv") + " --mag-threshold 2.5 --mz 6.2 --start 0.01 --end 18.68 --no-background");
  CHECK(ref.at("converged").get<bool>());
  CHECK(ref.at("warnings").empty());
  o = run_json("omori " + data("main2003JUL26.csv") + " --mag-threshold 2.5 --start 0.01 --end 18.68");
  CHECK(o.at("converged").get<bool>());
  CHECK(o.at("warnings").empty());
}

TEST_CASE("gouge-stats powerlaw --compare: alternatives at their bounds are flagged") {
  // Moby Dick: the log-normal runs to mu = -10^4 and the stretched exponential to beta -> 0,
  // the limits in which both become a power law (docs/statistics.md).
  const Result r = run("powerlaw " + data("words.txt") + " --discrete --compare --json");
  REQUIRE(r.status == 0);
  const json j = json::parse(r.out);
  const json& ln = j.at("compare").at("lognormal");
  CHECK_FALSE(ln.at("converged").get<bool>());
  bool mu_named = false;
  for (const auto& w : ln.at("warnings")) mu_named = mu_named || w.get<std::string>().find("mu = -9") != std::string::npos;
  CHECK(mu_named);
  CHECK_THAT(ln.at("warnings").dump(), Catch::Contains("at its bound -10000"));
  const json& se = j.at("compare").at("stretched_exponential");
  CHECK_FALSE(se.at("converged").get<bool>());
  CHECK_THAT(se.at("warnings").dump(), Catch::Contains("beta") && Catch::Contains("0.001"));
  // The exponential has a closed form and the truncated power law converges here.
  CHECK(j.at("compare").at("exponential").at("converged").get<bool>());
  CHECK(j.at("compare").at("truncated_power_law").at("converged").get<bool>());
  CHECK(j.at("compare").at("truncated_power_law").at("warnings").empty());
  // The top-level warnings say that those comparisons are not meaningful, and go to stderr.
  CHECK_THAT(j.at("warnings").dump(), Catch::Contains("lognormal is not meaningful"));
  CHECK_THAT(r.err, Catch::Contains("not meaningful"));
}

TEST_CASE("gouge-stats conditional: binning, range, strain window and the per-interval table") {
  // F_s/F_n rises slowly with occasional spikes (skewed), events every ~50 s.
  gs::Rng rng(9);
  std::ostringstream ts, ev;
  ts << "time,strain,kinetic_energy,k0,shear_force,normal_force\n";
  for (int i = 0; i <= 20000; ++i) {
    const double t = i;
    const double spike = gs::uniform01(rng) < 0.02 ? 3.0 : 0.0;
    ts << t << ',' << 1e-3 * t << ",0,0," << 0.3 + 0.05 * std::sin(t / 40.0) + spike << ",1\n";
  }
  ev << "start_time,released_energy\n";
  for (double t = 7.0; t < 20000.0; t += 20.0 + 60.0 * gs::uniform01(rng)) ev << t << ",1\n";
  const std::string series = write_temp("ts_cond.csv", ts.str());
  const std::string events = write_temp("ev_cond.csv", ev.str());
  const std::string base = "conditional " + series + " " + events + " --dgamma 0.016 --variable friction";
  const json lin = run_json(base);
  CHECK(lin.at("binning") == "linear");
  CHECK(lin.at("n_outside").get<int>() == 0);
  const json q = run_json(base + " --binning quantile --bins 10");
  std::size_t lo_count = 1000000, hi_count = 0, total = 0;
  for (const auto& c : q.at("bins").at("count_x")) {
    lo_count = std::min(lo_count, c.get<std::size_t>());
    hi_count = std::max(hi_count, c.get<std::size_t>());
    total += c.get<std::size_t>();
  }
  CHECK(total == q.at("n_intervals").get<std::size_t>());
  CHECK(hi_count - lo_count <= 2);
  const json lg = run_json(base + " --binning log --bins 5");
  CHECK(lg.at("bins").at("edges").size() == 6);
  // A range: intervals outside it are counted, not binned.
  const json r = run_json(base + " --range 0.25,0.35");
  CHECK(r.at("range")[0].get<double>() == 0.25);
  CHECK(r.at("range")[1].get<double>() == 0.35);
  CHECK(r.at("n_outside").get<int>() > 0);
  CHECK(r.at("n_intervals").get<int>() + r.at("n_outside").get<int>() == lin.at("n_intervals").get<int>());
  // A strain window: only the rows with strain in [5, 10] (5000 s of the 20000).
  const json w = run_json(base + " --strain-window 5,10");
  CHECK(w.at("n_rows").get<int>() == 5001);
  CHECK(w.at("t0").get<double>() == 5000.0);
  CHECK(w.at("n_intervals").get<int>() == 311);  // 5000 s / 16 s = 312 intervals, 311 pairs
  // The per-interval table: one row per interval, pairs with their bin.
  const auto table_path = gouge::testing::scratch_dir("seismic_prog") / "intervals.csv";
  const json t = run_json(base + " --range 0.25,0.35 --intervals '" + table_path.string() + "'");
  const auto tab = gs::read_table(table_path);
  CHECK(tab.names == std::vector<std::string>{"interval", "start_time", "end_time", "x", "avalanche_starts", "x_previous", "bin"});
  CHECK(tab.rows() == static_cast<std::size_t>(t.at("n_intervals").get<int>() + t.at("n_outside").get<int>() + 1));
  const auto& starts = tab.column("avalanche_starts");
  CHECK(tab.column("x").size() == tab.rows());
  double sum_starts = 0.0;
  for (std::size_t k = 1; k < starts.size(); ++k) sum_starts += starts[k];
  CHECK(sum_starts >= t.at("n_avalanches").get<double>());
  CHECK(std::abs(tab.column("end_time")[0] - 16.0) < 1e-9);
  // Bad values are refused: an empty range, a range with nan, a window with nothing in it.
  CHECK(run(base + " --range 1,0 --json").status == 1);
  CHECK(run(base + " --range nan,1 --json").status == 2);
  CHECK(run(base + " --strain-window 100,200 --json").status == 1);
  CHECK(run(base + " --binning median --json").status == 2);
}

TEST_CASE("gouge-stats bvalue and gr --from-energy: magnitudes from released energies") {
  // An events.csv whose energies follow a Gutenberg-Richter law with b = 1 (E = 10^{1.5 M}).
  gs::Rng rng(23);
  std::ostringstream ev, mag;
  ev << "start_time,released_energy\n";
  mag << "magnitude\n";
  for (int i = 0; i < 3000; ++i) {
    const double m = 1.0 + gs::exponential(rng, std::log(10.0));
    char line[64];
    std::snprintf(line, sizeof line, "%d,%.17g\n", i, std::pow(10.0, 1.5 * m));
    ev << line;
    const double back = gs::magnitude_from_energy(std::pow(10.0, 1.5 * m), 0.0);
    std::snprintf(line, sizeof line, "%.17g\n", back);
    mag << line;
  }
  const std::string events = write_temp("ev_energy.csv", ev.str());
  const std::string magnitudes = write_temp("mag_energy.csv", mag.str());
  const json e = run_json("bvalue " + events + " --from-energy --mc 1 --dm 0");
  CHECK(e.at("column") == "released_energy");
  CHECK(e.at("from_energy").get<bool>());
  CHECK(e.at("energy_constant").get<double>() == 0.0);
  CHECK(e.at("n").get<int>() == 3000);
  CHECK(e.at("b").get<double>() == Approx(1.0).margin(4.0 * e.at("std").get<double>()));
  // Exactly the b of the converted magnitudes.
  const json m = run_json("bvalue " + magnitudes + " --mc 1 --dm 0");
  CHECK(m.at("b").get<double>() == Approx(e.at("b").get<double>()).epsilon(1e-12));
  CHECK_FALSE(m.at("from_energy").get<bool>());
  // The constant shifts magnitudes and Mc together: the same b.
  const json shifted = run_json("bvalue " + events + " --from-energy --energy-constant -3.2 --mc -2.2 --dm 0");
  CHECK(shifted.at("b").get<double>() == Approx(e.at("b").get<double>()).epsilon(1e-9));
  const json g = run_json("gr " + events + " --from-energy --mc 1.1 --dm 0.1");  // bin 1.0 is half full
  CHECK(g.at("n").get<int>() > 2000);
  CHECK(g.at("b").get<double>() == Approx(1.0).margin(0.1));
  // A non-positive energy is refused with its line; --column chooses another column.
  Result r = run("bvalue " + write_temp("ev_zero.csv", "start_time,released_energy\n1,10\n2,0\n") + " --from-energy --json");
  CHECK(r.status == 1);
  CHECK_THAT(r.err, Catch::Contains("ev_zero.csv:3"));
  r = run("bvalue " + events + " --from-energy --column start_time --mc 1 --json");
  CHECK(r.status == 1);  // start_time has a zero: not an energy
}
