// The campaign file, run names, the merged tables and the partition (campaign/campaign.hpp).
#include <gouge/campaign/campaign.hpp>
#include <gouge/campaign/executor.hpp>

#include "support/run_program.hpp"

#include <catch2/catch.hpp>

#include <fstream>

using namespace gouge;
using Catch::Matchers::Contains;

namespace {

campaign::Campaign parse(const std::string& text) { return campaign::parse_campaign(text, "c.toml", "."); }

std::string error_of(const std::string& text) {
  try {
    (void)parse(text);
  } catch (const campaign::CampaignError& e) {
    return e.what();
  }
  return "no error";
}

constexpr const char* two_axes = R"(
[campaign]
strain = 0.5
[set]
sample.nx = 8
output.timeseries_every = 640
[[grid]]
axes = [
  { keys = ["sample.lambda", "sample.orientation"], values = [[1.0, "H"], [2.3, "V"]] },
  { key = "material.friction", values = [0.5, 0.0, 5] },
]
)";

}  // namespace

TEST_CASE("campaign: a grid is the product of its axes, the first outermost, named by its values") {
  const auto c = parse(two_axes);
  REQUIRE(c.runs.size() == 6);
  CHECK(c.keys == std::vector<std::string>{"sample.lambda", "sample.orientation", "material.friction"});
  CHECK(c.runs[0].id == "lambda=1.0_orientation=H_friction=0.5");
  CHECK(c.runs[1].id == "lambda=1.0_orientation=H_friction=0.0");
  CHECK(c.runs[2].id == "lambda=1.0_orientation=H_friction=5.0");
  CHECK(c.runs[3].id == "lambda=2.3_orientation=V_friction=0.5");
  CHECK(c.runs[3].values == std::vector<std::string>{"2.3", "V", "0.5"});
  // every value goes through the experiment's schema: the same doubles as --set gives
  const auto& r = c.runs[3].config;
  CHECK(r.sample.lambda == 2.3);
  CHECK(r.material.friction == 0.5);
  CHECK(r.sample.nx == 8);
  CHECK(r.run.strain == 0.5);
  CHECK(r.output.timeseries_every == 640);
  CHECK(c.runs[2].config.material.friction == 5.0);  // an integer for a number key
}

TEST_CASE("campaign: an experiment two grids list is made once, under the first grid's name") {
  const auto c = parse(std::string(two_axes) + R"(
[[grid]]
axes = [ { key = "sample.seed", values = [1, 2] } ]
set = { "sample.nx" = 8 }
[[grid]]
strain = 2.0
axes = [ { key = "run.dt", values = [0.0025] } ]
)");
  // seed 1 with the base's shape and friction is the first grid's first run
  REQUIRE(c.runs.size() == 8);
  CHECK(c.runs[6].id == "seed=2");
  CHECK(c.runs[6].config.sample.seed == 2);
  CHECK(c.runs[6].values == std::vector<std::string>{"1.0", "H", "0.5", "2", "0.005"});
  CHECK(c.runs[7].id == "dt=0.0025");
  CHECK(c.runs[7].config.run.strain == 2.0);  // the grid's own strain
  CHECK(c.keys.back() == "run.dt");
}

TEST_CASE("campaign: the same experiment with two strains is refused") {
  CHECK_THAT(error_of(std::string(two_axes) + R"(
[[grid]]
strain = 1.0
axes = [ { key = "sample.seed", values = [1] } ]
)"),
             Contains("the experiment of run lambda=1.0_orientation=H_friction=0.5 is listed twice with different strains"));
}

TEST_CASE("campaign: bad files are refused with the file, line and key") {
  CHECK_THAT(error_of("[campaign]\nstrain = 1\nspeed = 2\n[[grid]]\naxes = [{key=\"sample.seed\", values=[1]}]\n"),
             Contains("c.toml:3: campaign.speed: unknown key"));
  CHECK_THAT(error_of("[campaign]\nstrain = -1\n"), Contains("c.toml:2: campaign.strain: expected a positive number"));
  CHECK_THAT(error_of("[campaign]\nstrain = 1\n"), Contains("grid: expected at least one [[grid]] table"));
  CHECK_THAT(error_of("[[grid]]\naxes = [{keys=[\"sample.lambda\", \"sample.orientation\"], values=[[1.0]]}]\n"),
             Contains("c.toml:2: grid[1].axes[1].values: expected one array of 2 values per point"));
  CHECK_THAT(error_of("[[grid]]\naxes = [{key=\"sample.lambda\", values=[-1.0]}]\n"), Contains("sample.lambda"));
  CHECK_THAT(error_of("[[grid]]\naxes = [{key=\"sample.lamda\", values=[2.3]}]\n"), Contains("did you mean \"sample.lambda\""));
  CHECK_THAT(error_of("[[grid]]\naxes = [{key=\"sample.seed\", values=[1]}, {key=\"sample.seed\", values=[2]}]\n"),
             Contains("sample.seed is on two axes"));
  CHECK_THAT(error_of("[plan]\nx = 1\n"), Contains("c.toml:1: plan: unknown table"));
  CHECK_THAT(error_of("[[grid]\n"), Contains("c.toml:1:"));
}

TEST_CASE("campaign: the example parses into two configurations times two seeds") {
  const auto c = parse(std::string(campaign::example_campaign_text()));
  REQUIRE(c.runs.size() == 4);
  CHECK(c.runs[1].id == "lambda=1.0_orientation=H_seed=2");
  CHECK(c.runs[2].config.sample.lambda == 2.3);
  for (const auto& r : c.runs) CHECK(r.cells() == 64);
}

TEST_CASE("campaign: partition is longest work first onto the least loaded part") {
  const std::vector<double> work{3, 7, 5, 2, 2};
  const auto parts = campaign::partition(work, 2);
  REQUIRE(parts.size() == 2);
  CHECK(parts[0] == std::vector<std::size_t>{1, 3});     // 7 + 2
  CHECK(parts[1] == std::vector<std::size_t>{2, 0, 4});  // 5 + 3 + 2
  CHECK(campaign::partition(work, 1)[0].size() == 5);
  CHECK(campaign::partition(std::vector<double>{}, 3).size() == 3);
}

TEST_CASE("campaign: runs not on disk are pending and merge lists them in runs.csv only") {
  const auto dir = testing::fresh_dir("campaign", "merge");
  const auto c = parse(two_axes);
  for (const auto& r : c.runs) CHECK(campaign::inspect(dir, r).status == campaign::RunStatus::pending);
  CHECK(campaign::runs_to_do(dir, c).size() == 6);
  CHECK(campaign::merge(dir, c).empty());
  const std::string runs = testing::slurp(dir / "runs.csv");
  CHECK_THAT(runs, Contains("run,sample.lambda,sample.orientation,material.friction,status,target_strain"));
  CHECK_THAT(runs, Contains("lambda=2.3_orientation=V_friction=5.0,2.3,V,5.0,pending,0.5,0,0,"));
  const std::string catalogue = testing::slurp(dir / "catalogue.csv");
  CHECK(std::count(catalogue.begin(), catalogue.end(), '\n') == 2);  // header and units
  CHECK_THAT(catalogue, Contains("run,sample.lambda,sample.orientation,material.friction,start_time,end_time"));
}
