// Figs. 6 and 7 of Peña et al.: the distribution D(E_r) of the released energy on logarithmic bins,
// one curve per run, with the paper's least-squares line and the maximum-likelihood power law.
// The two figures differ only in the runs given (6a seeds, 6b shapes at μ = 0.5, 7a frictions,
// 7b shapes at μ = 0); --figure names the files. Writes
//   figNN_histogram.csv  one row per non-empty bin of each run: edges, centre, count, density
//   figNN_fits.csv       one row per run: the least-squares slopes of the log-log histogram in both
//                        conventions (per bin ≈ 1 − α, the paper's c; per unit E ≈ −α) and the
//                        Clauset-Shalizi-Newman MLE α with xmin, σ and a bootstrap interval
#include "figure.hpp"

#include <gouge/stats/binning.hpp>
#include <gouge/stats/powerlaw.hpp>

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <memory>

using namespace gouge;
using namespace gouge::figures;

namespace {

struct Options {
  int figure = 6;
  double bins_per_decade = 5.0;
  bool only_steady = false;
  std::string ls_from = "all";
  std::size_t bootstrap = 500;
  std::size_t gof = 0;
  std::uint64_t seed = 1;
  unsigned threads = 1;
  double level = 0.95;
};

void body(const Options& o, std::span<const Run> runs, Outputs& out) {
  CsvTable histogram({{"run", "-"}, {"label", ""}, {"lower", "J/m"}, {"upper", "J/m"}, {"centre", "J/m"},
                      {"count", "-"}, {"density", "m/J"}});
  CsvTable fits({{"run", "-"}, {"label", ""}, {"configuration", ""}, {"directory", ""}, {"n_events", "-"},
                 {"n_used", "-"}, {"bins_per_decade", "-"}, {"ls_x0", "J/m"}, {"ls_bins", "-"},
                 {"slope_per_bin", "-"}, {"slope_per_bin_std", "-"}, {"intercept_per_bin", "-"},
                 {"r_squared_per_bin", "-"}, {"slope_per_unit_e", "-"}, {"slope_per_unit_e_std", "-"},
                 {"intercept_per_unit_e", "-"}, {"alpha_per_bin", "-"}, {"alpha_per_unit_e", "-"},
                 {"alpha_mle", "-"}, {"alpha_mle_sigma", "-"}, {"xmin", "J/m"}, {"n_tail", "-"},
                 {"ks_distance", "-"}, {"alpha_lower", "-"}, {"alpha_upper", "-"}, {"alpha_bootstrap_median", "-"},
                 {"confidence_level", "-"}, {"bootstrap_sets", "-"}, {"bootstrap_failed", "-"},
                 {"gof_p_value", "-"}, {"gof_sets", "-"}});
  for (const Run& run : runs) {
    const stats::Table& ev = run.reader.events();
    const auto& energy = column(ev, "released_energy");
    const std::vector<std::size_t> rows = selected_events(run, o.only_steady);
    std::vector<double> e;
    std::size_t dropped = 0;
    for (const std::size_t r : rows) {
      if (energy[r] > 0) {
        e.push_back(energy[r]);
      } else {
        ++dropped;
      }
    }
    if (dropped > 0)
      warn(fmt::format("{}: {} events with E_r <= 0 left out (a logarithmic axis needs E_r > 0)", ev.source, dropped));
    const auto index = static_cast<std::int64_t>(run.index);
    if (e.empty()) {
      warn(fmt::format("{}: no events with E_r > 0; the run has no curve", ev.source));
      continue;
    }
    for (const stats::LogBin& b : stats::log_binned_pdf(e, o.bins_per_decade))
      histogram.add({index, run.label, b.lower, b.upper, b.centre, static_cast<std::int64_t>(b.count), b.density});

    // The fits need a few distinct values; a run without them keeps its curve and gets empty cells.
    stats::PowerLawFit mle;
    mle.alpha = mle.xmin = mle.sigma = mle.ks_distance = missing;
    stats::AlphaInterval ci;
    ci.lower = ci.upper = ci.median = missing;
    double gof = missing;
    try {
      mle = stats::fit_power_law(e);
      if (o.bootstrap > 0) ci = stats::bootstrap_alpha_interval(e, {}, {o.bootstrap, o.seed, o.threads}, o.level);
      if (o.gof > 0) gof = stats::bootstrap_power_law(e, mle, {}, {o.gof, o.seed, o.threads}).p_value;
    } catch (const std::invalid_argument& x) {
      warn(fmt::format("{}: no power-law fit: {}", ev.source, x.what()));
    }
    const double x0 = o.ls_from == "xmin" && std::isfinite(mle.xmin) ? mle.xmin : *std::min_element(e.begin(), e.end());
    stats::LogBinnedSlopes ls;
    ls.x0 = x0;
    ls.per_bin.slope = ls.per_bin.std_error = ls.per_bin.intercept = ls.per_bin.r_squared = missing;
    ls.per_unit_x = ls.per_bin;
    try {
      ls = stats::log_binned_slopes(e, o.bins_per_decade, x0);
    } catch (const std::invalid_argument& x) {
      warn(fmt::format("{}: no least-squares line: {}", ev.source, x.what()));
    }
    fits.add({index, run.label, run.configuration, run.reader.paths().dir.string(),
              static_cast<std::int64_t>(rows.size()), static_cast<std::int64_t>(e.size()), o.bins_per_decade, ls.x0,
              static_cast<std::int64_t>(ls.bins.size()), ls.per_bin.slope, ls.per_bin.std_error, ls.per_bin.intercept,
              ls.per_bin.r_squared, ls.per_unit_x.slope, ls.per_unit_x.std_error, ls.per_unit_x.intercept,
              1.0 - ls.per_bin.slope, -ls.per_unit_x.slope, mle.alpha, mle.sigma, mle.xmin,
              static_cast<std::int64_t>(mle.n_tail), mle.ks_distance, ci.lower, ci.upper, ci.median, o.level,
              static_cast<std::int64_t>(ci.sets), static_cast<std::int64_t>(ci.failed), gof,
              static_cast<std::int64_t>(o.gof)});
  }
  if (histogram.rows() == 0) throw stats::InputError("no run has an event with E_r > 0: nothing to draw");
  out.add(fmt::format("fig{:02}_histogram.csv", o.figure), histogram);
  out.add(fmt::format("fig{:02}_fits.csv", o.figure), fits);
}

}  // namespace

int main(int argc, char** argv) {
  auto o = std::make_shared<Options>();
  Program p;
  p.name = "fig06_energy_distribution";
  p.description = "Figs. 6 and 7: D(E_r) on log bins per run, least-squares slopes and the power-law MLE";
  p.options = [o](CLI::App& app) {
    app.add_option("--figure", o->figure, "Figure number in the file names (6 or 7)")
        ->capture_default_str()
        ->check(CLI::IsMember({6, 7}));
    app.add_option("--bins-per-decade", o->bins_per_decade, "Logarithmic bins a decade")
        ->capture_default_str()
        ->check(CLI::Range(0.1, 1000.0));
    app.add_flag("--only-steady", o->only_steady, "Only the events whose 'steady' column is 1 (when it exists)");
    app.add_option("--ls-from", o->ls_from,
                   "Least-squares line over all bins from the smallest E_r (the paper's) or from the MLE's xmin")
        ->capture_default_str()
        ->check(CLI::IsMember({"all", "xmin"}));
    app.add_option("--bootstrap", o->bootstrap, "Resamples of the bootstrap interval of alpha (0: none)")
        ->capture_default_str()
        ->check(CLI::Range(std::size_t{0}, std::size_t{1'000'000}));
    app.add_option("--level", o->level, "Coverage of the bootstrap interval")
        ->capture_default_str()
        ->check(CLI::Range(0.5, 0.999));
    app.add_option("--gof", o->gof, "Sets of Clauset's goodness-of-fit bootstrap (p-value; 0: none)")
        ->capture_default_str()
        ->check(CLI::Range(std::size_t{0}, std::size_t{1'000'000}));
    app.add_option("--seed", o->seed, "Seed of the bootstraps")->capture_default_str();
    app.add_option("--threads", o->threads, "Bootstrap threads (0: all cores; the result does not depend on it)")
        ->capture_default_str()
        ->check(CLI::Range(0U, 1024U));
  };
  p.body = [o](std::span<const Run> runs, Outputs& out) { body(*o, runs, out); };
  return figure_main(p, argc, argv);
}
