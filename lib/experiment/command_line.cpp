// The command line of an experiment program (CLI11 stays in this file).
#include <gouge/experiment/program.hpp>

#include <CLI/CLI.hpp>
#include <fmt/core.h>

#include <cstdint>
#include <cstdio>
#include <string>
#include <vector>

namespace gouge::experiment {
namespace {

std::string key_list(const Program& program, std::span<const LawKey> law_keys) {
  std::string s = "\nConfiguration keys (TOML tables; --set table.key=value):\n";
  for (const auto& k : config_keys(law_keys)) s += fmt::format("  {:<34} [{}] {}\n", k.name, k.unit, k.meaning);
  s += fmt::format(
      "\nExit status: 0 done, 1 file error, 2 bad command line or configuration (nothing written),\n"
      "3 simulation failure (state saved). See docs/shear.md; {} writes timeseries.csv, events.csv,\n"
      "summary.json, config.toml, VTK snapshots and checkpoints into --out DIR.\n",
      program.name);
  return s;
}

CommandLine failed(const Program& program, int code, const std::string& message) {
  std::fprintf(stderr, "%s: %s\n", program.name.c_str(), message.c_str());
  return {std::nullopt, code};
}

}  // namespace

CommandLine parse_command_line(int argc, const char* const* argv, const Program& program,
                               std::span<const LawKey> law_keys) {
  CLI::App app{program.name + ": " + program.description};
  app.footer(key_list(program, law_keys));
  std::string config_path, out, resume;
  std::vector<std::string> sets;
  std::optional<std::int64_t> steps;
  std::optional<double> strain;
  bool force = false;
  unsigned threads = 1;
  app.add_option("config", config_path, "TOML experiment file (default: the embedded default experiment)");
  app.add_option("--set", sets, "override one key, e.g. --set material.friction=0 (repeatable)")->take_all();
  auto* o_steps = app.add_option("--steps", steps, "total number of steps (overrides run.steps/run.strain)");
  auto* o_strain = app.add_option("--strain", strain, "total strain (overrides run.strain, clears run.steps)");
  o_steps->excludes(o_strain);
  auto* o_out = app.add_option("--out", out, "output directory (created if needed)");
  auto* o_resume = app.add_option("--resume", resume, "continue the run in this directory from its checkpoint");
  auto* o_force = app.add_flag("--force", force, "overwrite a run already in the --out directory");
  app.add_option("--threads", threads,
                 "threads of the contact loop (default 1; the results are the same for any number; pays from "
                 "32x32 particles on)")
      ->check(CLI::Range(1U, 1024U));
  o_out->excludes(o_resume);
  o_force->excludes(o_resume);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return {std::nullopt, code == 0 ? exit_ok : exit_usage};
  }
  if (out.empty() && resume.empty()) return failed(program, exit_usage, "give --out DIR (or --resume DIR); see --help");
  if (!resume.empty() && (!config_path.empty() || !sets.empty()))
    return failed(program, exit_usage, "--resume takes its configuration from DIR/config.toml: no CONFIG and no --set");

  Request req;
  req.threads = threads;
  try {
    if (!resume.empty()) {
      req.dir = resume;
      req.mode = ExistingRun::resume;
      try {
        prepare_output_dir(req.dir, req.mode);  // checks only: the directory must hold a run
      } catch (const io::IoError& e) {
        return failed(program, exit_io, e.what());
      }
      req.config = load_config(RunPaths(req.dir).config, law_keys);
    } else {
      req.dir = out;
      req.mode = force ? ExistingRun::overwrite : ExistingRun::refuse;
      req.config = config_path.empty() ? parse_config(default_config_text(), "<embedded default>", law_keys)
                                       : load_config(config_path, law_keys);
    }
    // --steps and --strain are the last overrides: all are applied together, then checked once.
    if (steps) {
      if (*steps <= 0)
        return failed(program, exit_usage, fmt::format("--steps: expected a positive number of steps, got {}", *steps));
      sets.push_back(fmt::format("run.steps={}", *steps));
    }
    if (strain) {
      if (!(*strain > 0) || !std::isfinite(*strain))
        return failed(program, exit_usage, fmt::format("--strain: expected a positive finite strain, got {}", *strain));
      sets.push_back(fmt::format("run.strain={}", *strain));  // shortest exact form: the same double
    }
    apply_overrides(req.config, sets);  // checks the whole configuration, even with no override
  } catch (const std::exception& e) {
    return failed(program, exit_usage, e.what());
  }
  try {
    resolve_sample_file(req.config);  // records (or, on --resume, checks) the sample file's hash
  } catch (const std::exception& e) {
    return failed(program, exit_io, e.what());
  }
  return {std::move(req), exit_ok};
}

}  // namespace gouge::experiment
