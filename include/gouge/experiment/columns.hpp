#pragma once
/// @file
/// The output columns of an experiment, each in one row of a table: its name (the CSV header),
/// its unit, what it holds and the accessor that reads its value. Nothing couples a value to its
/// column by position; adding a column is adding a row.
///
/// Units are those the code computes with, per unit thickness in 2D: forces N/m, energies J/m,
/// stresses N/m² (force per unit thickness per unit wall length), masses kg (areal density
/// kg/m² times area). timeseries.csv and events.csv carry them on their second line.

#include <gouge/io/csv.hpp>
#include <gouge/sim/observables.hpp>
#include <gouge/stats/avalanche.hpp>

#include <array>
#include <cstddef>
#include <span>
#include <string_view>
#include <vector>

namespace gouge::experiment {

/// One column of a table whose rows are made from a `Record`.
template <class Record>
struct Column {
  std::string_view name;     ///< header name, no comma
  std::string_view unit;     ///< SI unit, "-" when dimensionless
  std::string_view meaning;  ///< one line (docs/io.md, --help)
  double (*value)(const Record&) noexcept;  ///< the value of this column for a record
};

/// What one row of timeseries.csv is made from: the observables of a step and the detector's levels.
struct TimeseriesRecord {
  const Observables& o;  ///< the global observables (sim/observables.hpp)
  double k0;             ///< K0 (J/m) in force (the running baseline, or the profile's K0)
  double threshold;      ///< the detector's threshold (J/m); 0 before detection starts
  double kinetic_max;    ///< largest K over the steps since the previous row (J/m)
};

/// What one row of events.csv is made from.
struct EventRecord {
  const stats::Avalanche& a;  ///< the detected event
  double transient_strain;    ///< events.transient_strain
};

/// Channels carried through the avalanche detector (stats::AvalancheSample::extra).
enum Channel : std::size_t {
  channel_stress = 0,     ///< shear stress τ
  channel_stored = 1,     ///< stored energy E_s
  channel_sliding = 2,    ///< sliding fraction n_s
  channel_stiffness = 3,  ///< Δτ/Δγ over events.stiffness_window
  channel_friction = 4,   ///< F_s/F_n
};

/// The columns of timeseries.csv (the names DESIGN.md §2 promises first).
inline constexpr std::array<Column<TimeseriesRecord>, 24> timeseries_columns{{
    {"time", "s", "simulated time t", [](const TimeseriesRecord& r) noexcept { return r.o.time; }},
    {"strain", "-", "shear strain gamma = D_x / h", [](const TimeseriesRecord& r) noexcept { return r.o.strain; }},
    {"kinetic_energy", "J/m", "kinetic energy K of the bulk particles (translation + rotation)",
     [](const TimeseriesRecord& r) noexcept { return r.o.kinetic; }},
    {"k0", "J/m", "reference level K0 of the avalanche threshold (running estimate during the transient)",
     [](const TimeseriesRecord& r) noexcept { return r.k0; }},
    {"shear_force", "N/m", "F_s: mean over the two walls of the horizontal force of the bulk on the wall",
     [](const TimeseriesRecord& r) noexcept { return r.o.shear_force; }},
    {"normal_force", "N/m", "F_n: mean over the two walls of the vertical force of the bulk on the wall",
     [](const TimeseriesRecord& r) noexcept { return r.o.normal_force; }},
    {"stored_energy", "J/m", "E_s: elastic energy of the contacts, as the law states it",
     [](const TimeseriesRecord& r) noexcept { return r.o.stored_energy; }},
    {"sliding_fraction", "-", "n_s: fraction of contacts at the Coulomb limit",
     [](const TimeseriesRecord& r) noexcept { return r.o.sliding_fraction; }},
    {"step", "-", "step number", [](const TimeseriesRecord& r) noexcept { return static_cast<double>(r.o.step); }},
    {"rotational_energy", "J/m", "rotational part of K",
     [](const TimeseriesRecord& r) noexcept { return r.o.kinetic_rotational; }},
    {"shear_force_bottom", "N/m", "F_s on the bottom wall",
     [](const TimeseriesRecord& r) noexcept { return r.o.shear_force_bottom; }},
    {"shear_force_top", "N/m", "F_s on the top wall",
     [](const TimeseriesRecord& r) noexcept { return r.o.shear_force_top; }},
    {"normal_force_bottom", "N/m", "F_n on the bottom wall",
     [](const TimeseriesRecord& r) noexcept { return r.o.normal_force_bottom; }},
    {"normal_force_top", "N/m", "F_n on the top wall",
     [](const TimeseriesRecord& r) noexcept { return r.o.normal_force_top; }},
    {"friction_ratio", "-", "F_s / F_n", [](const TimeseriesRecord& r) noexcept { return r.o.friction_ratio; }},
    {"shear_stress", "N/m^2", "tau = F_s / L_x", [](const TimeseriesRecord& r) noexcept { return r.o.shear_stress; }},
    {"normal_stress", "N/m^2", "sigma = F_n / L_x",
     [](const TimeseriesRecord& r) noexcept { return r.o.normal_stress; }},
    {"coordination", "-", "contacts per bulk particle (wall contacts count once)",
     [](const TimeseriesRecord& r) noexcept { return r.o.coordination; }},
    {"contacts", "-", "number of contacts",
     [](const TimeseriesRecord& r) noexcept { return static_cast<double>(r.o.contacts); }},
    {"k0_affine", "J/m", "K0 of the affine velocity profile between the walls",
     [](const TimeseriesRecord& r) noexcept { return r.o.k0_affine; }},
    {"k0_profile", "J/m", "K0 of the measured mean velocity profile (running estimate during the transient)",
     [](const TimeseriesRecord& r) noexcept { return r.o.k0_profile; }},
    {"translational_energy", "J/m", "translational part of K",
     [](const TimeseriesRecord& r) noexcept { return r.o.kinetic_translational; }},
    {"threshold", "J/m", "avalanche threshold threshold_factor * K0 (0 before detection starts)",
     [](const TimeseriesRecord& r) noexcept { return r.threshold; }},
    {"kinetic_energy_max", "J/m", "largest K over the steps since the previous row (the detector sees every step)",
     [](const TimeseriesRecord& r) noexcept { return r.kinetic_max; }},
}};

/// The columns of events.csv, one row per avalanche (the names DESIGN.md §2 promises first).
/// "Before" values are those of the step before the start; drops are before minus at the end.
inline constexpr std::array<Column<EventRecord>, 22> event_columns{{
    {"start_time", "s", "time when K rose above the threshold",
     [](const EventRecord& r) noexcept { return r.a.start_time; }},
    {"end_time", "s", "time when K fell back below it (after merging short gaps)",
     [](const EventRecord& r) noexcept { return r.a.end_time; }},
    {"start_strain", "-", "strain at start_time", [](const EventRecord& r) noexcept { return r.a.start_strain; }},
    {"duration", "s", "end_time - start_time", [](const EventRecord& r) noexcept { return r.a.duration; }},
    {"released_energy", "J/m", "E_r = sum of K shear_rate dt over the steps of the event",
     [](const EventRecord& r) noexcept { return r.a.released_energy; }},
    {"peak_kinetic_energy", "J/m", "largest K during the event",
     [](const EventRecord& r) noexcept { return r.a.peak; }},
    {"end_strain", "-", "strain at end_time", [](const EventRecord& r) noexcept { return r.a.end_strain; }},
    {"stress_drop", "N/m^2", "shear stress before the start minus at the end",
     [](const EventRecord& r) noexcept { return r.a.extra_drop[channel_stress]; }},
    {"stored_energy_drop", "J/m", "E_s before the start minus at the end",
     [](const EventRecord& r) noexcept { return r.a.extra_drop[channel_stored]; }},
    {"sliding_fraction_before", "-", "n_s before the start",
     [](const EventRecord& r) noexcept { return r.a.extra_before[channel_sliding]; }},
    {"samples", "-", "number of steps in the event",
     [](const EventRecord& r) noexcept { return static_cast<double>(r.a.n_samples); }},
    {"size", "J s/m", "integral of (K - threshold)+ over the event", [](const EventRecord& r) noexcept { return r.a.size; }},
    {"runs", "-", "runs above the threshold merged into the event",
     [](const EventRecord& r) noexcept { return static_cast<double>(r.a.n_runs); }},
    {"k0", "J/m", "K0 at the start (the running baseline, or the fixed K0)",
     [](const EventRecord& r) noexcept { return r.a.k0; }},
    {"threshold", "J/m", "threshold at the start", [](const EventRecord& r) noexcept { return r.a.threshold; }},
    {"stiffness", "N/m^2", "dtau/dgamma over events.stiffness_window of strain before the start",
     [](const EventRecord& r) noexcept { return r.a.extra_before[channel_stiffness]; }},
    {"shear_stress_before", "N/m^2", "shear stress before the start",
     [](const EventRecord& r) noexcept { return r.a.extra_before[channel_stress]; }},
    {"friction_ratio_before", "-", "F_s/F_n before the start",
     [](const EventRecord& r) noexcept { return r.a.extra_before[channel_friction]; }},
    {"friction_ratio_drop", "-", "F_s/F_n before the start minus at the end",
     [](const EventRecord& r) noexcept { return r.a.extra_drop[channel_friction]; }},
    {"stored_energy_before", "J/m", "E_s before the start",
     [](const EventRecord& r) noexcept { return r.a.extra_before[channel_stored]; }},
    {"sliding_fraction_drop", "-", "n_s before the start minus at the end",
     [](const EventRecord& r) noexcept { return r.a.extra_drop[channel_sliding]; }},
    {"steady", "-", "1 when the event starts at or after events.transient_strain (past the loading transient)",
     [](const EventRecord& r) noexcept { return r.a.start_strain >= r.transient_strain ? 1.0 : 0.0; }},
}};

/// A table's columns as io::CsvWriter takes them.
template <class Record, std::size_t N>
[[nodiscard]] std::vector<io::Column> csv_columns(const std::array<Column<Record>, N>& table) {
  std::vector<io::Column> out;
  for (const auto& c : table) out.push_back({std::string(c.name), std::string(c.unit), std::string(c.meaning)});
  return out;
}

/// The values of one row, in column order (no allocation).
template <class Record, std::size_t N>
[[nodiscard]] std::array<double, N> row(const std::array<Column<Record>, N>& table, const Record& r) noexcept {
  std::array<double, N> out{};
  for (std::size_t k = 0; k < N; ++k) out[k] = table[k].value(r);
  return out;
}

}  // namespace gouge::experiment
