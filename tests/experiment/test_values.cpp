// Accepted values that used to go wrong silently: each is now refused naming the key and what
// would do (issue 20), and --set damping conflicts behave as in a file.
#include <gouge/experiment/config.hpp>
#include <gouge/sample/sample.hpp>
#include <gouge/sim/simulation.hpp>

#include <catch2/catch.hpp>

#include "support/config_error.hpp"

#include <string>
#include <vector>

#include <unistd.h>

using namespace gouge::experiment;
using Catch::Matchers::Contains;
using gouge::Damping;

namespace {

using gouge::testing::parse_error;

std::string overrides_error(const std::vector<std::string>& sets) {
  ExperimentConfig c;
  try {
    apply_overrides(c, sets);
  } catch (const ConfigError& e) {
    CHECK(c == ExperimentConfig{});
    return e.what();
  }
  FAIL("no ConfigError for --set " << sets.front() << " ...");
  return {};
}

}  // namespace

TEST_CASE("lambda is capped at 100", "[config][values]") {
  CHECK_THAT(parse_error("[sample]\nlambda = 1e300\n"),
             Contains("exp.toml:2: sample.lambda: expected a value ≥ 1 and ≤ 100, got 1e+300 (the generator"));
  CHECK(parse_config("[sample]\nlambda = 100\n", "a.toml").sample.lambda == 100.0);
  gouge::sample::SampleOptions o;
  o.lambda = 1e300;
  CHECK_THROWS_WITH(gouge::sample::generate(o), Contains("lambda must be an aspect ratio from 1 to 100"));
  o.lambda = 1e8;
  CHECK_THROWS_WITH(gouge::sample::generate(o), Contains("got 1e+08"));
}

TEST_CASE("sample.nx starts where the simulation's neighbour list does", "[config][values]") {
  CHECK_THAT(parse_error("[sample]\nnx = 3\n"), Contains("exp.toml:2: sample.nx: 3 cells across are too few: expected "
                                                         "at least 5 (the period must exceed twice the neighbour range"));
  CHECK_THAT(parse_error("[sample]\nnx = 4\n"), Contains("sample.nx: 4 cells across are too few"));
  CHECK_NOTHROW(parse_config("[sample]\nnx = 5\n", "a.toml"));
  // the measured minimum: an isotropic sample of 4 columns is refused by the simulation, 5 runs
  gouge::sample::SampleOptions o;
  o.ny = 8;
  o.nx = 4;
  CHECK_THROWS_WITH(gouge::Simulation<>(gouge::sample::generate(o), gouge::SimulationParameters{}),
                    Contains("shorter than twice the interaction range"));
  o.nx = 5;
  CHECK_NOTHROW(gouge::Simulation<>(gouge::sample::generate(o), gouge::SimulationParameters{}));
}

TEST_CASE("a sample too large for this machine's memory is refused with the figure", "[config][values]") {
  const double memory = static_cast<double>(sysconf(_SC_PHYS_PAGES)) * static_cast<double>(sysconf(_SC_PAGE_SIZE));
  const double need = 5.3e6 + 4.5e3 * 4096.0 * 4096.0;  // 75.5 GB
  if (memory > need) return;  // a machine this large runs it
  const std::string m = parse_error("[sample]\nnx = 4096\nny = 4096\n");
  CHECK_THAT(m, Contains("sample.nx: sample.nx x sample.ny = 4096 x 4096 cells would need about 75.5 GB"));
  CHECK_THAT(m, Contains("GB of memory of this machine"));
  CHECK_THAT(overrides_error({"sample.nx=4096", "sample.ny=4096"}), Contains("--set: sample.nx:"));
  CHECK_NOTHROW(parse_config("[sample]\nnx = 64\nny = 64\n", "a.toml"));
}

TEST_CASE("run.memory_limit_gb replaces the machine's memory as the cap", "[config][values]") {
  CHECK_FALSE(ExperimentConfig{}.run.memory_limit_gb.has_value());  // default: the machine
  CHECK_THAT(to_toml(ExperimentConfig{}), Contains("memory_limit_gb          = \"machine\""));
  // 64 x 64 cells: about 23.7 MB, refused below it and accepted above it, on any machine
  CHECK_THAT(parse_error("[sample]\nnx = 64\nny = 64\n[run]\nmemory_limit_gb = 0.02\n"),
             Contains("exp.toml:2: sample.nx: sample.nx x sample.ny = 64 x 64 cells would need about 0.0237 GB (4.5 "
                      "kB per cell), more than run.memory_limit_gb = 0.02 GB"));
  CHECK_THAT(parse_error("[sample]\nnx = 16\nny = 80\n[run]\nmemory_limit_gb = 0.006\n"),
             Contains("exp.toml:3: sample.ny: sample.nx x sample.ny = 16 x 80 cells would need about 0.0111 GB"));
  ExperimentConfig c = parse_config("[sample]\nnx = 64\nny = 64\n[run]\nmemory_limit_gb = 0.03\n", "a.toml");
  REQUIRE(c.run.memory_limit_gb.has_value());
  CHECK(*c.run.memory_limit_gb == 0.03);
  CHECK(parse_config(to_toml(c), "resolved.toml") == c);
  // raised: the 75.5 GB sample is accepted whatever this machine has
  c = parse_config("[sample]\nnx = 4096\nny = 4096\n[run]\nmemory_limit_gb = 80\n", "a.toml");
  CHECK(c.sample.nx == 4096);
  CHECK(memory_problem(c, 4096.0 * 4096.0).empty());
  CHECK_THAT(memory_problem(c, 2.0 * 4096.0 * 4096.0), Contains("151 GB") && Contains("run.memory_limit_gb = 80 GB"));
  // and back to the machine on --set
  apply_overrides(c, std::vector<std::string>{"sample.nx=64", "sample.ny=64", "run.memory_limit_gb=machine"});
  CHECK_FALSE(c.run.memory_limit_gb.has_value());
  CHECK(c.sample.nx == 64);
  CHECK_THAT(parse_error("[run]\nmemory_limit_gb = 0\n"),
             Contains("exp.toml:2: run.memory_limit_gb: expected a value > 0"));
  CHECK_THAT(parse_error("[run]\nmemory_limit_gb = \"lots\"\n"),
             Contains("run.memory_limit_gb: expected a number of GB or \"machine\", got \"lots\""));
  CHECK_THAT(overrides_error({"run.memory_limit_gb=-1"}), Contains("--set: run.memory_limit_gb: expected a value > 0"));
}

TEST_CASE("spacing, density and stiffness keep the derived numbers finite", "[config][values]") {
  CHECK_THAT(parse_error("[sample]\nspacing = 1e-300\n"),
             Contains("exp.toml:2: sample.spacing: 1e-300 m is outside [1e-09, 1e+09] m: masses, inertias and contact "
                      "times would not be representable"));
  CHECK_THAT(parse_error("[material]\ndensity = 1e300\n"),
             Contains("exp.toml:2: material.density: 1e+300 kg/m^2 is outside [1e-30, 1e+30] kg/m^2"));
  CHECK_THAT(parse_error("[material]\nkn = 1e300\n"), Contains("material.kn: 1e+300 N/m is outside [1e-30, 1e+30] N/m"));
  CHECK_THAT(parse_error("[material]\nkn = 1e-300\n"), Contains("material.kn: 1e-300 N/m is outside"));
  CHECK_THAT(overrides_error({"material.density=1e300"}), Contains("--set: material.density: 1e+300 kg/m^2"));
  gouge::sample::SampleOptions o;
  o.spacing = 1e-300;
  CHECK_THROWS_WITH(gouge::sample::generate(o), Contains("spacing must be a length from 1e-9 to 1e9 m"));
}

TEST_CASE("skin and shear rate have ranges, printed short", "[config][values]") {
  const std::string skin = parse_error("[run]\nskin = 1e300\n");
  CHECK_THAT(skin, Contains("exp.toml:2: run.skin: expected a value > 0 and ≤ 10, got 1e+300"));
  CHECK(skin.size() < 200);
  CHECK_THAT(parse_error("[run]\nshear_rate = 1e300\n"),
             Contains("run.shear_rate: expected a value > 0 and ≤ 1e+06, got 1e+300"));
  CHECK_THAT(overrides_error({"run.skin=1e300"}), Contains("--set: run.skin: expected a value > 0 and ≤ 10"));
}

TEST_CASE("damping conflicts in --set behave as in a file, whatever the order", "[config][values]") {
  const std::string file =
      parse_error("[material]\ndamping = \"paper-literal\"\nrestitution_n = 0.5\n");
  CHECK_THAT(file, Contains("0.5 conflicts with material.damping = \"paper-literal\""));
  CHECK_THAT(overrides_error({"material.damping=paper-literal", "material.restitution_n=0.5"}),
             Contains("--set: material.restitution_n: 0.5 conflicts with material.damping = \"paper-literal\""));
  CHECK_THAT(overrides_error({"material.restitution_n=0.5", "material.damping=paper-literal"}),
             Contains("--set: material.restitution_n: 0.5 conflicts with material.damping = \"paper-literal\""));
  CHECK_THAT(overrides_error({"material.damping_n=3", "material.damping=calibrated"}),
             Contains("--set: material.damping_n: 3 1/s conflicts with material.damping = \"calibrated\""));
  // the preset's own value, an explicit damping, or a value alone are fine
  ExperimentConfig c;
  apply_overrides(c, std::vector<std::string>{"material.restitution_n=0.9875", "material.damping=paper-literal"});
  CHECK(c.material.damping == Damping::paper_literal);
  c = {};
  apply_overrides(c, std::vector<std::string>{"material.restitution_n=0.5", "material.damping=explicit"});
  CHECK(c.material.damping == Damping::explicit_value);
  CHECK(c.material.restitution_n == 0.5);
  c = {};
  apply_overrides(c, std::vector<std::string>{"material.damping_n=3", "material.damping=rate"});
  CHECK(c.material.damping == Damping::rate);
  c = {};
  apply_overrides(c, std::vector<std::string>{"material.restitution_n=0.7"});
  CHECK(c.material.damping == Damping::explicit_value);
  // the last of repeated presets wins, as before
  c = {};
  apply_overrides(c, std::vector<std::string>{"material.damping=paper-literal", "material.damping=calibrated"});
  CHECK(c.material.damping == Damping::calibrated);
}
