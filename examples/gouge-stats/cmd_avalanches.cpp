// gouge-stats avalanches: batch avalanche detection on a time-series CSV (e.g. gouge-shear's
// timeseries.csv), with optional threshold/gap sweep and event table.
#include "command.hpp"

#include <gouge/stats/avalanche.hpp>
#include <gouge/stats/powerlaw.hpp>
#include <gouge/stats/table.hpp>

#include <fmt/format.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <stdexcept>

namespace gouge::stats::cli {
namespace {

struct AvalancheArgs {
  std::string file, column = "kinetic_energy", time_column = "time", strain_column = "strain", events;
  std::vector<std::string> extra;
  std::optional<double> threshold;
  double min_gap = 0.0, shear_rate = 1.0;
  std::vector<double> sweep_thresholds, sweep_gaps;
};

nlohmann::json fit_json(const PowerLawFit& f) {
  return {{"alpha", f.alpha}, {"xmin", f.xmin}, {"n_tail", f.n_tail}, {"ks_distance", f.ks_distance}, {"sigma", f.sigma}};
}

/// Writes the events as CSV through a temporary file renamed into place.
void write_events(const std::string& path, const std::vector<Avalanche>& events, const std::vector<std::string>& extra) {
  const std::string temp = path + ".tmp";
  {
    std::ofstream out(temp);
    if (!out) throw InputError(fmt::format("{}: cannot open for writing", temp));
    out << "start_time,end_time,start_strain,end_strain,duration,released_energy,size,peak_kinetic_energy,n_samples,n_runs,truncated";
    for (const auto& e : extra) out << ',' << e << "_before," << e << "_drop";
    out << '\n';
    for (const auto& ev : events) {
      out << fmt::format("{},{},{},{},{},{},{},{},{},{},{}", ev.start_time, ev.end_time, ev.start_strain, ev.end_strain,
                         ev.duration, ev.released_energy, ev.size, ev.peak, ev.n_samples, ev.n_runs, ev.truncated ? 1 : 0);
      for (std::size_t c = 0; c < extra.size(); ++c) out << fmt::format(",{},{}", ev.extra_before[c], ev.extra_drop[c]);
      out << '\n';
    }
    if (!out.flush()) throw InputError(fmt::format("{}: write failed", temp));
  }
  std::filesystem::rename(temp, path);
}

void run(const AvalancheArgs& a, const Output& out) {
  const Table table = read_table(a.file);
  if (a.extra.size() > max_extra_channels)
    throw InputError(fmt::format("at most {} --extra columns, got {}", max_extra_channels, a.extra.size()));
  const auto& k = table.column(a.column);
  const auto& time = table.column(a.time_column);
  const std::vector<double>* strain = nullptr;
  for (std::size_t i = 0; i < table.names.size(); ++i)
    if (table.names[i] == a.strain_column) strain = &table.column(a.strain_column);
  std::vector<const std::vector<double>*> extra;
  for (const auto& name : a.extra) extra.push_back(&table.column(name));
  std::vector<AvalancheSample> series(k.size());
  for (std::size_t j = 0; j < k.size(); ++j) {
    if (j > 0 && !(time[j] > time[j - 1]))
      throw InputError(fmt::format("{}:{}: column '{}' must increase, found {} after {}", table.source, table.lines[j],
                                   a.time_column, time[j], time[j - 1]));
    series[j].time = time[j];
    series[j].strain = strain ? (*strain)[j] : 0.0;
    series[j].k = k[j];
    for (std::size_t c = 0; c < extra.size(); ++c) series[j].extra[c] = (*extra[c])[j];
  }
  nlohmann::json j;
  if (!a.sweep_thresholds.empty()) {
    const std::vector<double> gaps = a.sweep_gaps.empty() ? std::vector<double>{a.min_gap} : a.sweep_gaps;
    nlohmann::json rows = nlohmann::json::array();
    for (const auto& p : sweep_thresholds(series, a.sweep_thresholds, gaps, a.shear_rate)) {
      nlohmann::json row = {{"threshold", p.threshold}, {"min_gap", p.min_gap}, {"n_events", p.n_events}};
      if (p.fitted) {
        row["energy"] = fit_json(p.energy);
        row["duration"] = fit_json(p.duration);
      }
      rows.push_back(row);
    }
    j["sweep"] = rows;
  }
  if (a.threshold) {
    const auto events = detect_avalanches(series, {*a.threshold, a.min_gap, a.shear_rate});
    std::vector<double> energy;
    std::size_t truncated = 0;
    double total = 0.0;
    for (const auto& ev : events) {
      truncated += ev.truncated ? 1U : 0U;
      if (!ev.truncated && ev.released_energy > 0.0) energy.push_back(ev.released_energy);
      total += ev.released_energy;
    }
    j["threshold"] = *a.threshold;
    j["min_gap"] = a.min_gap;
    j["n_events"] = events.size();
    j["n_truncated"] = truncated;
    j["total_released_energy"] = total;
    if (energy.size() >= 10) {
      try {
        j["energy_powerlaw"] = fit_json(fit_power_law(energy));
      } catch (const std::invalid_argument&) {
        // no tail to fit (e.g. all energies equal): leave the key out
      }
    }
    if (!a.events.empty()) write_events(a.events, events, a.extra);
  }
  if (!a.threshold && a.sweep_thresholds.empty()) throw InputError("give --threshold K0 and/or --sweep K0,K0,...");
  out.print(j);
}

[[maybe_unused]] const bool registered = register_command({
    "avalanches",
    "Detect avalanches (runs of K above a threshold, merged across short gaps) in a time series",
    [](CLI::App& sub) {
      auto a = std::make_shared<AvalancheArgs>();
      sub.add_option("FILE", a->file, "Time-series CSV with a header")->required();
      sub.add_option("--column", a->column, "Signal column K")->capture_default_str();
      sub.add_option("--time-column", a->time_column, "Time column")->capture_default_str();
      sub.add_option("--strain-column", a->strain_column, "Strain column (optional in the file)")->capture_default_str();
      sub.add_option("--extra", a->extra, "Pass-through column: value before each event and its drop (repeatable, up to 4)");
      sub.add_option("--threshold", a->threshold, "Threshold K0");
      sub.add_option("--min-gap", a->min_gap, "Merge runs separated by a quiet time shorter than this")->check(CLI::NonNegativeNumber);
      sub.add_option("--shear-rate", a->shear_rate, "Shear rate in E_r = sum K shear_rate dt")->capture_default_str();
      sub.add_option("--sweep", a->sweep_thresholds, "Thresholds to sweep (comma separated)")->delimiter(',');
      sub.add_option("--sweep-gaps", a->sweep_gaps, "Minimum gaps to sweep (comma separated)")->delimiter(',');
      sub.add_option("--events", a->events, "Write the events of --threshold to this CSV file");
      auto out = add_output_options(sub);
      sub.callback([a, out] { run(*a, *out); });
    },
});

}  // namespace
}  // namespace gouge::stats::cli
