// gouge-stats avalanches: batch avalanche detection on a time-series CSV (e.g. gouge-shear's
// timeseries.csv), with optional threshold/gap sweep and event table.
#include "command.hpp"

#include <gouge/experiment/columns.hpp>
#include <gouge/stats/avalanche.hpp>
#include <gouge/stats/powerlaw.hpp>
#include <gouge/stats/running.hpp>
#include <gouge/stats/table.hpp>

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <limits>
#include <optional>
#include <stdexcept>


namespace gouge::stats::cli {
namespace {

struct AvalancheArgs {
  std::string file, column = "kinetic_energy", time_column = "time", strain_column = "strain", k0_column = "k0", events;
  std::vector<std::string> extra;
  std::optional<double> threshold, threshold_factor, start_strain, baseline_window;
  double min_gap = 0.0, shear_rate = 1.0, baseline_quantile = 0.5, stiffness_window = 0.0016, transient_strain = 0.2;
  std::vector<double> sweep_thresholds, sweep_gaps;
};

nlohmann::json fit_json(const PowerLawFit& f) {
  return {{"alpha", f.alpha}, {"xmin", f.xmin}, {"n_tail", f.n_tail}, {"ks_distance", f.ks_distance}, {"sigma", f.sigma}};
}

using experiment::Channel;

/// The time-series columns of the standard channels (gouge-shear's names); the stiffness channel
/// is computed from shear_stress and strain, as gouge-shear does.
constexpr std::array<const char*, 5> standard_channels = {"shear_stress", "stored_energy", "sliding_fraction", "",
                                                           "friction_ratio"};

/// The channel an events.csv column is made from, if any (its cells are empty when the time
/// series lacks that channel).
std::optional<std::size_t> channel_of(std::string_view column) {
  if (column.starts_with("stress_drop") || column == "shear_stress_before") return experiment::channel_stress;
  if (column.starts_with("stored_energy")) return experiment::channel_stored;
  if (column.starts_with("sliding_fraction")) return experiment::channel_sliding;
  if (column == "stiffness") return experiment::channel_stiffness;
  if (column.starts_with("friction_ratio")) return experiment::channel_friction;
  return std::nullopt;
}

/// Writes the events with gouge-shear's events.csv columns (experiment/columns.hpp: the same
/// table), then `truncated` and the --extra columns (write_file_atomically: no half-written file).
void write_events(const std::string& path, const std::vector<Avalanche>& events, const std::vector<Avalanche>& user,
                  const std::array<bool, max_extra_channels>& have, const std::vector<std::string>& extra,
                  double transient_strain) {
  const auto& columns = experiment::event_columns;
  write_file_atomically(path, "--events", [&](std::ostream& out) {
    for (std::size_t c = 0; c < columns.size(); ++c) out << (c ? "," : "") << columns[c].name;
    out << ",truncated";
    for (const auto& e : extra) out << ',' << e << "_before," << e << "_drop";
    out << '\n';
    for (std::size_t i = 0; i < events.size(); ++i) {
      const auto values = experiment::row(columns, experiment::EventRecord{events[i], transient_strain});
      for (std::size_t c = 0; c < columns.size(); ++c) {
        const auto ch = channel_of(columns[c].name);
        out << (c ? "," : "") << (ch && !have[*ch] ? std::string() : fmt::format("{}", values[c]));
      }
      out << ',' << (events[i].truncated ? 1 : 0);
      for (std::size_t c = 0; c < extra.size(); ++c)
        out << fmt::format(",{},{}", user[i].extra_before[c], user[i].extra_drop[c]);
      out << '\n';
    }
  });
}

bool has_column(const Table& t, const std::string& name) {
  return std::ranges::find(t.names, name) != t.names.end();
}

void run(const AvalancheArgs& a, const Output& out) {
  const Table table = read_table(a.file);
  if (a.extra.size() > max_extra_channels)
    throw InputError(fmt::format("at most {} --extra columns, got {}", max_extra_channels, a.extra.size()));
  if (!a.threshold && !a.threshold_factor && a.sweep_thresholds.empty())
    throw InputError("give --threshold K0, --threshold-factor F and/or --sweep K0,K0,...");
  const auto& k = table.column(a.column);
  const auto& time = table.column(a.time_column);
  const std::vector<double>* strain = has_column(table, a.strain_column) ? &table.column(a.strain_column) : nullptr;
  if (a.start_strain && strain == nullptr)
    throw InputError(fmt::format("{}: --start-strain needs the strain column '{}'", table.source, a.strain_column));
  std::array<const std::vector<double>*, max_extra_channels> standard{};
  std::array<bool, max_extra_channels> have_standard{};
  for (std::size_t c = 0; c < standard_channels.size(); ++c)
    if (*standard_channels[c] != '\0' && has_column(table, standard_channels[c])) {
      standard[c] = &table.column(standard_channels[c]);
      have_standard[c] = true;
    }
  have_standard[experiment::channel_stiffness] = have_standard[experiment::channel_stress] && strain != nullptr;
  std::vector<const std::vector<double>*> extra;
  for (const auto& name : a.extra) extra.push_back(&table.column(name));

  // Threshold: absolute, or a factor of K0 as gouge-shear does (events.threshold_factor × K0).
  double threshold = a.threshold.value_or(0.0);
  std::optional<double> start_strain = a.start_strain;
  double k0 = std::numeric_limits<double>::quiet_NaN();
  const bool baseline = a.baseline_window.has_value();
  if (baseline && !a.threshold_factor)
    throw InputError("--baseline-window needs --threshold-factor F (the threshold is F times the running baseline)");
  if (a.threshold_factor && !baseline) {
    const auto& k0s = table.column(a.k0_column);
    k0 = k0s.back();
    if (!(k0 > 0.0))
      throw InputError(fmt::format("{}:{}: --threshold-factor needs a positive K0 in column '{}', found {}",
                                   table.source, table.lines.back(), a.k0_column, k0));
    threshold = *a.threshold_factor * k0;
    // gouge-shear fixes K0 at the end of its transient and detects from that row on; the k0
    // column holds the running estimate before. Start at the first row of the final constant stretch.
    if (!start_strain && strain != nullptr) {
      std::size_t first = k0s.size() - 1;
      while (first > 0 && k0s[first - 1] == k0) --first;
      start_strain = (*strain)[first];
    }
  }
  std::vector<AvalancheSample> series, user_series;
  series.reserve(k.size());
  TrailingSlope stiffness(a.stiffness_window);
  for (std::size_t j = 0; j < k.size(); ++j) {
    if (j > 0 && !(time[j] > time[j - 1]))
      throw InputError(fmt::format("{}:{}: column '{}' must increase, found {} after {}", table.source, table.lines[j],
                                   a.time_column, time[j], time[j - 1]));
    if (start_strain && (*strain)[j] < *start_strain) continue;
    AvalancheSample s;
    s.time = time[j];
    s.strain = strain ? (*strain)[j] : 0.0;
    s.k = k[j];
    for (std::size_t c = 0; c < standard.size(); ++c) s.extra[c] = standard[c] ? (*standard[c])[j] : 0.0;
    if (have_standard[experiment::channel_stiffness]) {
      stiffness.push(s.strain, s.extra[experiment::channel_stress]);
      s.extra[experiment::channel_stiffness] = stiffness.slope();
    }
    series.push_back(s);
    if (!extra.empty()) {
      for (std::size_t c = 0; c < extra.size(); ++c) s.extra[c] = (*extra[c])[j];
      user_series.push_back(s);
    }
  }
  if (series.empty())
    throw InputError(fmt::format("{}: no samples at strain >= {}", table.source, start_strain.value_or(0.0)));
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
  if (a.threshold || a.threshold_factor) {
    AvalancheOptions options{.threshold = threshold, .min_gap = a.min_gap, .shear_rate = a.shear_rate};
    if (a.threshold_factor) options.threshold_factor = *a.threshold_factor;
    if (baseline) {
      options.baseline_window = *a.baseline_window;
      options.baseline_quantile = a.baseline_quantile;
    }
    const auto events = detect_avalanches(series, options);
    std::vector<double> energy;
    std::size_t truncated = 0;
    double total = 0.0;
    for (const auto& ev : events) {
      truncated += ev.truncated ? 1U : 0U;
      if (!ev.truncated && ev.released_energy > 0.0) energy.push_back(ev.released_energy);
      total += ev.released_energy;
    }
    if (baseline) {
      j["baseline_window"] = *a.baseline_window;
      j["baseline_quantile"] = a.baseline_quantile;
      j["threshold_factor"] = *a.threshold_factor;
    } else {
      j["threshold"] = threshold;
      if (a.threshold_factor) {
        j["threshold_factor"] = *a.threshold_factor;
        j["k0"] = k0;
      }
    }
    if (start_strain) j["start_strain"] = *start_strain;
    j["n_samples"] = series.size();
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
    if (!a.events.empty()) {
      const auto user = extra.empty() ? std::vector<Avalanche>{} : detect_avalanches(user_series, options);
      write_events(a.events, events, user, have_standard, a.extra, a.transient_strain);
    }
  }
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
      sub.add_option("--extra", a->extra, "Pass-through column: value before each event and its drop (repeatable, up to 6)");
      auto* absolute = sub.add_option("--threshold", a->threshold, "Absolute threshold on K (a sample is active when K > it)")
                           ->check(finite_number());
      sub.add_option("--threshold-factor", a->threshold_factor,
                     "Threshold as a factor of K0 from the k0 column (its last value), as gouge-shear's "
                     "events.threshold_factor; detection starts where k0 takes that value")
          ->check(finite_positive())
          ->excludes(absolute);
      sub.add_option("--k0-column", a->k0_column, "K0 column for --threshold-factor")->capture_default_str();
      sub.add_option("--baseline-window", a->baseline_window,
                     "With --threshold-factor F: the threshold is F times the running baseline K0(t), the given quantile "
                     "of K over this trailing time window (s), as gouge-shear's events.k0_method = \"baseline\"")
          ->check(finite_positive());
      sub.add_option("--baseline-quantile", a->baseline_quantile, "Quantile of the running baseline, in (0, 1)")
          ->capture_default_str()
          ->check(CLI::Range(0.0, 1.0))
          ->check(finite_positive());
      sub.add_option("--stiffness-window", a->stiffness_window,
                     "Strain interval of the stiffness dtau/dgamma before each event (events.stiffness_window)")
          ->capture_default_str()
          ->check(finite_positive());
      sub.add_option("--transient-strain", a->transient_strain,
                     "Events starting below this strain get steady = 0 (events.transient_strain)")
          ->capture_default_str()
          ->check(finite_non_negative());
      sub.add_option("--start-strain", a->start_strain, "Ignore samples at strain below this")->check(finite_number());
      sub.add_option("--min-gap", a->min_gap, "Merge runs separated by a quiet time shorter than this")->check(finite_non_negative());
      sub.add_option("--shear-rate", a->shear_rate, "Shear rate in E_r = sum K shear_rate dt")
          ->capture_default_str()
          ->check(finite_positive());
      sub.add_option("--sweep", a->sweep_thresholds, "Thresholds to sweep (comma separated)")
          ->delimiter(',')
          ->check(finite_number());
      sub.add_option("--sweep-gaps", a->sweep_gaps, "Minimum gaps to sweep (comma separated)")
          ->delimiter(',')
          ->check(finite_non_negative());
      sub.add_option("--events", a->events, "Write the events of --threshold or --threshold-factor to this CSV file "
                                            "(gouge-shear's events.csv columns)");
      auto out = add_output_options(sub);
      sub.callback([a, out] { run(*a, *out); });
    },
});

}  // namespace
}  // namespace gouge::stats::cli
