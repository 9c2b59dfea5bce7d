// End-to-end tests of gouge-shear: a short run (files, columns, JSON keys, no NaN, events equal to
// the batch detector on the written series), each configuration error (clear message, non-zero
// exit, nothing written), and exact resume after SIGKILL.
#include <gouge/experiment/config.hpp>
#include <gouge/stats/avalanche.hpp>

#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include "support/run_program.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <csignal>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <thread>
#include <utility>
#include <vector>

#include <sys/wait.h>
#include <unistd.h>

namespace fs = std::filesystem;

namespace {

const fs::path work = fs::path(GOUGE_BINARY_DIR) / "tests" / "programs" / "shear";
const std::string exe = GOUGE_SHEAR_EXE;

/// A small, fast experiment: 8×8 sample, shear 100× faster than the paper's so that the K0
/// transient (strain 0.01) and some events fit in a few thousand steps.
const std::string small =
    "--set sample.nx=8 --set sample.ny=8 --set run.shear_rate=1.25e-3 --set events.k0_window=0.01 "
    "--set events.min_quiet_gap=0.5 --set events.threshold_factor=1.1 --set output.timeseries_every=20 --set output.snapshot_every=1000 "
    "--set output.checkpoint_every=1000 --set output.snapshots_before_events=2";

using Run = gouge::testing::ProgramResult;
using gouge::testing::slurp;

/// Runs gouge-shear with `args` (a shell word list), capturing stdout and stderr.
Run run(const std::string& args) {
  fs::create_directories(work);
  return gouge::testing::run_program(exe, args);
}

/// Rows of a gouge CSV: header names, then the numbers of each data row.
struct Table {
  std::vector<std::string> names;
  std::vector<std::vector<double>> rows;
  [[nodiscard]] std::size_t column(const std::string& name) const {
    for (std::size_t i = 0; i < names.size(); ++i)
      if (names[i] == name) return i;
    FAIL("no column " << name);
    return 0;
  }
};

Table read_table(const fs::path& p) {
  std::ifstream in(p);
  REQUIRE(in);
  Table t;
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    std::vector<std::string> cells;
    std::stringstream ss(line);
    for (std::string c; std::getline(ss, c, ',');) cells.push_back(c);
    if (t.names.empty()) {
      t.names = cells;
      continue;
    }
    REQUIRE(cells.size() == t.names.size());
    std::vector<double> row;
    for (const auto& c : cells) {
      std::size_t used = 0;
      const double v = std::stod(c, &used);
      REQUIRE(used == c.size());
      REQUIRE(std::isfinite(v));
      row.push_back(v);
    }
    t.rows.push_back(row);
  }
  return t;
}

}  // namespace

TEST_CASE("gouge-shear: a short run writes every output, consistent with the batch detector") {
  const fs::path dir = work / "short";
  fs::remove_all(dir);
  // a row every step, so that the batch detector sees the samples the streaming one saw
  const Run r = run(small + " --set output.timeseries_every=1 --set events.baseline_window=2 --set events.baseline_quantile=0.3 "
                            "--steps 8000 --out " + dir.string());
  INFO(r.err);
  REQUIRE(r.status == 0);
  CHECK(r.err.empty());  // no progress line when stderr is not a terminal
  for (const char* f : {"config.toml", "timeseries.csv", "events.csv", "summary.json", "checkpoint.bin", "snapshots.pvd"})
    CHECK(fs::is_regular_file(dir / f));

  // config.toml is the fully resolved configuration
  const auto cfg = gouge::experiment::load_config(dir / "config.toml");
  CHECK(cfg.sample.nx == 8);
  CHECK(cfg.run.steps == 8000);
  CHECK(cfg.run.shear_rate == 1.25e-3);

  const Table ts = read_table(dir / "timeseries.csv");
  for (const char* c : {"time", "strain", "kinetic_energy", "k0", "shear_force", "normal_force", "stored_energy",
                        "sliding_fraction", "rotational_energy", "shear_force_top", "shear_force_bottom",
                        "normal_force_top", "normal_force_bottom", "shear_stress", "coordination"})
    CHECK_NOTHROW(ts.column(c));
  REQUIRE(ts.rows.size() == 8000);
  const std::size_t t = ts.column("time"), g = ts.column("strain"), k = ts.column("kinetic_energy"),
                    k0 = ts.column("k0"), kr = ts.column("rotational_energy"), fn = ts.column("normal_force");
  for (std::size_t i = 0; i < ts.rows.size(); ++i) {
    const auto& row = ts.rows[i];
    CHECK(row[t] == Approx(0.005 * static_cast<double>(i + 1)).epsilon(1e-12));
    CHECK(row[g] == Approx(1.25e-3 * row[t]).epsilon(1e-9));  // γ = γ̇ t with the walls at ±γ̇h/2
    CHECK(row[k] >= row[kr]);
    CHECK(row[kr] >= 0.0);
  }
  CHECK(ts.rows.back()[fn] > 0.0);  // the packing pushes the walls apart

  const auto summary = nlohmann::json::parse(slurp(dir / "summary.json"));
  for (const char* key : {"steps", "wall_seconds", "steps_per_second", "n_particles", "contacts_per_particle",
                          "n_events", "version", "parameters", "k0", "completed"})
    CHECK(summary.contains(key));
  CHECK(summary["steps"] == 8000);
  CHECK(summary["n_particles"] == 64);
  CHECK(summary["completed"] == true);
  CHECK(summary["contacts_per_particle"].get<double>() > 2.0);
  const double k0_value = summary["k0"].get<double>();
  REQUIRE(k0_value > 0.0);
  const double threshold = summary["threshold"].get<double>();
  CHECK(threshold == Approx(1.1 * k0_value).epsilon(1e-15));

  // events.csv = the batch detector, with the same running baseline, on the written K series
  const Table ev = read_table(dir / "events.csv");
  for (const char* c : {"start_time", "end_time", "start_strain", "duration", "released_energy", "peak_kinetic_energy"})
    CHECK_NOTHROW(ev.column(c));
  CHECK(summary["n_events"] == ev.rows.size());
  std::vector<gouge::stats::AvalancheSample> series;
  for (const auto& row : ts.rows) series.push_back({row[t], row[g], row[k], {}});
  CHECK(ts.rows.back()[k0] == k0_value);
  const auto batch = gouge::stats::detect_avalanches(
      series, {.min_gap = 0.5, .shear_rate = 1.25e-3, .baseline_window = 2, .baseline_quantile = 0.3, .threshold_factor = 1.1});
  const std::size_t thr = ts.column("threshold");
  for (std::size_t i = 0; i < ts.rows.size(); ++i) {
    // no threshold during the warm-up (the first 2 s), then 1.1 K0 of the baseline in force
    if (ts.rows[i][t] < 1.99) CHECK(ts.rows[i][thr] == 0.0);
    if (ts.rows[i][t] > 2.01) CHECK(ts.rows[i][thr] == Approx(1.1 * ts.rows[i][k0]).epsilon(1e-15));
  }
  std::size_t complete = 0;
  for (const auto& a : batch) complete += a.truncated ? 0 : 1;
  REQUIRE(complete == ev.rows.size());
  REQUIRE(complete >= 3);
  const std::size_t e0 = ev.column("start_time"), er = ev.column("released_energy"), pk = ev.column("peak_kinetic_energy");
  for (std::size_t i = 0; i < complete; ++i) {
    CHECK(ev.rows[i][e0] == batch[i].start_time);
    CHECK(ev.rows[i][er] == Approx(batch[i].released_energy).epsilon(1e-12));
    CHECK(ev.rows[i][pk] == batch[i].peak);
  }

  // the snapshots before the two largest events, and only those, are kept
  std::vector<std::size_t> order(complete);
  for (std::size_t i = 0; i < complete; ++i) order[i] = i;
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return ev.rows[a][er] > ev.rows[b][er]; });
  const std::string events_pvd = slurp(dir / "events.pvd");
  for (std::size_t rank = 0; rank < complete; ++rank) {
    const std::string stem = "snapshots/before_event_" + std::string(6 - std::to_string(order[rank]).size(), '0') +
                             std::to_string(order[rank]);
    CAPTURE(stem);
    CHECK(fs::exists(dir / (stem + "_particles.vtp")) == (rank < 2));
    CHECK(fs::exists(dir / (stem + "_contacts.vtp")) == (rank < 2));
    CHECK((events_pvd.find(stem) != std::string::npos) == (rank < 2));
  }

  // snapshots: initial + every 1000 steps, particles and contacts each
  const std::string pvd = slurp(dir / "snapshots.pvd");
  for (const char* f : {"snapshots/step_0000000000_particles.vtp", "snapshots/step_0000008000_contacts.vtp"}) {
    CHECK(pvd.find(f) != std::string::npos);
    CHECK(fs::is_regular_file(dir / f));
  }
}

TEST_CASE("gouge-shear: the output cadence changes no event (detection samples every step)") {
  std::string events[2];
  const int every[2] = {10, 400};
  for (int i = 0; i < 2; ++i) {
    const fs::path dir = work / ("cadence_" + std::to_string(every[i]));
    fs::remove_all(dir);
    const Run r = run(small + " --set events.baseline_window=2 --set events.baseline_quantile=0.3 --set output.timeseries_every=" +
                      std::to_string(every[i]) + " --steps 8000 --out " + dir.string());
    INFO(r.err);
    REQUIRE(r.status == 0);
    events[i] = slurp(dir / "events.csv");
    CHECK(read_table(dir / "timeseries.csv").rows.size() == static_cast<std::size_t>(8000 / every[i]));
  }
  CHECK(std::count(events[0].begin(), events[0].end(), '\n') >= 5);  // header, units and at least 3 events
  CHECK(events[0] == events[1]);
}

TEST_CASE("gouge-shear: --threads changes no output, also across a resume, and refuses 0") {
  const std::string args = small + " --steps 6000";
  const fs::path one = work / "threads_1", three = work / "threads_3";
  fs::remove_all(one);
  fs::remove_all(three);
  REQUIRE(run(args + " --out " + one.string()).status == 0);
  // three threads to step 3000, then two from the checkpoint on
  const Run first = run(small + " --steps 3000 --threads 3 --out " + three.string());
  INFO(first.err);
  REQUIRE(first.status == 0);
  const Run rest = run("--resume " + three.string() + " --steps 6000 --threads 2");
  INFO(rest.err);
  REQUIRE(rest.status == 0);
  CHECK(slurp(three / "timeseries.csv") == slurp(one / "timeseries.csv"));
  CHECK(slurp(three / "events.csv") == slurp(one / "events.csv"));
  CHECK(slurp(three / "config.toml") == slurp(one / "config.toml"));  // not part of the configuration
  const fs::path none = work / "threads_0";
  fs::remove_all(none);
  const Run zero = run(small + " --steps 100 --threads 0 --out " + none.string());
  CHECK(zero.status == 2);
  CHECK_THAT(zero.err, Catch::Contains("--threads"));
  CHECK_FALSE(fs::exists(none));
}

TEST_CASE("gouge-shear: configuration errors name the key, exit non-zero and write nothing") {
  const fs::path dir = work / "never";
  fs::remove_all(dir);
  struct Case {
    std::string args, expect;
  };
  const fs::path bad_file = work / "bad.toml";
  fs::create_directories(work);
  std::ofstream(bad_file) << "[sample]\nnx = 8\n\n[material]\nstiffness = 3\n";
  const fs::path typo_file = work / "typo.toml";
  std::ofstream(typo_file) << "[run]\ndt = \"fast\"\n";
  const std::vector<Case> cases = {
      {"--set material.bogus=1", "material.bogus"},
      {"--set sample.nx=abc", "sample.nx"},
      {"--set material.kn=-400", "material.kn"},
      {"--set material.friction=-0.5", "material.friction"},
      {"--set run.dt=0.5", "use run.dt <="},
      {"--set material.restitution_n=1.5", "material.restitution_n"},
      {bad_file.string(), "material.stiffness"},
      {bad_file.string(), ":5"},
      {typo_file.string(), "run.dt"},
      {"--steps 10 --strain 0.1", "excludes"},
      {"--steps 0", "--steps"},
      {"--steps -5", "--steps: expected a positive number of steps, got -5"},
      {"--set run.integrator=gear5", "use run.dt <="},  // Gear5 at the default Δt: the time-step rule
      {"--set material.damping=rate --set material.damping_n=1000", "use run.dt <="},  // overdamped dashpot
      {GOUGE_SOURCE_DIR, "is a directory"},
      {"/nonexistent/exp.toml", "/nonexistent/exp.toml"},
  };
  for (const auto& c : cases) {
    CAPTURE(c.args);
    const Run r = run(c.args + " --out " + dir.string());
    CAPTURE(r.err);
    CHECK(r.status == 2);
    CHECK(r.err.find(c.expect) != std::string::npos);
    CHECK_FALSE(fs::exists(dir));
  }
  const Run no_out = run("--steps 10");
  CHECK(no_out.status == 2);
  CHECK(no_out.err.find("--out") != std::string::npos);
}

TEST_CASE("gouge-shear: --set and --steps are checked together") {
  // run.strain = 1e-9 alone gives no step at this rate; --steps 100 after it makes a valid run.
  const fs::path dir = work / "set_then_steps";
  fs::remove_all(dir);
  const Run alone = run(small + " --set run.strain=1e-9 --out " + dir.string());
  CHECK(alone.status == 2);
  CHECK(alone.err.find("run.strain: strain 1e-09 at run.shear_rate") != std::string::npos);
  const Run r = run(small + " --set run.strain=1e-9 --steps 100 --out " + dir.string());
  CAPTURE(r.err);
  REQUIRE(r.status == 0);
  const auto cfg = gouge::experiment::load_config(dir / "config.toml");
  CHECK(cfg.run.steps == 100);
  CHECK(cfg.run.shear_rate == 1.25e-3);
  CHECK(read_table(dir / "timeseries.csv").rows.size() == 5);
}

TEST_CASE("gouge-shear: output directory errors") {
  const Run unwritable = run(small + " --steps 100 --out /proc/gouge-shear-test");
  CHECK(unwritable.status == 1);
  CHECK(unwritable.err.find("/proc/gouge-shear-test") != std::string::npos);

  const fs::path dir = work / "existing";
  fs::remove_all(dir);
  REQUIRE(run(small + " --steps 200 --out " + dir.string()).status == 0);
  const std::string before = slurp(dir / "timeseries.csv");
  const Run again = run(small + " --steps 400 --out " + dir.string());
  CHECK(again.status == 1);
  CHECK(again.err.find("already holds a run") != std::string::npos);
  CHECK(slurp(dir / "timeseries.csv") == before);  // untouched
  CHECK(read_table(dir / "timeseries.csv").rows.size() == 10);

  const Run forced = run(small + " --steps 400 --force --out " + dir.string());
  CHECK(forced.status == 0);
  CHECK(read_table(dir / "timeseries.csv").rows.size() == 20);

  const fs::path empty = work / "empty";
  fs::create_directories(empty);
  const Run nothing = run("--resume " + empty.string());
  CHECK(nothing.status == 1);
  CHECK(nothing.err.find("holds no run") != std::string::npos);
  const Run mixed = run("--resume " + dir.string() + " --set material.friction=0");
  CHECK(mixed.status == 2);

  // a checkpoint that does not belong to config.toml, and a truncated checkpoint, are refused
  const std::string config = slurp(dir / "config.toml"), checkpoint = slurp(dir / "checkpoint.bin");
  const std::size_t at = config.find("\nfriction ");
  REQUIRE(at != std::string::npos);
  std::string edited = config;
  edited.replace(at + 1, config.find('\n', at + 1) - at - 1, "friction = 0.25");
  std::ofstream(dir / "config.toml", std::ios::binary) << edited;
  const Run other = run("--resume " + dir.string() + " --steps 600");
  CHECK(other.status == 1);
  CHECK(other.err.find("another configuration") != std::string::npos);
  std::ofstream(dir / "config.toml", std::ios::binary) << config;
  std::ofstream(dir / "checkpoint.bin", std::ios::binary) << checkpoint.substr(0, checkpoint.size() / 2);
  const Run truncated = run("--resume " + dir.string() + " --steps 600");
  CHECK(truncated.status == 1);
  CHECK(truncated.err.find("checkpoint.bin") != std::string::npos);
  CHECK(read_table(dir / "timeseries.csv").rows.size() == 20);  // nothing appended
}

TEST_CASE("gouge-shear: a simulation that fails exits 3 and saves the failed state") {
  // walls driven 40,000× faster than the small experiment: a particle ends up inside another
  const fs::path dir = work / "failing";
  fs::remove_all(dir);
  const Run r = run(small + " --set run.shear_rate=50 --set output.checkpoint_every=1000000 --steps 20000 --out " + dir.string());
  CHECK(r.status == 3);
  CHECK(r.err.find("the simulation failed at step") != std::string::npos);
  CHECK(r.err.find("lies inside particle") != std::string::npos);
  CHECK(fs::exists(dir / "failure_checkpoint.bin"));
  CHECK(fs::exists(dir / "snapshots" / "failure_particles.vtp"));
  CHECK(fs::exists(dir / "snapshots" / "failure_contacts.vtp"));
  CHECK_FALSE(fs::exists(dir / "checkpoint.bin"));  // none was due yet, and none is claimed
  CHECK(r.err.find("no regular checkpoint was written before the failure") != std::string::npos);
  CHECK(slurp(dir / "summary.json").find("\"completed\": false") != std::string::npos);
}

TEST_CASE("gouge-shear: a run killed with SIGKILL and resumed equals the uninterrupted run") {
  const std::string args = small + " --steps 12000";
  const fs::path ref = work / "reference", cut = work / "killed";
  fs::remove_all(ref);
  fs::remove_all(cut);
  REQUIRE(run(args + " --out " + ref.string()).status == 0);

  // start the same run, kill it as soon as its first checkpoint exists
  const pid_t pid = ::fork();
  REQUIRE(pid >= 0);
  if (pid == 0) {
    const std::string cmd = "exec " + exe + " " + args + " --out " + cut.string() + " >/dev/null 2>&1";
    ::execl("/bin/sh", "sh", "-c", cmd.c_str(), static_cast<char*>(nullptr));
    ::_exit(127);
  }
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(120);
  while (!fs::exists(cut / "checkpoint.bin") && std::chrono::steady_clock::now() < deadline)
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  ::kill(pid, SIGKILL);
  int status = 0;
  ::waitpid(pid, &status, 0);
  REQUIRE(WIFSIGNALED(status));  // killed midway, not finished
  REQUIRE(fs::exists(cut / "checkpoint.bin"));
  CHECK(slurp(cut / "timeseries.csv") != slurp(ref / "timeseries.csv"));

  const Run resumed = run("--resume " + cut.string());
  INFO(resumed.err);
  REQUIRE(resumed.status == 0);
  CHECK(slurp(cut / "timeseries.csv") == slurp(ref / "timeseries.csv"));
  CHECK(slurp(cut / "events.csv") == slurp(ref / "events.csv"));
  CHECK(slurp(cut / "snapshots.pvd") == slurp(ref / "snapshots.pvd"));
  CHECK(slurp(cut / "checkpoint.bin").size() == slurp(ref / "checkpoint.bin").size());

  // a finished run extended with --resume --steps equals the longer run
  const fs::path part = work / "extended", whole = work / "whole";
  fs::remove_all(part);
  fs::remove_all(whole);
  REQUIRE(run(small + " --steps 3000 --out " + part.string()).status == 0);
  REQUIRE(run("--resume " + part.string() + " --steps 6000").status == 0);
  REQUIRE(run(small + " --steps 6000 --out " + whole.string()).status == 0);
  CHECK(slurp(part / "timeseries.csv") == slurp(whole / "timeseries.csv"));
  CHECK(slurp(part / "events.csv") == slurp(whole / "events.csv"));
  CHECK(gouge::experiment::load_config(part / "config.toml") == gouge::experiment::load_config(whole / "config.toml"));
}

TEST_CASE("gouge-shear: a resume with nothing left to do says so and changes no file") {
  const fs::path dir = work / "done";
  fs::remove_all(dir);
  REQUIRE(run(small + " --steps 2000 --out " + dir.string()).status == 0);
  const std::string config = slurp(dir / "config.toml"), summary = slurp(dir / "summary.json");
  const Run again = run("--resume " + dir.string() + " --steps 1000");
  CHECK(again.status == 0);
  CHECK(again.out.find("nothing to do") != std::string::npos);
  CHECK(slurp(dir / "config.toml") == config);
  CHECK(slurp(dir / "summary.json") == summary);
}

TEST_CASE("gouge-shear: a run stopped before its first checkpoint resumes from the start") {
  const fs::path ref = work / "early_ref", cut = work / "early_cut";
  fs::remove_all(ref);
  fs::remove_all(cut);
  REQUIRE(run(small + " --steps 3000 --out " + ref.string()).status == 0);
  REQUIRE(run(small + " --steps 3000 --out " + cut.string()).status == 0);
  // as if killed before the first checkpoint: only the configuration and partial tables exist
  fs::remove(cut / "checkpoint.bin");
  fs::remove(cut / "summary.json");
  std::ofstream(cut / "timeseries.csv", std::ios::trunc) << "time\n";
  std::ofstream(cut / "summary.json.tmp.123.0") << "{";
  const Run resumed = run("--resume " + cut.string());
  CAPTURE(resumed.err);
  REQUIRE(resumed.status == 0);
  CHECK(slurp(cut / "timeseries.csv") == slurp(ref / "timeseries.csv"));
  CHECK(slurp(cut / "events.csv") == slurp(ref / "events.csv"));
  CHECK_FALSE(fs::exists(cut / "summary.json.tmp.123.0"));  // stale temporaries are removed
}

TEST_CASE("gouge-shear: the snapshot index comes back from the checkpoint") {
  const fs::path ref = work / "pvd_ref", cut = work / "pvd_cut";
  fs::remove_all(ref);
  fs::remove_all(cut);
  const std::string args = small + " --set output.snapshot_every=1000 --set output.checkpoint_every=2000";
  REQUIRE(run(args + " --steps 4000 --out " + ref.string()).status == 0);
  REQUIRE(run(args + " --steps 2000 --out " + cut.string()).status == 0);
  fs::remove(cut / "snapshots.pvd");  // lost: the checkpoint still knows its entries
  REQUIRE(run("--resume " + cut.string() + " --steps 4000").status == 0);
  CHECK(slurp(cut / "snapshots.pvd") == slurp(ref / "snapshots.pvd"));
}

namespace {
/// gouge-sample with `args` (a shell word list).
Run run_sample(const std::string& args) { return gouge::testing::run_program(GOUGE_SAMPLE_EXE, args); }

/// Every file under `dir` with its content (relative path → bytes).
std::vector<std::pair<std::string, std::string>> tree(const fs::path& dir) {
  std::vector<std::pair<std::string, std::string>> files;
  for (const auto& e : fs::recursive_directory_iterator(dir))
    if (e.is_regular_file()) files.emplace_back(fs::relative(e.path(), dir).string(), slurp(e.path()));
  std::sort(files.begin(), files.end());
  return files;
}
}  // namespace

TEST_CASE("gouge-shear: sample.file runs a gouge-sample file exactly as the generated sample") {
  const fs::path dir = work / "sample_file";
  fs::remove_all(dir);
  fs::create_directories(dir);
  const Run made = run_sample("--nx 8 --ny 8 --seed 5 --out " + (dir / "s.txt").string());
  INFO(made.err);
  REQUIRE(made.status == 0);
  const std::string steps = " --steps 3000";
  const Run generated = run(small + " --set sample.seed=5" + steps + " --out " + (dir / "generated").string());
  INFO(generated.err);
  REQUIRE(generated.status == 0);
  // from a TOML file with a path relative to it (the generator keys of `small` are ignored)
  std::ofstream(dir / "exp.toml") << "[sample]\nfile = \"s.txt\"\nseed = 999\n";
  const Run from_toml = run((dir / "exp.toml").string() + " " + small + steps + " --out " + (dir / "toml").string());
  INFO(from_toml.err);
  REQUIRE(from_toml.status == 0);
  // from --set with a path relative to the current directory
  const fs::path relative = fs::relative(dir / "s.txt", fs::current_path());
  REQUIRE(relative.is_relative());
  const Run from_set =
      run(small + " --set sample.file=" + relative.string() + steps + " --out " + (dir / "set").string());
  INFO(from_set.err);
  REQUIRE(from_set.status == 0);

  const std::string ts = slurp(dir / "generated" / "timeseries.csv");
  REQUIRE(read_table(dir / "generated" / "timeseries.csv").rows.size() == 3000 / 20);
  for (const char* run_dir : {"toml", "set"}) {
    CAPTURE(run_dir);
    CHECK(slurp(dir / run_dir / "timeseries.csv") == ts);  // bit-identical
    CHECK(slurp(dir / run_dir / "events.csv") == slurp(dir / "generated" / "events.csv"));
    // config.toml records the absolute path and the file's hash
    const auto cfg = gouge::experiment::load_config(dir / run_dir / "config.toml");
    CHECK(cfg.sample.file == fs::absolute(dir / "s.txt").lexically_normal().string());
    CHECK(cfg.sample.file_hash == gouge::experiment::sample_file_hash(slurp(dir / "s.txt")));
    CHECK(nlohmann::json::parse(slurp(dir / run_dir / "summary.json"))["n_particles"] == 64);
  }
}

TEST_CASE("gouge-shear: a missing, malformed or changed sample file is refused before anything is written") {
  const fs::path dir = work / "sample_file_bad";
  fs::remove_all(dir);
  fs::create_directories(dir);
  const fs::path out = dir / "out";
  const Run missing =
      run(small + " --set sample.file=" + (dir / "none.txt").string() + " --steps 100 --out " + out.string());
  CHECK(missing.status == 1);
  CHECK(missing.err.find("sample.file: " + (dir / "none.txt").string() + ": no such file") != std::string::npos);
  CHECK_FALSE(fs::exists(out));

  std::ofstream(dir / "bad.txt") << "gouge-sample-format 1\nwidth 8\nheight 8\nparticles 1\nbulk 3 0 0 1 0\n";
  const Run malformed =
      run(small + " --set sample.file=" + (dir / "bad.txt").string() + " --steps 100 --out " + out.string());
  CHECK(malformed.status == 1);
  CHECK(malformed.err.find((dir / "bad.txt").string() + ":5: particle 0: expected 6 coordinates") != std::string::npos);
  CHECK_FALSE(fs::exists(out));

  REQUIRE(run_sample("--nx 8 --ny 8 --out " + (dir / "s.txt").string()).status == 0);
  const Run wrong_hash = run(small + " --set sample.file=" + (dir / "s.txt").string() +
                             " --set sample.file_hash=0000000000000000 --steps 100 --out " + out.string());
  CHECK(wrong_hash.status == 1);
  CHECK(wrong_hash.err.find("has changed") != std::string::npos);
  CHECK_FALSE(fs::exists(out));
  const Run bad_hash = run(small + " --set sample.file=" + (dir / "s.txt").string() +
                           " --set sample.file_hash=abc --steps 100 --out " + out.string());
  CHECK(bad_hash.status == 2);
  CHECK(bad_hash.err.find("--set: sample.file_hash: expected") != std::string::npos);
  CHECK_FALSE(fs::exists(out));
}

TEST_CASE("gouge-shear: --resume refuses a sample file that changed since the run started") {
  const fs::path dir = work / "sample_file_resume";
  fs::remove_all(dir);
  fs::create_directories(dir);
  const fs::path file = dir / "s.txt", out = dir / "run";
  REQUIRE(run_sample("--nx 8 --ny 8 --seed 2 --out " + file.string()).status == 0);
  const std::string original = slurp(file);
  REQUIRE(run(small + " --set sample.file=" + file.string() + " --steps 2000 --out " + out.string()).status == 0);
  const auto before = tree(out);

  // another sample of the same size, same name
  REQUIRE(run_sample("--nx 8 --ny 8 --seed 3 --out " + file.string()).status == 0);
  REQUIRE(slurp(file) != original);
  const Run changed = run("--resume " + out.string() + " --steps 4000");
  CHECK(changed.status == 1);
  CHECK(changed.err.find(file.string() + " has changed") != std::string::npos);
  CHECK(tree(out) == before);  // nothing written

  fs::remove(file);
  const Run gone = run("--resume " + out.string() + " --steps 4000");
  CHECK(gone.status == 1);
  CHECK(gone.err.find(file.string() + ": no such file") != std::string::npos);
  CHECK(tree(out) == before);

  std::ofstream(file, std::ios::binary) << original;  // the file the run started from: resumes
  const Run resumed = run("--resume " + out.string() + " --steps 4000");
  INFO(resumed.err);
  CHECK(resumed.status == 0);
  CHECK(read_table(out / "timeseries.csv").rows.size() == 4000 / 20);
}
