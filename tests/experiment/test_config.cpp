// Experiment configuration: embedded default, round trips, overrides, every error message.
#include <gouge/experiment/config.hpp>

#include <catch2/catch.hpp>

#include "support/config_error.hpp"
#include <nlohmann/json.hpp>

#include <cmath>
#include <fstream>
#include <numbers>
#include <sstream>
#include <string>
#include <vector>

using namespace gouge::experiment;
using Catch::Matchers::Contains;
using gouge::calibrated_restitution_n;
using gouge::Damping;
using gouge::IntegratorKind;
using gouge::paper_restitution_n;
using gouge::WallMode;

namespace {

using gouge::testing::parse_error;

std::string override_error(std::string_view assignment) {
  ExperimentConfig c;
  try {
    apply_override(c, assignment);
  } catch (const ConfigError& e) {
    CHECK(c == ExperimentConfig{});  // unchanged on failure
    return e.what();
  }
  FAIL("no ConfigError for --set " << assignment);
  return {};
}

ExperimentConfig non_default() {
  ExperimentConfig c;
  c.sample.nx = 32;
  c.sample.ny = 24;
  c.sample.spacing = 0.75;
  c.sample.lambda = 2.3;
  c.sample.orientation_deg = 30.5;
  c.sample.seed = 9'000'000'000'000'000'000ULL;
  c.sample.shrink = 0.99;
  c.sample.file = "/data/sé \"quoted\" \\ dir/s.txt";  // escaped in TOML and JSON
  c.sample.file_hash = "0123456789abcdef";
  c.material.kt_over_kn = 0.1 + 0.2;  // not a short decimal
  c.material.friction = 5.0;
  c.material.damping = Damping::explicit_value;
  c.material.restitution_n = 0.7;
  c.material.restitution_t_over_n = 1.0053;
  c.run.dt = 0.0025;
  c.run.steps = 12345;
  c.run.strain = 12345 * c.run.dt * c.run.shear_rate;
  c.run.integrator = IntegratorKind::verlet;
  c.run.gear_c0 = GearC0::three_twentieths;
  c.run.wall_mode = WallMode::bottom_fixed;
  c.output.snapshot_every = 0;
  c.output.vtk_encoding = VtkEncoding::ascii;
  c.events.k0_method = K0Method::affine;
  c.events.threshold_factor = 1.5;
  c.events.profile_bins = 8;
  return c;
}

}  // namespace

TEST_CASE("the embedded default is the calibrated Fig. 4 experiment on the paper's 16x16 sample", "[io][config]") {
  const ExperimentConfig c = parse_config(default_config_text(), "<embedded default>");
  CHECK(c == ExperimentConfig{});  // the text is written from the struct defaults
  CHECK_THAT(std::string(default_config_text()), Contains("--set run.shear_rate=1.25e-5"));
  CHECK(c.sample.nx == 16);
  CHECK(c.sample.ny == 16);
  CHECK(c.sample.lambda == 1.0);
  CHECK(c.material.friction == 0.5);
  CHECK(c.material.kn == 400.0);
  CHECK(c.material.density == 10.0);
  CHECK(c.material.kt_over_kn == 1.0 / 3.0);
  CHECK(!c.material.restitution_t_over_n.has_value());  // nu_t = nu_n k_t/k_n
  CHECK(c.material.restitution_n == calibrated_restitution_n);
  CHECK(c.run.dt == 0.005);
  CHECK(c.run.shear_rate == 10 * 1.25e-5);  // 10x the paper's rate: avalanches within a minute
  CHECK(c.run.strain == 0.3);
  CHECK(total_steps(c) == 480'000);
  CHECK(c.events.threshold_factor == 2.0);
  // Still quasi-static: shear rate times the contact time of a mean pair well below 1.
  const double contact_time =
      std::numbers::pi / std::sqrt(c.material.kn / (0.5 * c.material.density * c.sample.spacing * c.sample.spacing));
  CHECK(c.run.shear_rate * contact_time < 1e-4);
}

TEST_CASE("to_toml round-trips exactly and is commented with units", "[io][config]") {
  for (const ExperimentConfig& c : {ExperimentConfig{}, non_default()}) {
    const std::string text = to_toml(c);
    CHECK(parse_config(text, "resolved.toml") == c);
    CHECK(to_toml(parse_config(text, "resolved.toml")) == text);
  }
  const std::string text = to_toml(ExperimentConfig{});
  CHECK_THAT(text, Contains("[material]"));
  CHECK_THAT(text, Contains("\nkn "));
  CHECK_THAT(text, Contains("= 400.0 "));
  CHECK_THAT(text, Contains("# [N/m] normal stiffness k_n"));
  CHECK_THAT(text, Contains("= \"H\" "));
  CHECK_THAT(text, Contains("(480000 steps)"));
}

TEST_CASE("to_json holds every key with its resolved value", "[io][config]") {
  const ExperimentConfig c = non_default();
  const auto j = nlohmann::json::parse(to_json(c));
  CHECK(j["sample"]["nx"] == 32);
  CHECK(j["sample"]["seed"].get<std::uint64_t>() == c.sample.seed);
  CHECK(j["sample"]["orientation"].get<double>() == 30.5);
  CHECK(j["material"]["kt_over_kn"].get<double>() == c.material.kt_over_kn);
  CHECK(j["material"]["damping"] == "explicit");
  CHECK(j["run"]["integrator"] == "verlet");
  CHECK(j["run"]["steps"] == 12345);
  CHECK(j["events"]["k0_method"] == "affine");
  CHECK(j["sample"]["file"] == c.sample.file);
  CHECK(j["sample"]["file_hash"] == "0123456789abcdef");
  std::size_t n = 0;
  for (const auto& [table, keys] : j.items()) n += keys.size();
  CHECK(n == config_keys().size());
}

TEST_CASE("keys not given keep their defaults; orientation and presets", "[io][config]") {
  const auto c =
      parse_config("[sample]\norientation = \"V\"\nlambda = 2.3\n[material]\ndamping = \"paper-literal\"\n", "a.toml");
  CHECK(c.sample.orientation_deg == 90.0);
  CHECK(c.sample.lambda == 2.3);
  CHECK(c.sample.nx == 16);
  CHECK(c.material.damping == Damping::paper_literal);
  CHECK(c.material.restitution_n == paper_restitution_n);
  CHECK(parse_config("[sample]\norientation = -45\n", "a.toml").sample.orientation_deg == -45.0);
  CHECK(parse_config("[material]\nkn = 800\n", "a.toml").material.kn == 800.0);  // integer for a number
  const auto explicit_eps = parse_config("[material]\nrestitution_n = 0.8\n", "a.toml");
  CHECK(explicit_eps.material.damping == Damping::explicit_value);
  CHECK(explicit_eps.material.restitution_n == 0.8);
  const auto rate = parse_config("[material]\ndamping_n = 3.5\nrestitution_t_over_n = 1.0\n", "a.toml");
  CHECK(rate.material.damping == Damping::rate);
  CHECK(rate.material.damping_n == 3.5);
  CHECK(rate.material.restitution_t_over_n == 1.0);
  CHECK(parse_config(to_toml(rate), "r.toml") == rate);
  const auto steps = parse_config("[run]\nsteps = 2000\n", "a.toml");
  CHECK(total_steps(steps) == 2000);
  CHECK(steps.run.strain == 2000 * 0.005 * 1.25e-4);
}

TEST_CASE("configuration errors name the source, line, key and what was expected", "[io][config]") {
  SECTION("unknown key with a suggestion") {
    const auto m = parse_error("[sample]\nnx = 16\nnxx = 3\n");
    CHECK_THAT(m, Contains("exp.toml:3: sample.nxx: unknown key; did you mean \"sample.nx\"?"));
    CHECK_THAT(parse_error("[material]\nfriciton = 0.5\n"), Contains("did you mean \"material.friction\""));
    CHECK_THAT(parse_error("[run]\nshear_rate = 1e-5\nintegrater = \"verlet\"\n"),
               Contains("exp.toml:3: run.integrater: unknown key; did you mean \"run.integrator\"?"));
    CHECK_THAT(parse_error("[run]\nzzzzzzzzzzzz = 1\n"), Contains("unknown key (the keys are listed"));
  }
  SECTION("unknown table and keys outside tables") {
    CHECK_THAT(parse_error("[samples]\nnx = 3\n"), Contains("exp.toml:1: samples: unknown table"));
    CHECK_THAT(parse_error("nx = 16\n"), Contains("exp.toml:1: nx: unknown key; did you mean \"sample.nx\"?"));
  }
  SECTION("wrong types") {
    CHECK_THAT(parse_error("[sample]\n\nnx = 16.5\n"),
               Contains("exp.toml:3: sample.nx: expected an integer, got 16.5"));
    CHECK_THAT(parse_error("[material]\nkn = \"400\"\n"),
               Contains("exp.toml:2: material.kn: expected a number, got the string \"400\""));
    CHECK_THAT(parse_error("[material]\nkn = true\n"), Contains("material.kn: expected a number, got a TOML boolean"));
    CHECK_THAT(parse_error("[run]\nintegrator = 5\n"), Contains("run.integrator: expected a string"));
    CHECK_THAT(parse_error("[run]\nintegrator = \"rk4\"\n"),
               Contains("run.integrator: expected one of \"gear5\", \"verlet\", got \"rk4\""));
    CHECK_THAT(parse_error("[sample]\norientation = \"D\"\n"),
               Contains("sample.orientation: expected \"H\", \"V\" or an angle in degrees"));
    CHECK_THAT(parse_error("[sample]\nnx = [1, 2]\n"), Contains("sample.nx: expected an integer, got a TOML array"));
  }
  SECTION("values out of range") {
    CHECK_THAT(parse_error("[material]\nkn = -400.0\n"),
               Contains("exp.toml:2: material.kn: expected a value > 0, got -400"));
    CHECK_THAT(parse_error("[material]\nfriction = -0.1\n"), Contains("material.friction: expected a value ≥ 0"));
    CHECK_THAT(parse_error("[material]\nrestitution_n = 0.0\n"),
               Contains("material.restitution_n: expected a value > 0 and ≤ 1, got 0"));
    CHECK_THAT(parse_error("[material]\nrestitution_n = 1.5\n"), Contains("expected a value > 0 and ≤ 1, got 1.5"));
    CHECK_THAT(parse_error("[sample]\nnx = 2\n"), Contains("sample.nx: expected an integer from 3 to 4096, got 2"));
    CHECK_THAT(parse_error("[sample]\nseed = -1\n"), Contains("sample.seed: expected an integer ≥ 0, got -1"));
    CHECK_THAT(parse_error("[sample]\nlambda = 0.5\n"), Contains("sample.lambda: expected a value ≥ 1"));
    CHECK_THAT(parse_error("[run]\ndt = 0\n"), Contains("run.dt: expected a value > 0, got 0"));
    CHECK_THAT(parse_error("[run]\nstrain = nan\n"), Contains("run.strain: expected a finite number"));
    CHECK_THAT(parse_error("[output]\ntimeseries_every = -1\n"),
               Contains("output.timeseries_every: expected an integer ≥ 0"));
  }
  SECTION("cross-key rules") {
    CHECK_THAT(parse_error("[material]\ndamping = \"paper-literal\"\nrestitution_n = 0.5\n"),
               Contains("exp.toml:3: material.restitution_n: 0.5 conflicts with material.damping = \"paper-literal\""));
    CHECK_THAT(
        parse_error("[material]\nrestitution_n = 1.0\nrestitution_t_over_n = 1.0053\n"),
        Contains("material.restitution_t_over_n: eps_t = eps_n * restitution_t_over_n = 1.0053 must not exceed 1"));
    CHECK_THAT(parse_error("[material]\ndamping = \"rate\"\n"),
               Contains("material.damping_n: material.damping = \"rate\" needs material.damping_n > 0"));
    CHECK_THAT(parse_error("[material]\ndamping = \"explicit\"\ndamping_n = 2.0\n"),
               Contains("exp.toml:3: material.damping_n: 2 1/s conflicts with material.damping = \"explicit\""));
    CHECK_THAT(parse_error("[material]\nrestitution_t_over_n = \"auto\"\n"),
               Contains("material.restitution_t_over_n: expected a number or \"derived\", got \"auto\""));
    CHECK_THAT(parse_error("[events]\nprofile_bins = 17\n"),
               Contains("events.profile_bins: 17 bins exceed sample.ny = 16"));
  }
  SECTION("a run without steps says how many the strain gives") {
    CHECK_THAT(parse_error("[run]\nstrain = 1e-12\n"), Contains("run.strain: strain 1e-12 at run.shear_rate"));
  }
  SECTION("a [law] table needs a law that declares keys") {
    CHECK_THAT(parse_error("[law]\ncohesion = 3\n"), Contains("this program's contact law has no [law] keys"));
  }
  SECTION("TOML syntax errors carry the line") {
    CHECK_THAT(parse_error("[sample]\nnx = 16\nny = = 3\n"), Contains("exp.toml:3: TOML syntax:"));
  }
  SECTION("files") {
    try {
      (void)load_config("/nonexistent/exp.toml");
      FAIL("no error");
    } catch (const ConfigError& e) {
      CHECK_THAT(std::string(e.what()), Contains("/nonexistent/exp.toml: cannot open the configuration file"));
      CHECK(e.source() == "/nonexistent/exp.toml");
    }
  }
}

TEST_CASE("ConfigError exposes source, key and line", "[io][config]") {
  try {
    (void)parse_config("[material]\n\nfriction = -1\n", "f.toml");
    FAIL("no error");
  } catch (const ConfigError& e) {
    CHECK(e.source() == "f.toml");
    CHECK(e.key() == "material.friction");
    CHECK(e.line() == 3);
  }
}

TEST_CASE("load_config reads a file", "[io][config]") {
  const std::string path = std::string(GOUGE_BINARY_DIR) + "/io_test_load.toml";
  std::ofstream(path) << "[material]\nfriction = 0.0\n";
  CHECK(load_config(path).material.friction == 0.0);
}

TEST_CASE("overrides are typed by the schema", "[io][config]") {
  ExperimentConfig c;
  apply_override(c, "material.friction=5");
  CHECK(c.material.friction == 5.0);
  apply_override(c, "sample.orientation = V");
  CHECK(c.sample.orientation_deg == 90.0);
  apply_override(c, "sample.orientation=30");
  CHECK(c.sample.orientation_deg == 30.0);
  apply_override(c, "run.integrator=\"verlet\"");
  CHECK(c.run.integrator == IntegratorKind::verlet);
  apply_override(c, "run.gear_c0=3/20");
  CHECK(c.run.gear_c0 == GearC0::three_twentieths);
  apply_override(c, "sample.seed=42");
  CHECK(c.sample.seed == 42);
  apply_override(c, "run.steps=1000");
  CHECK(total_steps(c) == 1000);
  CHECK(c.run.strain == 1000 * c.run.dt * c.run.shear_rate);
  apply_override(c, "run.strain=0.001");
  CHECK(c.run.steps == 0);
  CHECK(total_steps(c) == 1600);
  apply_override(c, "material.damping=paper-literal");
  CHECK(c.material.restitution_n == paper_restitution_n);
  apply_override(c, "material.restitution_n=0.7");
  CHECK(c.material.damping == Damping::explicit_value);
  apply_override(c, "material.damping_n=4");
  CHECK(c.material.damping == Damping::rate);
  CHECK(c.material.damping_n == 4.0);
  apply_override(c, "material.restitution_t_over_n=1.0053");
  CHECK(c.material.restitution_t_over_n == 1.0053);
  apply_override(c, "material.restitution_t_over_n=derived");
  CHECK(!c.material.restitution_t_over_n);
  apply_override(c, "material.damping=calibrated");
  CHECK(c.material.restitution_n == calibrated_restitution_n);
  CHECK(c.material.damping_n == 0.0);
  CHECK(parse_config(to_toml(c), "x") == c);
}

TEST_CASE("overrides are applied together and checked once", "[io][config]") {
  // Alone, this rate leaves the default strain no step; with the steps that follow it is valid.
  CHECK_THAT(override_error("run.shear_rate=1000"),
             Contains("--set: run.strain: strain 0.3 at run.shear_rate = 1000 1/s and run.dt = 0.005 s is 0.06 steps"));
  ExperimentConfig c;
  const std::vector<std::string> sets{"run.shear_rate=1000", "run.steps=100"};
  apply_overrides(c, sets);
  CHECK(c.run.shear_rate == 1000.0);
  CHECK(total_steps(c) == 100);
  CHECK(c.run.strain == 100 * c.run.dt * 1000.0);
  // A later error leaves the configuration as it was, earlier overrides included.
  const ExperimentConfig before = c;
  const std::vector<std::string> bad{"material.friction=0", "sample.nx=abc"};
  CHECK_THROWS_WITH(apply_overrides(c, bad), Contains("--set: sample.nx: expected an integer"));
  CHECK(c == before);
  // A cross-key rule is still checked on the result.
  const std::vector<std::string> conflict{"run.steps=100", "material.damping=rate"};
  CHECK_THROWS_WITH(apply_overrides(c, conflict),
                    Contains("--set: material.damping_n: material.damping = \"rate\" needs"));
  CHECK(c == before);
}

TEST_CASE("override errors name --set and the key", "[io][config]") {
  CHECK_THAT(override_error("material.kn"), Contains("--set: material.kn: expected table.key=value"));
  CHECK_THAT(override_error("material.kn=-3"), Contains("--set: material.kn: expected a value > 0, got -3"));
  CHECK_THAT(override_error("sample.nx=abc"),
             Contains("--set: sample.nx: expected an integer, got the string \"abc\""));
  CHECK_THAT(override_error("sample.nx=1e3"), Contains("--set: sample.nx: expected an integer, got 1000"));
  CHECK_THAT(override_error("material.nu_n=0.5"), Contains("did you mean \"material.damping_n\"?"));
  CHECK_THAT(override_error("material.mu=0.5"),
             Contains("--set: material.mu: unknown key; did you mean \"material.friction\"?"));
  CHECK_THAT(override_error("run.wall_mode=top"), Contains("expected one of \"symmetric\", \"bottom-fixed\""));
}

TEST_CASE("validate checks a hand-built configuration", "[io][config]") {
  ExperimentConfig c;
  CHECK_NOTHROW(validate(c, "built"));
  c.material.kn = -1.0;
  CHECK_THROWS_WITH(validate(c, "built"), Contains("built: material.kn: expected a value > 0"));
  c = ExperimentConfig{};
  c.material.damping = Damping::paper_literal;  // restitution_n still the calibrated value
  CHECK_THROWS_WITH(validate(c, "built"), Contains("conflicts with material.damping"));
}

TEST_CASE("every key is documented in docs/configuration.md with its unit", "[io][config]") {
  std::ifstream in(std::string(GOUGE_SOURCE_DIR) + "/docs/configuration.md");
  REQUIRE(in);
  std::stringstream doc;
  doc << in.rdbuf();
  for (const KeyInfo& k : config_keys()) {
    INFO(k.name);
    CHECK_THAT(doc.str(), Contains("| `" + std::string(k.name) + "` | " + std::string(k.unit) + " |"));
  }
}

TEST_CASE("a law's [law] keys are parsed, range-checked, overridden and written back", "[experiment][config]") {
  const std::vector<LawKey> keys{{"cohesion", "N/m^2", "attraction per unit contact length", 10.0, 0.0, 1e6},
                                 {"rolling", "-", "rolling resistance", 0.0, 0.0, 1.0}};
  const auto c = parse_config("[law]\ncohesion = 2.5\n", "law.toml", keys);
  CHECK(c.law.get("cohesion") == 2.5);
  CHECK(c.law.get("rolling") == 0.0);
  CHECK_THROWS_WITH(c.law.get("nope"), Contains("law.nope"));
  const std::string text = to_toml(c);
  CHECK_THAT(text, Contains("[law]"));
  CHECK(parse_config(text, "again", keys) == c);
  auto d = c;
  apply_override(d, "law.rolling=0.25");
  CHECK(d.law.get("rolling") == 0.25);
  CHECK_THROWS_WITH(apply_override(d, "law.cohesion=-1"), Contains("--set: law.cohesion: expected a value ≥ 0"));
  CHECK_THROWS_WITH(parse_config("[law]\ncohesin = 1\n", "law.toml", keys),
                    Contains("law.toml:2: law.cohesin: unknown key; did you mean \"law.cohesion\"?"));
  std::size_t law_keys = 0;
  for (const KeyInfo& k : config_keys(keys)) law_keys += k.name.starts_with("law.") ? 1U : 0U;
  CHECK(law_keys == 2);
}

TEST_CASE("wall friction is its own key, \"same\" by default", "[experiment][config]") {
  ExperimentConfig c;
  CHECK_FALSE(c.material.wall_friction.has_value());
  apply_override(c, "material.wall_friction=0.2");
  REQUIRE(c.material.wall_friction.has_value());
  CHECK(*c.material.wall_friction == 0.2);
  CHECK(parse_config(to_toml(c), "again") == c);
  apply_override(c, "material.wall_friction=same");
  CHECK_FALSE(c.material.wall_friction.has_value());
}

TEST_CASE("a directory is not a configuration file", "[experiment][config]") {
  CHECK_THROWS_WITH(load_config(GOUGE_SOURCE_DIR), Contains("is a directory; expected a TOML configuration file"));
}

TEST_CASE("the time-series cadence auto is 100 steps, or at most 50,000 rows for long runs", "[experiment][config]") {
  CHECK(ExperimentConfig{}.output.timeseries_every == 0);  // the default is auto
  CHECK(auto_timeseries_every(1) == 100);
  CHECK(auto_timeseries_every(480000) == 100);      // the default experiment
  CHECK(auto_timeseries_every(5000000) == 100);
  CHECK(auto_timeseries_every(5000001) == 200);
  CHECK(auto_timeseries_every(16000000) == 400);    // strain 10 at 10x the paper's rate
  CHECK(auto_timeseries_every(1000000000) == 20000);  // strain 62.5 at the paper's rate
  ExperimentConfig c;
  c.run.strain = 10.0;
  resolve_output(c);
  CHECK(c.output.timeseries_every == 400);
  CHECK(total_steps(c) / c.output.timeseries_every <= 50000);
  c.output.timeseries_every = 7;  // an explicit cadence is kept
  resolve_output(c);
  CHECK(c.output.timeseries_every == 7);
  // the resolved number round-trips through config.toml, so that a resume keeps it
  const auto back = parse_config(to_toml(c), "resolved.toml");
  CHECK(back.output.timeseries_every == 7);
}
