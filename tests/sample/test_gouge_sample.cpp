// Tests of the gouge-sample program: JSON report, the file it writes, refusal of bad options.
#include <gouge/sample/sample.hpp>

#include "support/run_program.hpp"

#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include <filesystem>
#include <fstream>
#include <string>

namespace fs = std::filesystem;
using gouge::testing::ProgramResult;
using gouge::testing::slurp;

namespace {

// This process's own scratch folder: CTest runs the cases in parallel.
const fs::path dir = gouge::testing::scratch_dir("sample_program");

/// Runs gouge-sample with `args`, capturing its exit status, stdout and stderr.
ProgramResult run(const std::string& args) {
  return gouge::testing::run_program((fs::path(GOUGE_BINARY_DIR) / "examples" / "gouge-sample" / "gouge-sample").string(), args);
}

}  // namespace

TEST_CASE("gouge-sample writes the sample and prints the JSON report") {
  const fs::path out = dir / "s.txt", svg = dir / "s.svg";
  const ProgramResult r = run("--nx 10 --ny 8 --lambda 2.3 --orientation V --seed 5 --out " + out.string() + " --svg " + svg.string());
  REQUIRE(r.status == 0);
  const nlohmann::json j = nlohmann::json::parse(r.out);
  for (const char* key : {"n_particles", "n_wall", "mean_lambda", "sd_lambda", "nematic_order", "total_area", "box_width",
                          "box_height", "max_vertices", "stretch", "seed"}) {
    CAPTURE(key);
    REQUIRE(j.contains(key));
  }
  REQUIRE(j["n_particles"] == 80);
  REQUIRE(j["n_wall"] == 20);
  REQUIRE(std::abs(j["mean_lambda"].get<double>() - 2.3) < 0.05);
  // The file holds exactly what the library makes for the same options.
  gouge::sample::SampleOptions o;
  o.nx = 10, o.ny = 8, o.lambda = 2.3, o.orientation_deg = 90, o.seed = 5;
  const gouge::sample::Sample want = gouge::sample::generate(o), got = gouge::sample::read_sample(out);
  REQUIRE(got.width == want.width);
  REQUIRE(j["box_width"].get<double>() == want.width);
  REQUIRE(j["box_height"].get<double>() == want.height);
  for (std::size_t k = 0; k < want.cells.size(); ++k) {
    for (int i = 0; i < want.cells[k].size(); ++i) REQUIRE(got.cells[k][i] == want.cells[k][i]);
  }
  REQUIRE(slurp(svg).find("</svg>") != std::string::npos);
  REQUIRE(run("--orientation 90 --nx 10 --ny 8 --lambda 2.3 --seed 5 --out " + (dir / "t.txt").string()).status == 0);
  REQUIRE(slurp(dir / "t.txt") == slurp(out));
}

TEST_CASE("gouge-sample refuses bad options with a message and writes nothing") {
  const fs::path out = dir / "never.txt";
  struct Bad {
    std::string args, what;
  };
  for (const Bad& b : std::vector<Bad>{{"--nx 2", "nx must be at least 3"},
                                       {"--ny 1", "ny must be at least 3"},
                                       {"--spacing 0", "spacing"},
                                       {"--spacing -1", "spacing"},
                                       {"--lambda 0.5", "lambda"},
                                       {"--lambda 1.1", "not above the mean aspect ratio"},
                                       {"--orientation X", "--orientation"},
                                       {"--orientation 45deg", "--orientation"},
                                       {"--shrink 2", "shrink"},
                                       {"--nx ten", "--nx"},
                                       {"--bogus 1", "bogus"}}) {
    CAPTURE(b.args);
    fs::remove(out);
    const ProgramResult r = run(b.args + " --out " + out.string());
    REQUIRE(r.status != 0);
    REQUIRE(r.err.find(b.what) != std::string::npos);
    REQUIRE_FALSE(fs::exists(out));
  }
  const ProgramResult missing = run("--nx 4");
  REQUIRE(missing.status != 0);
  REQUIRE(missing.err.find("--out") != std::string::npos);
  const ProgramResult unwritable = run("--out " + (dir / "no" / "such" / "dir.txt").string());
  REQUIRE(unwritable.status != 0);
  REQUIRE(unwritable.err.find("cannot create a temporary file") != std::string::npos);
}
