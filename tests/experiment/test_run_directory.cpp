// The experiment's outputs: the run directory and its lock, the column tables, summary.json.
#include <gouge/experiment/columns.hpp>
#include <gouge/experiment/run_directory.hpp>
#include <gouge/experiment/summary.hpp>
#include <gouge/io/files.hpp>

#include "support/run_program.hpp"
#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <limits>
#include <set>
#include <sstream>
#include <string>

#include <sys/wait.h>
#include <unistd.h>

using namespace gouge::experiment;
using Catch::Matchers::Contains;
using gouge::io::read_file;
using gouge::io::write_file_atomic;
namespace fs = std::filesystem;

namespace {

/// A fresh, empty directory for one test.
fs::path scratch(const std::string& name) { return gouge::testing::fresh_dir("experiment_test", name); }

std::size_t file_count(const fs::path& dir) {
  return static_cast<std::size_t>(std::distance(fs::directory_iterator(dir), fs::directory_iterator{}));
}

}  // namespace

TEST_CASE("prepare_output_dir creates, refuses, overwrites and resumes", "[experiment][run_directory]") {
  const fs::path base = scratch("outdir");
  const fs::path dir = base / "a" / "b";
  prepare_output_dir(dir, ExistingRun::refuse);
  CHECK(fs::is_directory(dir));
  CHECK(file_count(dir) == 0);  // the write probe is gone
  CHECK_THROWS_WITH(prepare_output_dir(dir, ExistingRun::resume), Contains("holds no run to resume"));
  CHECK_THROWS_WITH(prepare_output_dir(base / "nope", ExistingRun::resume), Contains("no such directory to resume"));

  write_file_atomic(dir / "config.toml", "x");
  write_file_atomic(dir / "notes.txt", "mine");
  CHECK_THROWS_WITH(prepare_output_dir(dir, ExistingRun::refuse),
                    Contains(dir.string() + ": already holds a run (config.toml); use --resume"));
  CHECK_NOTHROW(prepare_output_dir(dir, ExistingRun::resume));
  const RunPaths paths(dir);
  fs::create_directories(paths.snapshots);
  write_file_atomic(paths.dir / "snapshots/step_0000001200_particles.vtp", "old");
  prepare_output_dir(dir, ExistingRun::overwrite);
  CHECK(!fs::exists(paths.config));
  CHECK(!fs::exists(paths.snapshots));
  CHECK(fs::exists(dir / "notes.txt"));  // only the run's own files go
  for (const fs::path& p : {paths.config, paths.timeseries, paths.events, paths.summary, paths.checkpoint, paths.pvd,
                            paths.events_pvd, paths.failure_checkpoint}) {
    write_file_atomic(p, "x");  // each of them marks the directory as holding a run
    CHECK_THROWS_WITH(prepare_output_dir(dir, ExistingRun::refuse), Contains(p.filename().string()));
    fs::remove(p);
  }

  write_file_atomic(base / "file", "x");
  CHECK_THROWS_WITH(prepare_output_dir(base / "file", ExistingRun::refuse), Contains("exists and is not a directory"));
  CHECK_THROWS_WITH(prepare_output_dir(base / "file" / "sub", ExistingRun::refuse),
                    Contains("cannot create the output directory"));
}

TEST_CASE("prepare_output_dir refuses an unwritable directory", "[experiment][run_directory]") {
  const fs::path dir = scratch("readonly");
  fs::permissions(dir, fs::perms::owner_read | fs::perms::owner_exec);
  const bool root_bypasses = ::access(dir.c_str(), W_OK) == 0;
  if (!root_bypasses) {
    CHECK_THROWS_WITH(prepare_output_dir(dir, ExistingRun::refuse),
                      Contains(dir.string() + ": the output directory is not writable: Permission denied"));
    CHECK_THROWS_WITH(write_file_atomic(dir / "f.txt", "x"), Contains("cannot create a temporary file"));
  } else {
    WARN("running as root: permissions are not enforced, unwritable-directory check skipped");
  }
  fs::permissions(dir, fs::perms::owner_all);
  // Not writable even for root: procfs.
  CHECK_THROWS_WITH(prepare_output_dir("/proc", ExistingRun::refuse),
                    Contains("/proc: the output directory is not writable"));
  CHECK_THROWS_WITH(prepare_output_dir("/proc/gouge-cannot-be-here", ExistingRun::refuse),
                    Contains("/proc/gouge-cannot-be-here: cannot create the output directory"));
}

TEST_CASE("one run per directory: a second lock is refused with the holder's PID", "[experiment][run_directory]") {
  const fs::path dir = scratch("lock");
  {
    const RunLock held(dir);
    // another process (a lock is per open file description, so a fork is the honest test)
    const pid_t child = ::fork();
    if (child == 0) {
      try {
        const RunLock second(dir);
        ::_exit(0);
      } catch (const gouge::io::IoError& e) {
        const std::string m = e.what();
        ::_exit(m.find("another run (PID " + std::to_string(::getppid()) + ")") != std::string::npos ? 7 : 1);
      }
    }
    int status = 0;
    ::waitpid(child, &status, 0);
    CHECK(WIFEXITED(status));
    CHECK(WEXITSTATUS(status) == 7);
  }
  CHECK_NOTHROW(RunLock(dir));  // released with its holder
}

TEST_CASE("the column tables hold the DESIGN.md names, unique, with units", "[experiment][columns]") {
  std::set<std::string_view> ts, ev;
  for (const auto& c : timeseries_columns) {
    CHECK(ts.insert(c.name).second);
    CHECK_FALSE(c.unit.empty());
  }
  for (const auto& c : event_columns) {
    CHECK(ev.insert(c.name).second);
    CHECK_FALSE(c.unit.empty());
  }
  for (const char* n : {"time", "strain", "kinetic_energy", "k0", "shear_force", "normal_force", "stored_energy",
                        "sliding_fraction", "rotational_energy", "friction_ratio", "shear_stress", "coordination"})
    CHECK(ts.contains(n));
  for (const char* n : {"start_time", "end_time", "start_strain", "duration", "released_energy", "peak_kinetic_energy",
                        "end_strain", "stress_drop", "stored_energy_drop", "sliding_fraction_before"})
    CHECK(ev.contains(n));
}

TEST_CASE("each column reads its own value: name, value and unit in one row", "[experiment][columns]") {
  gouge::Observables o;
  o.time = 1;
  o.strain = 2;
  o.kinetic = 3;
  o.shear_force = 5;
  o.shear_stress = 16;
  o.contacts = 19;
  o.kinetic_translational = 22;
  const auto values = row(timeseries_columns, TimeseriesRecord{o, 4.0, 8.0, 30.0});
  const auto value_of = [&](std::string_view name) {
    for (std::size_t k = 0; k < timeseries_columns.size(); ++k)
      if (timeseries_columns[k].name == name) return values[k];
    FAIL("no column " << name);
    return 0.0;
  };
  CHECK(value_of("time") == 1);
  CHECK(value_of("strain") == 2);
  CHECK(value_of("kinetic_energy") == 3);
  CHECK(value_of("k0") == 4);
  CHECK(value_of("shear_force") == 5);
  CHECK(value_of("shear_stress") == 16);
  CHECK(value_of("contacts") == 19);
  CHECK(value_of("translational_energy") == 22);
  CHECK(value_of("threshold") == 8);
  CHECK(value_of("kinetic_energy_max") == 30);
  gouge::stats::Avalanche a;
  a.start_time = 1;
  a.start_strain = 0.25;
  a.released_energy = 5;
  a.extra_drop[channel_stress] = 8;
  a.extra_before[channel_stiffness] = 17;
  a.extra_before[channel_friction] = 0.4;
  a.n_runs = 13;
  a.k0 = 2e-4;
  const auto event_value = [&](const EventRecord& r, std::string_view name) {
    const auto e = row(event_columns, r);
    for (std::size_t k = 0; k < event_columns.size(); ++k)
      if (event_columns[k].name == name) return e[k];
    FAIL("no column " << name);
    return 0.0;
  };
  const EventRecord steady{a, 0.2}, loading{a, 0.3};
  CHECK(event_value(steady, "start_time") == 1);
  CHECK(event_value(steady, "released_energy") == 5);
  CHECK(event_value(steady, "stress_drop") == 8);
  CHECK(event_value(steady, "runs") == 13);
  CHECK(event_value(steady, "stiffness") == 17);
  CHECK(event_value(steady, "friction_ratio_before") == 0.4);
  CHECK(event_value(steady, "k0") == 2e-4);
  CHECK(event_value(steady, "steady") == 1);
  CHECK(event_value(loading, "steady") == 0);
  CHECK(csv_columns(event_columns)[7].unit == "N/m^2");
}

TEST_CASE("summary.json holds the contract keys and the parameters", "[experiment][summary]") {
  const fs::path dir = scratch("summary");
  RunSummary s;
  s.steps = 960000;
  s.wall_seconds = 64.0;
  s.steps_per_second = 15000.0;
  s.n_particles = 256;
  s.n_wall = 32;
  s.contacts_per_particle = 4.25;
  s.n_events = 7;
  s.completed = true;
  s.extra = {{"nan_value", std::numeric_limits<double>::quiet_NaN()}, {"k0_mean", 1.5e-6}};
  ExperimentConfig c;
  c.material.friction = 5.0;
  write_summary(dir / "summary.json", s, c);
  const auto j = nlohmann::json::parse(read_file(dir / "summary.json"));
  CHECK(j["steps"] == 960000);
  CHECK(j["wall_seconds"] == 64.0);
  CHECK(j["steps_per_second"] == 15000.0);
  CHECK(j["n_particles"] == 256);
  CHECK(j["contacts_per_particle"] == 4.25);
  CHECK(j["n_events"] == 7);
  CHECK(j["completed"] == true);
  CHECK(j["nan_value"].is_null());
  CHECK(j["k0_mean"] == 1.5e-6);
  CHECK(j["version"].is_string());
  CHECK(j["parameters"]["material"]["friction"] == 5.0);
  CHECK(j["parameters"]["run"]["integrator"] == "verlet");
}

TEST_CASE("every output column is documented in docs/io.md with its unit", "[experiment][columns]") {
  std::ifstream in(std::string(GOUGE_SOURCE_DIR) + "/docs/io.md");
  REQUIRE(in);
  std::stringstream doc;
  doc << in.rdbuf();
  for (const auto& c : timeseries_columns) {
    INFO("timeseries.csv: " << c.name);
    CHECK_THAT(doc.str(), Catch::Matchers::Contains(std::string(c.name) + " | " + std::string(c.unit) + " |"));
  }
  for (const auto& c : event_columns) {
    INFO("events.csv: " << c.name);
    CHECK_THAT(doc.str(), Catch::Matchers::Contains("| " + std::string(c.name) + " | " + std::string(c.unit) + " |"));
  }
}
