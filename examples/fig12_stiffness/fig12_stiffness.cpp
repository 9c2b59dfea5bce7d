// Fig. 12 of Peña et al.: (a) the fraction of sliding contacts n_s before each avalanche and (b) its
// released energy E_r against the stiffness at failure Δτ/Δγ, the stiffness over a strain window
// --dgamma (0.0016) before the event start. The stiffness comes from the `stiffness` column of
// events.csv when it has one, else from timeseries.csv: (τ(t_s) − τ(t_s − Δγ/γ̇)) / (γ(t_s) −
// γ(t_s − Δγ/γ̇)), τ = shear_stress (or F_s / L_x), interpolated in time. Writes
//   fig12_events.csv  one row per event with a stiffness
//   fig12_fits.csv    one row per run: Pearson and Spearman correlations
#include "figure.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <numeric>

using namespace gouge;
using namespace gouge::figures;

namespace {

struct Options {
  double dgamma = 0.0016;
  bool only_steady = false;
};

double pearson(const std::vector<double>& x, const std::vector<double>& y) {
  const auto n = static_cast<double>(x.size());
  if (x.size() < 3) return missing;
  const double mx = std::accumulate(x.begin(), x.end(), 0.0) / n, my = std::accumulate(y.begin(), y.end(), 0.0) / n;
  double sxy = 0, sxx = 0, syy = 0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    sxy += (x[i] - mx) * (y[i] - my);
    sxx += (x[i] - mx) * (x[i] - mx);
    syy += (y[i] - my) * (y[i] - my);
  }
  return sxx > 0 && syy > 0 ? sxy / std::sqrt(sxx * syy) : missing;
}

/// Mid-ranks (ties share the mean rank).
std::vector<double> ranks(const std::vector<double>& v) {
  std::vector<std::size_t> order(v.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return v[a] < v[b]; });
  std::vector<double> r(v.size());
  for (std::size_t i = 0; i < order.size();) {
    std::size_t j = i;
    while (j + 1 < order.size() && v[order[j + 1]] == v[order[i]]) ++j;
    for (std::size_t k = i; k <= j; ++k) r[order[k]] = 0.5 * static_cast<double>(i + j);
    i = j + 1;
  }
  return r;
}

double spearman(const std::vector<double>& x, const std::vector<double>& y) { return pearson(ranks(x), ranks(y)); }

void body(const Options& o, std::span<const Run> runs, Outputs& out) {
  CsvTable table({{"run", "-"}, {"label", ""}, {"event", "-"}, {"start_time", "s"}, {"start_strain", "-"},
                  {"stiffness", "N/m^2"}, {"sliding_fraction_before", "-"}, {"released_energy", "J/m"}});
  CsvTable fits({{"run", "-"}, {"label", ""}, {"configuration", ""}, {"directory", ""}, {"stiffness_source", ""},
                 {"n_events", "-"}, {"n_used", "-"}, {"pearson_sliding", "-"}, {"spearman_sliding", "-"},
                 {"pearson_log_energy", "-"}, {"spearman_log_energy", "-"}});
  for (const Run& run : runs) {
    const stats::Table& ev = run.reader.events();
    const auto& start_time = column(ev, "start_time");
    const auto& start_strain = column(ev, "start_strain");
    const auto& ns = column(ev, "sliding_fraction_before");
    const auto& energy = column(ev, "released_energy");
    const std::vector<std::size_t> rows = selected_events(run, o.only_steady);
    std::vector<double> k(ev.rows(), missing);
    std::string source;
    if (experiment::has_column(ev, "stiffness")) {
      k = column(ev, "stiffness");
      source = "events.csv";
    } else {
      const stats::Table& ts = run.reader.timeseries();
      const auto& time = column(ts, "time");
      const auto& strain = column(ts, "strain");
      std::vector<double> tau;
      if (experiment::has_column(ts, "shear_stress")) {
        tau = column(ts, "shear_stress");
        source = "timeseries.csv shear_stress";
      } else {
        tau = column(ts, "shear_force");
        for (double& t : tau) t /= run.reader.info().width();
        source = "timeseries.csv shear_force / L_x";
      }
      for (const std::size_t r : rows)
        k[r] = experiment::stiffness_before(time, strain, tau, start_time[r], o.dgamma, run.reader.info().shear_rate);
    }
    const auto index = static_cast<std::int64_t>(run.index);
    std::vector<double> kx, nsy, ly;
    std::size_t skipped = 0;
    for (const std::size_t r : rows) {
      if (!std::isfinite(k[r])) {
        ++skipped;
        continue;
      }
      table.add({index, run.label, static_cast<std::int64_t>(r), start_time[r], start_strain[r], k[r], ns[r], energy[r]});
      kx.push_back(k[r]);
      nsy.push_back(ns[r]);
      ly.push_back(energy[r] > 0 ? std::log10(energy[r]) : missing);
    }
    if (skipped > 0)
      warn(fmt::format("{}: {} events without a stiffness (their window of strain {} starts before the first "
                       "sample) left out",
                       ev.source, skipped, o.dgamma));
    std::vector<double> kl, lyl;  // the log-energy correlation over the events with E_r > 0
    for (std::size_t i = 0; i < ly.size(); ++i)
      if (std::isfinite(ly[i])) {
        kl.push_back(kx[i]);
        lyl.push_back(ly[i]);
      }
    fits.add({index, run.label, run.configuration, run.reader.paths().dir.string(), source,
              static_cast<std::int64_t>(rows.size()), static_cast<std::int64_t>(kx.size()), pearson(kx, nsy),
              spearman(kx, nsy), pearson(kl, lyl), spearman(kl, lyl)});
  }
  out.add("fig12_events.csv", table);
  out.add("fig12_fits.csv", fits);
}

}  // namespace

int main(int argc, char** argv) {
  auto o = std::make_shared<Options>();
  Program p;
  p.name = "fig12_stiffness";
  p.description = "Fig. 12: n_s and E_r of each avalanche against the stiffness at failure";
  p.options = [o](CLI::App& app) {
    app.add_option("--dgamma", o->dgamma, "Strain window before the event start of the stiffness (when events.csv "
                                          "has no 'stiffness' column)")
        ->capture_default_str()
        ->check(CLI::PositiveNumber);
    app.add_flag("--only-steady", o->only_steady, "Only the events whose 'steady' column is 1 (when it exists)");
  };
  p.body = [o](std::span<const Run> runs, Outputs& out) { body(*o, runs, out); };
  return figure_main(p, argc, argv);
}
