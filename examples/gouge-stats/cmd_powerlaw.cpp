// gouge-stats powerlaw: Clauset-Shalizi-Newman power-law fit of one column.
#include "command.hpp"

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
  bool discrete = false, compare = false, scan = false;
  std::optional<double> xmin;
  double scale = 1.0;
  std::size_t bootstrap = 0;
  unsigned threads = 0;
  std::uint64_t seed = 1;
};

/// The selected column, scaled, checked positive (and integer when discrete), naming the line.
std::vector<double> load(const PowerlawArgs& a) {
  const Table table = read_table(a.file);
  std::string name = a.column;
  if (name.empty()) {
    for (std::size_t i = 0; i < table.names.size() && name.empty(); ++i)
      if (table.problems[i].empty()) name = table.names[i];
    if (name.empty()) throw InputError(table.problems.front());
  }
  std::vector<double> values = table.column(name);
  for (std::size_t i = 0; i < values.size(); ++i) {
    values[i] *= a.scale;
    if (!(values[i] > 0.0) || !std::isfinite(values[i]))
      throw InputError(fmt::format("{}:{}: expected a positive value in column '{}', found {}", table.source,
                                   table.lines[i], name, values[i]));
    if (a.discrete && values[i] != std::floor(values[i]))
      throw InputError(fmt::format("{}:{}: --discrete needs integers >= 1, found {}", table.source, table.lines[i],
                                   values[i]));
  }
  return values;
}

void run(const PowerlawArgs& a, const Output& out) {
  const auto values = load(a);
  PowerLawOptions options;
  options.discrete = a.discrete;
  options.xmin = a.xmin;
  PowerLawFit fit;
  try {
    fit = fit_power_law(values, options);
  } catch (const std::invalid_argument& e) {
    throw InputError(fmt::format("{}: {}", a.file, e.what()));
  }
  nlohmann::json j = {{"alpha", fit.alpha},           {"xmin", fit.xmin},
                      {"n_tail", fit.n_tail},         {"n", fit.n},
                      {"ks_distance", fit.ks_distance}, {"loglikelihood", fit.loglikelihood},
                      {"sigma", fit.sigma},           {"discrete", fit.discrete}};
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
                                      {"parameters", r.parameters}};
    }
    j["compare"] = tests;
  }
  if (a.scan) {
    nlohmann::json curve = nlohmann::json::array();
    for (const auto& p : scan_xmin(values, a.discrete))
      curve.push_back({{"xmin", p.xmin}, {"alpha", p.alpha}, {"sigma", p.sigma}, {"ks_distance", p.ks_distance}, {"n_tail", p.n_tail}});
    j["scan"] = curve;
  }
  out.print(j);
}

[[maybe_unused]] const bool registered = register_command({
    "powerlaw",
    "Fit a power law (Clauset, Shalizi & Newman 2009): alpha, xmin, KS distance, bootstrap p-value, LR tests",
    [](CLI::App& sub) {
      auto a = std::make_shared<PowerlawArgs>();
      sub.add_option("FILE", a->file, "Input: one number a line, or CSV with a header")->required();
      sub.add_option("--column", a->column, "Column of a CSV file (default: the first numeric one)");
      sub.add_flag("--discrete", a->discrete, "Integer data: discrete power law (Hurwitz zeta)");
      sub.add_option("--xmin", a->xmin, "Fixed xmin (default: minimise the KS distance)");
      sub.add_option("--scale", a->scale, "Multiply every value by this factor first")->check(CLI::PositiveNumber);
      sub.add_option("--bootstrap", a->bootstrap, "Number of bootstrap sets for the goodness-of-fit p-value");
      sub.add_option("--threads", a->threads, "Bootstrap threads (0: all cores; the result does not depend on it)");
      sub.add_option("--seed", a->seed, "Bootstrap seed");
      sub.add_flag("--compare", a->compare, "Likelihood-ratio tests against exponential, stretched exponential, "
                                            "log-normal and truncated power law");
      sub.add_flag("--scan", a->scan, "Also print the exponent-against-xmin curve (key scan)");
      auto out = add_output_options(sub);
      sub.callback([a, out] { run(*a, *out); });
    },
});

}  // namespace
}  // namespace gouge::stats::cli
