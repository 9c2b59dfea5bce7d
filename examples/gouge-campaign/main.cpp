// gouge-campaign: a grid of shear experiments (DESIGN.md §2; docs/campaign.md).
//
//   gouge-campaign CAMPAIGN.toml --out DIR [--jobs N]       local pool, then the merged tables
//   mpirun -np N gouge-campaign CAMPAIGN.toml --out DIR      the runs shared over the MPI ranks
//   gouge-campaign CAMPAIGN.toml --out DIR --only ID|INDEX   one run in this process (job arrays)
//   gouge-campaign CAMPAIGN.toml --out DIR --merge | --list
//   gouge-campaign --print-example
#include <gouge/campaign/executor.hpp>
#include <gouge/experiment/experiment.hpp>
#include <gouge/io/files.hpp>

#include <CLI/CLI.hpp>
#include <fmt/core.h>

#include <charconv>
#include <cstdio>
#include <thread>

namespace {

namespace fs = std::filesystem;
using namespace gouge;

enum : int { exit_failed_run = 3, exit_interrupted = 130 };

/// The run named by `what`: its id, or its 0-based index in the campaign.
std::size_t find_run(const campaign::Campaign& c, const std::string& what) {
  for (std::size_t i = 0; i < c.runs.size(); ++i)
    if (c.runs[i].id == what) return i;
  std::size_t index = 0;
  const auto [end, ec] = std::from_chars(what.data(), what.data() + what.size(), index);
  if (ec == std::errc{} && end == what.data() + what.size() && index < c.runs.size()) return index;
  throw campaign::CampaignError(fmt::format("--only {}: no run of that id, and not an index 0 to {} (see --list)", what,
                                            c.runs.size() - 1));
}

void list(const fs::path& dir, const campaign::Campaign& c) {
  std::printf("%5s  %-8s  %21s  %7s  %s\n", "index", "status", "strain / target", "events", "run");
  for (std::size_t i = 0; i < c.runs.size(); ++i) {
    const campaign::RunProgress p = campaign::inspect(dir, c.runs[i]);
    std::printf("%5zu  %-8s  %10.4g / %-8.4g  %7llu  %s\n", i, std::string(campaign::status_name(p.status)).c_str(), p.strain,
                c.runs[i].config.run.strain, static_cast<unsigned long long>(p.n_events), c.runs[i].id.c_str());
  }
}

int write_tables(const fs::path& dir, const campaign::Campaign& c) {
  for (const auto& w : campaign::merge(dir, c)) std::fprintf(stderr, "gouge-campaign: warning: %s\n", w.c_str());
  std::printf("gouge-campaign: %s; wrote %s, %s, %s\n", campaign::progress_line(dir, c, 0, 0).c_str(),
              (dir / "catalogue.csv").c_str(), (dir / "intervals.csv").c_str(), (dir / "runs.csv").c_str());
  return experiment::exit_ok;
}

int report_failures(const std::vector<campaign::Failure>& failures) {
  if (failures.empty()) return experiment::exit_ok;
  int code = exit_failed_run;
  for (const auto& f : failures) {
    std::fprintf(stderr, "gouge-campaign: %s: %s %d\n", f.id.c_str(), f.status > 128 ? "stopped by signal" : "exit status",
                 f.status > 128 ? f.status - 128 : f.status);
    if (f.status > 128) code = exit_interrupted;
  }
  return code;
}

/// The runs of one MPI rank: the not-done runs are shared by a longest-work-first partition,
/// which every rank computes from the same state on disk before any of them starts. A problem on
/// one rank never leaves the others waiting: every step ends in a collective that all ranks reach.
int run_mpi(int& argc, char**& argv, const fs::path& dir, const campaign::Campaign& c, unsigned threads) {
  const campaign::MpiWorld world(argc, argv);
  const auto problem = [&](const std::exception& e) {
    std::fprintf(stderr, "gouge-campaign: rank %d: %s\n", world.rank(), e.what());
    return int{experiment::exit_io};
  };
  std::optional<experiment::RunLock> lock;
  std::vector<std::size_t> todo, share;
  int status = 0;
  try {
    if (world.rank() == 0) {
      lock.emplace(dir);
      io::write_file_atomic(dir / "campaign.toml", c.text);
    }
    todo = campaign::runs_to_do(dir, c);
    std::vector<double> work;
    for (std::size_t i : todo) work.push_back(campaign::inspect(dir, c.runs[i]).remaining_work(c.runs[i]));
    share = campaign::partition(work, static_cast<std::size_t>(world.size()))[static_cast<std::size_t>(world.rank())];
  } catch (const std::exception& e) {
    status = problem(e);
  }
  // every rank has read the state on disk before any run starts; all stop if one could not
  if (world.max(status) != 0) return experiment::exit_io;
  int worst = 0;
  for (std::size_t k : share) {
    const campaign::Run& r = c.runs[todo[k]];
    std::printf("gouge-campaign: rank %d of %d: %s\n", world.rank(), world.size(), r.id.c_str());
    std::fflush(stdout);
    int code = 0;
    try {
      code = campaign::execute(dir, r, threads);
    } catch (const std::exception& e) {
      code = problem(e);
    }
    if (code != 0) std::fprintf(stderr, "gouge-campaign: rank %d: %s failed with status %d\n", world.rank(), r.id.c_str(), code);
    worst = std::max(worst, code);
  }
  worst = world.max(worst);
  if (world.rank() == 0) {
    try {
      write_tables(dir, c);
    } catch (const std::exception& e) {
      worst = std::max(worst, problem(e));
    }
  }
  return worst == 0 ? int{experiment::exit_ok} : int{exit_failed_run};
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"gouge-campaign: a grid of shear experiments, each an independent gouge-shear run in DIR/runs/ID, "
               "resumable, with the merged tables DIR/catalogue.csv, DIR/intervals.csv and DIR/runs.csv"};
  app.footer(
      "\nUnder mpirun (or srun) the runs are shared over the ranks and rank 0 merges. Runs already at their "
      "strain are skipped; the others continue from their checkpoints; raising a strain in the campaign file "
      "extends them.\nExit status: 0 done, 1 file error, 2 bad command line or campaign file, 3 a run failed, "
      "130 stopped by a signal. See docs/campaign.md.\n");
  std::string file, out;
  std::vector<std::string> only;
  unsigned jobs = 0, threads = 1;
  double progress_every = 60;
  bool print_example = false, do_list = false, do_merge = false;
  app.add_option("campaign", file, "campaign file (TOML; docs/campaign.md)");
  auto* o_out = app.add_option("--out", out, "campaign directory (created if needed)");
  auto* o_jobs = app.add_option("--jobs", jobs, "processes at a time in the local pool (default: all cores)")->check(CLI::PositiveNumber);
  app.add_option("--threads", threads,
                 "threads of each run (gouge-shear --threads; default 1: with --jobs, jobs x threads <= cores)")
      ->check(CLI::Range(1U, 1024U));
  app.add_option("--progress-every", progress_every, "seconds between progress lines (0: only when a run ends)")
      ->check(CLI::NonNegativeNumber);
  auto* o_only = app.add_option("--only", only, "make this run (id or index of --list) in this process, without merging")
                     ->take_all();
  app.add_flag("--list", do_list, "list the runs, their state and directory names, and exit");
  app.add_flag("--merge", do_merge, "write the merged tables from the runs as they are, and exit");
  app.add_flag("--print-example", print_example, "print a miniature campaign (4 runs, about 20 s on one core) and exit");
  o_only->excludes(o_jobs);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? experiment::exit_ok : experiment::exit_usage;
  }
  if (print_example) {
    std::fputs(std::string(campaign::example_campaign_text()).c_str(), stdout);
    return experiment::exit_ok;
  }
  if (file.empty() || o_out->count() == 0) {
    std::fprintf(stderr, "gouge-campaign: give CAMPAIGN.toml and --out DIR (or --print-example); see --help\n");
    return experiment::exit_usage;
  }
  const fs::path dir = out;
  campaign::Campaign c;
  try {
    c = campaign::load_campaign(file);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "gouge-campaign: %s\n", e.what());
    return experiment::exit_usage;
  }
  try {
    if (do_list) return list(dir, c), experiment::exit_ok;
    std::error_code ec;
    fs::create_directories(dir / "runs", ec);
    if (ec) throw io::IoError(fmt::format("{}: cannot create: {}", (dir / "runs").string(), ec.message()));
    if (!only.empty()) {
      int worst = 0;
      for (const auto& what : only)
        worst = std::max(worst, campaign::execute(dir, c.runs[find_run(c, what)], threads));
      return worst;
    }
    if (campaign::launched_by_mpi()) return run_mpi(argc, argv, dir, c, threads);
    const experiment::RunLock lock(dir);
    io::write_file_atomic(dir / "campaign.toml", c.text);
    if (do_merge) return write_tables(dir, c);
    campaign::PoolOptions o;
    o.jobs = jobs > 0 ? jobs : std::max(1U, std::thread::hardware_concurrency());
    o.program = fs::read_symlink("/proc/self/exe");
    o.arguments = {file, "--out", dir.string(), "--threads", std::to_string(threads)};
    o.progress_every = progress_every;
    const auto todo = campaign::runs_to_do(dir, c);
    std::printf("gouge-campaign: %zu of %zu runs to make or continue, %zu at a time; %s\n", todo.size(), c.runs.size(),
                std::min<std::size_t>(o.jobs, todo.size()), campaign::progress_line(dir, c, 0, 0).c_str());
    std::fflush(stdout);
    const auto failures = campaign::run_pool(dir, c, todo, o);
    write_tables(dir, c);
    return report_failures(failures);
  } catch (const campaign::CampaignError& e) {
    std::fprintf(stderr, "gouge-campaign: %s\n", e.what());
    return experiment::exit_usage;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "gouge-campaign: %s\n", e.what());
    return experiment::exit_io;
  }
}
