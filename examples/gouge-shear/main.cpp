// gouge-shear: one shear experiment (DESIGN.md §2; user guide docs/shear.md).
//
//   gouge-shear [CONFIG.toml] [--set key=value]... [--steps N | --strain G] --out DIR [--force]
//   gouge-shear --resume DIR [--steps N | --strain G]
#include "experiment.hpp"

#include <gouge/io/archive.hpp>
#include <gouge/io/config.hpp>
#include <gouge/io/files.hpp>

#include <CLI/CLI.hpp>
#include <fmt/core.h>

#include <cstdio>
#include <exception>
#include <optional>
#include <string>
#include <vector>

namespace {

std::string key_list() {
  std::string s = "\nConfiguration keys (TOML tables; --set table.key=value):\n";
  for (const auto& k : gouge::io::config_keys()) s += fmt::format("  {:<34} [{}] {}\n", k.name, k.unit, k.meaning);
  s += "\nExit status: 0 done, 1 file error, 2 bad command line or configuration (nothing written),\n"
       "3 simulation failure (state saved). See docs/shear.md.\n";
  return s;
}

int fail(int code, const std::string& message) {
  std::fprintf(stderr, "gouge-shear: %s\n", message.c_str());
  return code;
}

}  // namespace

int main(int argc, char** argv) {
  using namespace gouge;
  CLI::App app{"gouge-shear: one shear experiment on a packing of convex polygons (outputs: timeseries.csv, "
               "events.csv, summary.json, config.toml, VTK snapshots, checkpoints)"};
  app.footer(key_list());
  std::string config_path, out, resume;
  std::vector<std::string> sets;
  std::optional<std::uint64_t> steps;
  std::optional<double> strain;
  bool force = false;
  app.add_option("config", config_path, "TOML experiment file (default: the embedded default experiment)");
  app.add_option("--set", sets, "override one key, e.g. --set material.friction=0 (repeatable)")->take_all();
  auto* o_steps = app.add_option("--steps", steps, "total number of steps (overrides run.steps/run.strain)");
  auto* o_strain = app.add_option("--strain", strain, "total strain (overrides run.strain, clears run.steps)");
  o_steps->excludes(o_strain);
  auto* o_out = app.add_option("--out", out, "output directory (created if needed)");
  auto* o_resume = app.add_option("--resume", resume, "continue the run in this directory from its checkpoint");
  auto* o_force = app.add_flag("--force", force, "overwrite a run already in the --out directory");
  o_out->excludes(o_resume);
  o_force->excludes(o_resume);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? 0 : shear::exit_usage;
  }
  if (out.empty() && resume.empty()) return fail(shear::exit_usage, "give --out DIR (or --resume DIR); see --help");
  if (!resume.empty() && (!config_path.empty() || !sets.empty()))
    return fail(shear::exit_usage, "--resume takes its configuration from DIR/config.toml: no CONFIG and no --set");

  shear::Request req;
  try {
    if (!resume.empty()) {
      req.dir = resume;
      req.mode = io::ExistingRun::resume;
      try {
        io::prepare_output_dir(req.dir, req.mode);  // checks only: the directory must hold a run
      } catch (const io::IoError& e) {
        return fail(shear::exit_io, e.what());
      }
      req.config = io::load_config(req.dir / "config.toml");
    } else {
      req.dir = out;
      req.mode = force ? io::ExistingRun::overwrite : io::ExistingRun::refuse;
      req.config = config_path.empty() ? io::parse_config(io::default_config_text(), "<embedded default>")
                                       : io::load_config(config_path);
    }
    // --steps and --strain are the last overrides: all are applied together, then checked once.
    if (steps) {
      if (*steps == 0) return fail(shear::exit_usage, "--steps: expected a positive number of steps, got 0");
      sets.push_back(fmt::format("run.steps={}", *steps));
    }
    if (strain) {
      if (!(*strain > 0)) return fail(shear::exit_usage, fmt::format("--strain: expected a positive strain, got {}", *strain));
      sets.push_back(fmt::format("run.strain={}", *strain));  // shortest exact form: the same double
    }
    io::apply_overrides(req.config, sets);  // checks the whole configuration, even with no override
  } catch (const io::ConfigError& e) {
    return fail(shear::exit_usage, e.what());
  } catch (const std::exception& e) {
    return fail(shear::exit_usage, e.what());
  }

  try {
    return shear::run_experiment(req);
  } catch (const std::invalid_argument& e) {
    return fail(shear::exit_usage, e.what());
  } catch (const std::exception& e) {
    return fail(shear::exit_io, e.what());
  }
}
