// Reading a run directory back (include/gouge/experiment/run_reader.hpp): configuration keys and
// labels, tables, kept pre-event snapshots, interpolation and the stiffness before an event.
#include <gouge/experiment/config.hpp>
#include <gouge/experiment/run_reader.hpp>
#include <gouge/io/files.hpp>
#include <gouge/io/vtk.hpp>

#include "support/run_program.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <filesystem>
#include <string>
#include <vector>

using namespace gouge::experiment;
using Catch::Matchers::Contains;
using gouge::io::write_file_atomic;
namespace fs = std::filesystem;

namespace {

/// A fresh, empty directory for one test.
fs::path scratch(const std::string& name) { return gouge::testing::fresh_dir("run_reader", name); }

/// A run directory holding the configuration `c` (as gouge-shear writes it) and nothing else.
fs::path run_with(const std::string& name, const ExperimentConfig& c) {
  const fs::path dir = scratch(name);
  write_file_atomic(dir / "config.toml", to_toml(c));
  return dir;
}

template <class F>
std::string error_of(F&& f) {
  try {
    f();
  } catch (const gouge::stats::InputError& e) {
    return e.what();
  }
  return "(no error)";
}

}  // namespace

TEST_CASE("run reader: the configuration keys and the labels of a run", "[experiment][run_reader]") {
  ExperimentConfig c;
  c.sample.lambda = 2.3;
  c.sample.orientation_deg = 90.0;
  c.material.friction = 0.0;
  const RunReader run(run_with("v", c));
  const RunInfo& info = run.info();
  CHECK(info.nx == 16);
  CHECK(info.lambda == 2.3);
  CHECK(info.orientation == "V");
  CHECK(info.friction == 0.0);
  CHECK(info.shear_rate == c.run.shear_rate);
  CHECK(info.width() == 16 * c.sample.spacing);
  CHECK(info.label() == "16×16, λ = 2.3 V, μ = 0, seed 1");

  RunInfo a = info, b = info, iso = info;
  b.seed = 2;
  iso.lambda = 1.0;
  CHECK(distinguishing_labels(std::vector{a, b}) == std::vector<std::string>{"seed 1", "seed 2"});
  CHECK(distinguishing_labels(std::vector{a, iso}) == std::vector<std::string>{"λ = 2.3 V", "λ = 1"});
  CHECK(distinguishing_labels(std::vector{a}) == std::vector<std::string>{"λ = 2.3 V, μ = 0"});
  CHECK(distinguishing_labels(std::vector{a, a}) ==
        std::vector<std::string>{"λ = 2.3 V, μ = 0 (run 1)", "λ = 2.3 V, μ = 0 (run 2)"});

  const fs::path broken = scratch("broken");
  write_file_atomic(broken / "config.toml", "[sample]\nnx = 16\n");
  CHECK_THAT(error_of([&] { (void)RunReader(broken).info(); }),
             Contains("config.toml") && Contains("no key sample.ny"));
  CHECK_THAT(error_of([&] { (void)RunReader(scratch("empty")).info(); }), Contains("config.toml"));
  CHECK_THAT(error_of([] { (void)RunReader("/nonexistent/run"); }), Contains("/nonexistent/run"));
}

TEST_CASE("run reader: tables, an events file without events, kept snapshots", "[experiment][run_reader]") {
  const fs::path dir = run_with("tables", ExperimentConfig{});
  const RunReader run(dir);
  CHECK_THAT(error_of([&] { (void)run.timeseries(); }), Contains("timeseries.csv"));
  write_file_atomic(dir / "timeseries.csv", "time,strain\n# s,-\n0,0\n1,0.5\n");
  write_file_atomic(dir / "events.csv", "start_time,released_energy\n# s,J/m\n");
  CHECK(run.timeseries().rows() == 2);
  CHECK(has_column(run.timeseries(), "strain"));
  CHECK_FALSE(has_column(run.timeseries(), "stress"));
  CHECK(run.events().rows() == 0);
  CHECK(run.events().column("released_energy").empty());

  CHECK(run.event_snapshots().empty());
  fs::create_directories(dir / "snapshots");
  for (const char* name : {"before_event_000012_particles.vtp", "before_event_000012_contacts.vtp",
                           "before_event_000003_particles.vtp", "before_event_000003_contacts.vtp",
                           "before_event_000007_particles.vtp", "step_0000000100_particles.vtp"})
    write_file_atomic(dir / "snapshots" / name, "x");
  gouge::io::PvdIndex pvd(dir / "events.pvd");
  pvd.add({42.5, 0, "snapshots/before_event_000012_particles.vtp"});
  pvd.add({42.5, 1, "snapshots/before_event_000012_contacts.vtp"});
  const auto kept = run.event_snapshots();  // event 7 lacks its contacts file
  REQUIRE(kept.size() == 2);
  CHECK(kept[0].event == 3);
  CHECK(std::isnan(kept[0].time));
  CHECK(kept[1].event == 12);
  CHECK(kept[1].time == 42.5);
  CHECK(kept[1].contacts.filename() == "before_event_000012_contacts.vtp");
}

TEST_CASE("run reader: interpolation and the stiffness before an event", "[experiment][run_reader]") {
  const std::vector<double> t{0, 1, 2, 4}, y{0, 10, 30, 30};
  CHECK(interpolate(t, y, 0.5) == 5.0);
  CHECK(interpolate(t, y, 2.0) == 30.0);
  CHECK(interpolate(t, y, 3.0) == 30.0);
  CHECK(interpolate(t, y, 0.0) == 0.0);
  CHECK(std::isnan(interpolate(t, y, -0.1)));
  CHECK(std::isnan(interpolate(t, y, 4.5)));
  CHECK(std::isnan(interpolate(t, std::vector<double>{1.0}, 1.0)));

  // τ = 3 + 250 γ on a uniform strain ramp γ = 0.01 t: the stiffness is 250 for any window inside.
  std::vector<double> time, strain, stress;
  for (int k = 0; k <= 100; ++k) {
    time.push_back(0.5 * k);
    strain.push_back(0.005 * k);
    stress.push_back(3.0 + 250.0 * 0.005 * k);
  }
  CHECK_THAT(stiffness_before(time, strain, stress, 30.25, 0.05, 0.01), Catch::Matchers::WithinRel(250.0, 1e-12));
  CHECK(std::isnan(stiffness_before(time, strain, stress, 4.0, 0.05, 0.01)));  // window starts at t = −1
  CHECK(std::isnan(stiffness_before(time, strain, stress, 30.0, 0.0, 0.01)));
  // A stress drop inside the window gives a negative stiffness.
  stress[60] = 0.0;
  CHECK(stiffness_before(time, strain, stress, 30.0, 0.05, 0.01) < 0.0);
}
