// Fig. 9 of Peña et al.: the fraction of sliding contacts n_s, the stored energy E_s and the kinetic
// energy K against the shear strain γ, with the avalanches marked. Writes
//   fig09_series.csv  one row per row of timeseries.csv (in --strain-window if given)
//   fig09_events.csv  one row per event: its strain interval and released energy
#include "figure.hpp"

#include <fmt/format.h>

#include <memory>

using namespace gouge;
using namespace gouge::figures;

int main(int argc, char** argv) {
  struct Options {
    std::vector<double> window;
  };
  auto o = std::make_shared<Options>();
  Program p;
  p.name = "fig09_time_series";
  p.description = "Fig. 9: n_s, E_s and K against the strain, events marked (CSV for fig09_time_series.py)";
  p.many_runs = false;
  p.options = [o](CLI::App& app) {
    app.add_option("--strain-window", o->window, "Only the rows with LO <= strain <= HI")->delimiter(',')->expected(2);
  };
  p.body = [o](std::span<const Run> runs, Outputs& out) {
    const Run& run = runs.front();
    const stats::Table& ts = run.reader.timeseries();
    const auto& time = column(ts, "time");
    const auto& strain = column(ts, "strain");
    const auto& ns = column(ts, "sliding_fraction");
    const auto& es = column(ts, "stored_energy");
    const auto& k = column(ts, "kinetic_energy");
    const auto& k0 = column(ts, "k0");
    if (o->window.size() == 2 && !(o->window[0] < o->window[1]))
      throw stats::InputError(fmt::format("--strain-window {},{}: LO must be below HI", o->window[0], o->window[1]));
    const auto inside = [&](double g) { return o->window.size() != 2 || (g >= o->window[0] && g <= o->window[1]); };
    CsvTable series({{"time", "s"}, {"strain", "-"}, {"sliding_fraction", "-"}, {"stored_energy", "J/m"},
                     {"kinetic_energy", "J/m"}, {"k0", "J/m"}});
    for (std::size_t i = 0; i < ts.rows(); ++i)
      if (inside(strain[i])) series.add({time[i], strain[i], ns[i], es[i], k[i], k0[i]});
    if (series.rows() == 0) throw stats::InputError(fmt::format("{}: no rows in --strain-window", ts.source));

    const stats::Table& ev = run.reader.events();
    const auto& start = column(ev, "start_strain");
    const auto& end_time = column(ev, "end_time");
    const auto& energy = column(ev, "released_energy");
    CsvTable events({{"event", "-"}, {"start_strain", "-"}, {"end_strain", "-"}, {"released_energy", "J/m"}});
    for (std::size_t e = 0; e < ev.rows(); ++e) {
      // end_strain is not among the stable columns of events.csv: interpolated from the time series.
      const double end = experiment::interpolate(time, strain, end_time[e]);
      if (inside(start[e])) events.add({static_cast<std::int64_t>(e), start[e], end, energy[e]});
    }
    out.add("fig09_series.csv", series);
    out.add("fig09_events.csv", events);
  };
  return figure_main(p, argc, argv);
}
