// Figs. 10 and 11 of Peña et al.: conditional probabilities of an avalanche on a time grid of
// strain Δγ (0.0016): Fig. 10 conditions on the stiffness x = Δτ/Δγ of the interval before,
// Fig. 11 on the force ratio x = F_s/F_n at its end. P(A|x) by Bayes' theorem (and by direct
// counting), P(x|A), P(x); the paper's fit P(A|x) = q log10 x + r, and the normal fit of P(x|A)
// with an Anderson-Darling test. Writes
//   figNN_conditional.csv  one row per bin of each run
//   figNN_fits.csv         one row per run: P(A), q, r, the normal fit
#include "figure.hpp"

#include <gouge/stats/conditional.hpp>

#include <fmt/format.h>

#include <memory>

using namespace gouge;
using namespace gouge::figures;

namespace {

struct Options {
  int figure = 10;
  double dgamma = 0.0016;
  std::size_t bins = 20;
  std::string binning = "auto";
  std::vector<double> window;
};

void body(const Options& o, std::span<const Run> runs, Outputs& out) {
  const bool stiffness = o.figure == 10;
  const std::string x_unit = stiffness ? "N/m^2" : "-";
  CsvTable table({{"run", "-"}, {"label", ""}, {"bin", "-"}, {"lower", x_unit}, {"upper", x_unit},
                  {"centre", x_unit}, {"count_x", "-"}, {"count_xa", "-"}, {"p_x", "-"}, {"p_x_given_a", "-"},
                  {"p_a_given_x", "-"}, {"p_a_given_x_direct", "-"}});
  CsvTable fits({{"run", "-"}, {"label", ""}, {"configuration", ""}, {"directory", ""}, {"variable", ""},
                 {"shear_column", ""}, {"dgamma", "-"}, {"dt", "s"}, {"binning", ""}, {"n_intervals", "-"}, {"n_outside", "-"},
                 {"n_avalanches", "-"},
                 {"p_a", "-"}, {"q", "-"}, {"r", "-"}, {"q_bins", "-"}, {"normal_mean", x_unit},
                 {"normal_sd", x_unit}, {"normal_ad_statistic", "-"}, {"normal_p_value", "-"}, {"normal_n", "-"}});
  if (o.window.size() == 2 && !(o.window[0] < o.window[1]))
    throw stats::InputError(fmt::format("--strain-window {},{}: LO must be below HI", o.window[0], o.window[1]));
  for (const Run& run : runs) {
    const stats::Table& ts = run.reader.timeseries();
    const stats::Table& ev = run.reader.events();
    // τ = shear_stress when the file has it, else F_s (proportional to τ at fixed width; q is unchanged).
    const std::string shear_col = stiffness && experiment::has_column(ts, "shear_stress") ? "shear_stress" : "shear_force";
    const auto& time_all = column(ts, "time");
    const auto& strain_all = column(ts, "strain");
    const auto& shear_all = column(ts, shear_col);
    const auto& normal_all = column(ts, "normal_force");
    const auto& starts = column(ev, "start_time");
    std::vector<double> time, strain, shear, normal;
    for (std::size_t i = 0; i < ts.rows(); ++i) {
      if (o.window.size() == 2 && (strain_all[i] < o.window[0] || strain_all[i] > o.window[1])) continue;
      time.push_back(time_all[i]);
      strain.push_back(strain_all[i]);
      shear.push_back(shear_all[i]);
      normal.push_back(normal_all[i]);
    }
    stats::Conditional c;
    stats::IntervalSeries s;
    try {
      s = stats::interval_series({time, strain, shear, normal, starts}, o.dgamma,
                                 stiffness ? stats::ConditionVariable::stiffness : stats::ConditionVariable::friction);
      stats::ConditionalOptions copt;
      copt.bins = o.bins;
      // Fig. 10 on log bins of the positive stiffness by default: equal-width bins over the whole
      // range are dominated by the rare large negative Δτ/Δγ of stress drops (docs/figures.md).
      copt.binning = stats::parse_binning(o.binning == "auto" ? (stiffness ? "log" : "linear") : o.binning);
      c = stats::conditional_probabilities(s.x, s.starts, copt);
    } catch (const std::invalid_argument& x) {
      warn(fmt::format("{}: no conditional probabilities: {}; the run has no curve", run.reader.paths().dir.string(),
                       x.what()));
      continue;
    }
    const auto index = static_cast<std::int64_t>(run.index);
    for (std::size_t b = 0; b < c.count_x.size(); ++b)
      table.add({index, run.label, static_cast<std::int64_t>(b), c.edges[b], c.edges[b + 1], c.centres[b],
                 static_cast<std::int64_t>(c.count_x[b]), static_cast<std::int64_t>(c.count_xa[b]), c.p_x[b],
                 c.p_x_given_a[b], c.p_a_given_x_bayes[b], c.p_a_given_x_direct[b]});
    const stats::NormalFit& nf = c.x_given_a;
    const bool has_normal = c.has_normal_fit;
    fits.add({index, run.label, run.configuration, run.reader.paths().dir.string(),
              std::string(stiffness ? "stiffness" : "friction"), shear_col, o.dgamma, s.dt,
              o.binning == "auto" ? std::string(stiffness ? "log" : "linear") : o.binning,
              static_cast<std::int64_t>(c.n_pairs), static_cast<std::int64_t>(c.n_outside),
              static_cast<std::int64_t>(c.n_avalanche), c.p_a,
              c.q_bins >= 2 ? c.q : missing, c.q_bins >= 2 ? c.r : missing, static_cast<std::int64_t>(c.q_bins),
              has_normal ? nf.mean : missing, has_normal ? nf.sd : missing, has_normal ? nf.ad_statistic : missing, has_normal ? nf.p_value : missing,
              static_cast<std::int64_t>(has_normal ? nf.n : 0)});
  }
  if (table.rows() == 0) throw stats::InputError("no run gives conditional probabilities: nothing to draw");
  out.add(fmt::format("fig{}_conditional.csv", o.figure), table);
  out.add(fmt::format("fig{}_fits.csv", o.figure), fits);
}

}  // namespace

int main(int argc, char** argv) {
  auto o = std::make_shared<Options>();
  Program p;
  p.name = "fig10_conditional";
  p.description =
      "Figs. 10 and 11: P(A|x), P(x|A) for x = stiffness (10) or F_s/F_n (11) on a strain grid, q and normal fits";
  p.options = [o](CLI::App& app) {
    app.add_option("--figure", o->figure, "10: x = stiffness Δτ/Δγ; 11: x = F_s/F_n")
        ->capture_default_str()
        ->check(CLI::IsMember({10, 11}));
    app.add_option("--dgamma", o->dgamma, "Strain per interval (dt = dgamma / shear rate)")
        ->capture_default_str()
        ->check(CLI::PositiveNumber);
    app.add_option("--bins", o->bins, "Bins of x")->capture_default_str()->check(CLI::Range(std::size_t{1}, std::size_t{100'000}));
    app.add_option("--binning", o->binning,
                   "Bin layout: equal width (the paper's), equal width in log10 x (x > 0 only), quantiles; auto: log "
                   "for Fig. 10, linear for Fig. 11")
        ->capture_default_str()
        ->check(CLI::IsMember({"auto", "linear", "log", "quantile"}));
    app.add_option("--strain-window", o->window, "Use only the time-series rows with LO <= strain <= HI")
        ->delimiter(',')
        ->expected(2);
  };
  p.body = [o](std::span<const Run> runs, Outputs& out) { body(*o, runs, out); };
  return figure_main(p, argc, argv);
}
