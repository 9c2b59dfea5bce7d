// gouge-stats powerlaw: Clauset-Shalizi-Newman power-law fit of one column.
#include "command.hpp"

#include <gouge/stats/binning.hpp>
#include <gouge/stats/powerlaw.hpp>
#include <gouge/stats/table.hpp>

#include <fmt/format.h>

#include <cmath>
#include <optional>
#include <stdexcept>

namespace gouge::stats::cli {
namespace {

struct PowerlawArgs {
  std::string file, column;
  bool discrete = false, compare = false, scan = false, strict = false, binned = false, exact = false;
  std::size_t grid = 200;
  double bins_per_decade = 5.0;
  std::optional<double> binned_x0;
  std::optional<double> xmin;
  double scale = 1.0;
  std::size_t bootstrap = 0;
  unsigned threads = 0;
  std::uint64_t seed = 1;
};

/// The selected column, scaled, with its non-positive values dropped (or refused with --strict),
/// checked integer when discrete; messages name the line.
struct Loaded {
  std::string column;             ///< the column fitted
  std::vector<double> values;     ///< its positive values, scaled
  std::size_t dropped = 0;        ///< non-positive values dropped
  std::size_t first_dropped = 0;  ///< file line of the first of them
};

Loaded load(const PowerlawArgs& a) {
  const Table table = read_table(a.file);
  Loaded l;
  l.column = choose_column(table, a.column);
  const std::vector<double>& column = table.column(l.column);
  l.values.reserve(column.size());
  for (std::size_t i = 0; i < column.size(); ++i) {
    const double x = column[i] * a.scale;
    if (!std::isfinite(x))
      throw InputError(fmt::format("{}:{}: value {} times --scale {} is not finite", table.source, table.lines[i],
                                   column[i], a.scale));
    if (!(x > 0.0)) {
      if (a.strict)
        throw InputError(fmt::format("{}:{}: expected a positive value in column '{}', found {}", table.source,
                                     table.lines[i], l.column, x));
      if (l.dropped++ == 0) l.first_dropped = table.lines[i];
      continue;
    }
    if (a.discrete && x != std::floor(x))
      throw InputError(fmt::format("{}:{}: --discrete needs integers >= 1, found {}", table.source, table.lines[i], x));
    l.values.push_back(x);
  }
  return l;
}

void run(const PowerlawArgs& a, const Output& out) {
  const Loaded loaded = load(a);
  const std::vector<double>& values = loaded.values;
  Warnings warnings;
  if (loaded.dropped > 0)
    warnings.add(fmt::format("{}: dropped {} non-positive value{} of column '{}' (the first at line {}); a power law "
                             "needs x > 0 (--strict refuses them)",
                             a.file, loaded.dropped, loaded.dropped == 1 ? "" : "s", loaded.column,
                             loaded.first_dropped));
  PowerLawOptions options;
  options.discrete = a.discrete;
  options.xmin = a.xmin;
  options.exact = a.exact;
  options.grid_points = a.grid;
  PowerLawFit fit;
  try {
    fit = fit_power_law(values, options);
  } catch (const std::invalid_argument& e) {
    throw InputError(fmt::format("{}: {}", a.file, e.what()));
  }
  nlohmann::json j = {{"alpha", fit.alpha},           {"xmin", fit.xmin},
                      {"n_tail", fit.n_tail},         {"n", fit.n},
                      {"ks_distance", fit.ks_distance}, {"loglikelihood", fit.loglikelihood},
                      {"sigma", fit.sigma},           {"discrete", fit.discrete},
                      {"column", loaded.column},      {"dropped_nonpositive", loaded.dropped},
                      {"xmin_search", a.xmin ? "fixed" : (fit.exact_search ? "exact" : "grid")},
                      {"xmin_candidates", fit.candidates}};
  if (a.bootstrap > 0) {
    const auto b = bootstrap_power_law(values, fit, options, {a.bootstrap, a.seed, a.threads});
    j["p_value"] = b.p_value;
    j["bootstrap_sets"] = b.sets;
    j["seed"] = a.seed;
  }
  if (a.compare) {
    nlohmann::json tests = nlohmann::json::object();
    for (const auto alt : {Alternative::exponential, Alternative::stretched_exponential, Alternative::lognormal,
                           Alternative::truncated_power_law}) {
      const auto r = compare_power_law(values, fit, alt);
      tests[alternative_name(alt)] = {{"ratio", r.ratio},
                                      {"normalized_ratio", r.normalized_ratio},
                                      {"p_value", r.p_value},
                                      {"nested", r.nested},
                                      {"loglikelihood", r.loglikelihood},
                                      {"parameters", r.parameters},
                                      {"converged", r.converged},
                                      {"warnings", r.warnings}};
      for (const auto& w : r.warnings)
        warnings.add(fmt::format("{}: compare: {}; the likelihood ratio against the {} is not meaningful", a.file, w,
                                 alternative_name(alt)));
    }
    j["compare"] = tests;
  }
  if (a.binned) {
    // The paper's convention beside the MLE: least-squares slopes of the log-binned histogram of
    // the same tail (x >= xmin), or from --binned-x0.
    const double x0 = a.binned_x0.value_or(fit.xmin);
    try {
      const LogBinnedSlopes b = log_binned_slopes(values, a.bins_per_decade, x0);
      const auto line = [](const LogLogLine& l) {
        return nlohmann::json{{"slope", l.slope},
                              {"std_error", std::isfinite(l.std_error) ? nlohmann::json(l.std_error) : nlohmann::json()},
                              {"intercept", l.intercept},
                              {"r_squared", l.r_squared}};
      };
      nlohmann::json lower = nlohmann::json::array(), upper = nlohmann::json::array(), count = nlohmann::json::array();
      for (const auto& bin : b.bins) {
        lower.push_back(bin.lower);
        upper.push_back(bin.upper);
        count.push_back(bin.count);
      }
      j["log_binned"] = {{"bins_per_decade", b.bins_per_decade},
                         {"x0", b.x0},
                         {"n", b.n},
                         {"bins", b.bins.size()},
                         {"lower", lower},
                         {"upper", upper},
                         {"count", count},
                         {"per_bin", line(b.per_bin)},
                         {"per_unit_x", line(b.per_unit_x)},
                         {"alpha_per_bin", 1.0 - b.per_bin.slope},
                         {"alpha_per_unit_x", -b.per_unit_x.slope}};
    } catch (const std::invalid_argument& e) {
      j["log_binned"] = nullptr;
      warnings.add(fmt::format("{}: log-binned slopes: {}", a.file, e.what()));
    }
  }
  if (a.scan) {
    nlohmann::json curve = nlohmann::json::array();
    for (const auto& p : scan_xmin(values, a.discrete))
      curve.push_back({{"xmin", p.xmin}, {"alpha", p.alpha}, {"sigma", p.sigma}, {"ks_distance", p.ks_distance}, {"n_tail", p.n_tail}});
    j["scan"] = curve;
  }
  j["warnings"] = warnings.json();
  out.print(j);
}

[[maybe_unused]] const bool registered = register_command({
    "powerlaw",
    "Fit a power law (Clauset, Shalizi & Newman 2009): alpha, xmin, KS distance, bootstrap p-value, LR tests",
    [](CLI::App& sub) {
      auto a = std::make_shared<PowerlawArgs>();
      sub.add_option("FILE", a->file, "Input: one number a line, or CSV with a header")->required();
      sub.add_option("--column", a->column, "Column of a CSV file (needed when it has several numeric columns)");
      sub.add_flag("--discrete", a->discrete, "Integer data: discrete power law (Hurwitz zeta)");
      sub.add_option("--xmin", a->xmin, "Fixed xmin (default: minimise the KS distance)")->check(finite_positive());
      sub.add_flag("--exact", a->exact,
                   "Scan every candidate xmin (default: exactly up to 10^4 candidates, nested grids beyond)");
      sub.add_option("--grid", a->grid, "Candidates per level of the nested xmin grid")
          ->capture_default_str()
          ->check(CLI::Range(std::size_t{8}, std::size_t{100'000}));
      sub.add_option("--scale", a->scale, "Multiply every value by this factor first")->check(finite_positive());
      sub.add_flag("--strict", a->strict, "Refuse non-positive values instead of dropping them with a warning");
      sub.add_option("--bootstrap", a->bootstrap, "Number of bootstrap sets for the goodness-of-fit p-value (at most 10^7)")
          ->check(CLI::Range(std::size_t{0}, std::size_t{10'000'000}));
      sub.add_option("--threads", a->threads, "Bootstrap threads (0: all cores; the result does not depend on it)")
          ->check(CLI::Range(0U, 1024U));
      sub.add_option("--seed", a->seed, "Bootstrap seed");
      sub.add_flag("--compare", a->compare, "Likelihood-ratio tests against exponential, stretched exponential, "
                                            "log-normal and truncated power law");
      sub.add_flag("--binned", a->binned,
                   "Also the least-squares slopes of the log-binned histogram, per bin and per unit x (key log_binned)");
      sub.add_option("--bins-per-decade", a->bins_per_decade, "Logarithmic bins a decade for --binned")
          ->capture_default_str()
          ->check(finite_in(0.1, 1000.0));
      sub.add_option("--binned-x0", a->binned_x0, "Lowest bin edge for --binned (default: the fitted xmin)")
          ->check(finite_positive());
      sub.add_flag("--scan", a->scan, "Also print the exponent-against-xmin curve (key scan)");
      auto out = add_output_options(sub);
      sub.callback([a, out] { run(*a, *out); });
    },
});

}  // namespace
}  // namespace gouge::stats::cli
