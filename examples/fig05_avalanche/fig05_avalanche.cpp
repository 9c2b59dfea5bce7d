// Fig. 5 of Peña et al.: one avalanche. (a) K and (b) F_s/F_n against γ around it, with the
// instant of the snapshot marked; (c) the configuration just before it, each particle coloured by
// its accumulated rotation; (d) the elastic strain of every contact before it. Reads the snapshot
// pair that gouge-shear kept before the event (snapshots/before_event_NNNNNN_*.vtp). Writes
//   fig05_event.csv      the event and the snapshot instant (one row)
//   fig05_series.csv     the time series within ±--window of strain around the event start
//   fig05_particles.csv  one row per particle: id, kind, accumulated rotation, centroid, vertex count
//   fig05_vertices.csv   the polygon vertices, one row each, in order
//   fig05_contacts.csv   one row per contact: the point where the force acts and the strains
#include "figure.hpp"

#include <gouge/io/vtk.hpp>

#include <fmt/format.h>

#include <cmath>
#include <memory>
#include <optional>

using namespace gouge;
using namespace gouge::figures;

namespace {

struct Options {
  std::optional<std::int64_t> event;
  double window = 0.02;
};

/// The snapshot of the chosen event: --event ROW, else the largest event that has one.
experiment::EventSnapshot choose(const Run& run, const Options& o) {
  const std::vector<experiment::EventSnapshot> kept = run.reader.event_snapshots();
  const stats::Table& ev = run.reader.events();
  if (kept.empty())
    throw stats::InputError(fmt::format("{}: no snapshot kept before an event (before_event_NNNNNN_particles.vtp "
                                        "and _contacts.vtp); run gouge-shear with output.snapshots_before_events > 0",
                                        run.reader.paths().snapshots.string()));
  std::string rows;
  for (const auto& k : kept) rows += fmt::format("{}{}", rows.empty() ? "" : ", ", k.event);
  for (const auto& k : kept)
    if (k.event >= ev.rows())
      throw stats::InputError(fmt::format("{}: a snapshot before event row {}, but {} has {} rows",
                                          k.particles.string(), k.event, ev.source, ev.rows()));
  if (o.event) {
    for (const auto& k : kept)
      if (static_cast<std::int64_t>(k.event) == *o.event) return k;
    throw stats::InputError(fmt::format("--event {}: no snapshot kept before that event in {} (kept: rows {})",
                                        *o.event, run.reader.paths().snapshots.string(), rows));
  }
  const auto& energy = column(ev, "released_energy");
  const experiment::EventSnapshot* best = &kept.front();
  for (const auto& k : kept)
    if (energy[k.event] > energy[best->event]) best = &k;
  return *best;
}

/// Area-weighted centroid of a polygon (its vertex mean when degenerate).
Vec2 centroid(const std::vector<Vec2>& p) {
  double a = 0;
  Vec2 c = Vec2::Zero(), mean = Vec2::Zero();
  for (std::size_t i = 0; i < p.size(); ++i) {
    const Vec2& u = p[i];
    const Vec2& v = p[(i + 1) % p.size()];
    const double cross = u.x() * v.y() - v.x() * u.y();
    a += cross;
    c += cross * (u + v);
    mean += u / static_cast<double>(p.size());
  }
  return std::abs(a) > 0 ? Vec2(c / (3 * a)) : mean;
}

void body(const Options& o, std::span<const Run> runs, Outputs& out) {
  const Run& run = runs.front();
  const experiment::EventSnapshot snap = choose(run, o);
  const stats::Table& ev = run.reader.events();
  const stats::Table& ts = run.reader.timeseries();
  const auto& time = column(ts, "time");
  const auto& strain = column(ts, "strain");
  const auto& k = column(ts, "kinetic_energy");
  const auto& k0 = column(ts, "k0");
  const auto& fs = column(ts, "shear_force");
  const auto& fn = column(ts, "normal_force");
  const std::size_t e = snap.event;
  const double start_time = column(ev, "start_time")[e], start_strain = column(ev, "start_strain")[e];
  const double end_time = column(ev, "end_time")[e], energy = column(ev, "released_energy")[e];
  // The snapshot is the state at the last time-series row before the event (events.pvd has its time).
  double t_snap = snap.time;
  if (!std::isfinite(t_snap)) {
    for (std::size_t i = 0; i < ts.rows() && time[i] < start_time; ++i) t_snap = time[i];
    if (!std::isfinite(t_snap)) t_snap = start_time;
  }
  const auto at = [&](const std::vector<double>& y, double t) { return experiment::interpolate(time, y, t); };
  const double threshold = run.reader.info().threshold_factor;

  CsvTable event({{"event", "-"}, {"start_time", "s"}, {"end_time", "s"}, {"start_strain", "-"}, {"end_strain", "-"},
                  {"released_energy", "J/m"}, {"snapshot_time", "s"}, {"snapshot_strain", "-"},
                  {"snapshot_kinetic_energy", "J/m"}, {"snapshot_friction_ratio", "-"}, {"k0", "J/m"},
                  {"threshold_factor", "-"}, {"box_width", "m"}, {"particles_file", ""}, {"contacts_file", ""}});
  const double fn_snap = at(fn, t_snap);
  event.add({static_cast<std::int64_t>(e), start_time, end_time, start_strain, at(strain, end_time), energy, t_snap,
             at(strain, t_snap), at(k, t_snap), fn_snap != 0 ? at(fs, t_snap) / fn_snap : missing, at(k0, t_snap), threshold,
             run.reader.info().width(), snap.particles.string(), snap.contacts.string()});

  CsvTable series({{"time", "s"}, {"strain", "-"}, {"kinetic_energy", "J/m"}, {"k0", "J/m"}, {"friction_ratio", "-"}});
  for (std::size_t i = 0; i < ts.rows(); ++i)
    if (std::abs(strain[i] - start_strain) <= o.window)
      series.add({time[i], strain[i], k[i], k0[i], fn[i] != 0 ? fs[i] / fn[i] : missing});

  const io::VtpData particles = io::read_vtp(snap.particles);
  const auto& theta = particles.cell_array("accumulated_rotation").values;
  const auto& kind = particles.cell_array("kind").values;
  const auto& id = particles.cell_array("id").values;
  CsvTable cells({{"particle", "-"}, {"kind", "-"}, {"accumulated_rotation", "rad"}, {"x", "m"}, {"y", "m"},
                  {"vertices", "-"}});
  CsvTable vertices({{"particle", "-"}, {"x", "m"}, {"y", "m"}});
  for (std::size_t i = 0; i < particles.poly_offsets.size(); ++i) {
    const std::vector<Vec2> poly = particles.polygon(i);
    const Vec2 c = centroid(poly);
    const auto pid = static_cast<std::int64_t>(id[i]);
    cells.add({pid, static_cast<std::int64_t>(kind[i]), theta[i], c.x(), c.y(), static_cast<std::int64_t>(poly.size())});
    for (const Vec2& v : poly) vertices.add({pid, v.x(), v.y()});
  }

  const io::VtpData contacts = io::read_vtp(snap.contacts);
  const auto& point = contacts.cell_array("point", 3).values;
  const auto& force = contacts.cell_array("normal_force").values;
  const auto& sliding = contacts.cell_array("sliding").values;
  const auto& pi = contacts.cell_array("particle_i").values;
  const auto& pj = contacts.cell_array("particle_j").values;
  // Snapshots written before the strain fields existed: δ/|l| and ξ/|l| from the line of each contact.
  const io::VtpArray* normal_strain = contacts.find("normal_strain");
  const io::VtpArray* tangential_strain = contacts.find("tangential_strain");
  const std::vector<double>* delta = normal_strain ? nullptr : &contacts.cell_array("deformation").values;
  const std::vector<double>* xi = tangential_strain ? nullptr : &contacts.cell_array("tangential_spring").values;
  CsvTable strains({{"x", "m"}, {"y", "m"}, {"normal_strain", "-"}, {"tangential_strain", "-"},
                    {"normal_force", "N/m"}, {"sliding", "-"}, {"particle_i", "-"}, {"particle_j", "-"}});
  for (std::size_t c = 0; c < contacts.line_offsets.size(); ++c) {
    const std::size_t begin = c == 0 ? 0 : contacts.line_offsets[c - 1];
    if (contacts.line_offsets[c] != begin + 2)
      throw stats::InputError(fmt::format("{}: contact line {} has {} points, expected 2", contacts.source, c,
                                          contacts.line_offsets[c] - begin));
    const double length =
        (contacts.points[contacts.line_connectivity[begin + 1]] - contacts.points[contacts.line_connectivity[begin]]).norm();
    const double en = normal_strain ? normal_strain->values[c] : (*delta)[c] / length;
    const double et = tangential_strain ? tangential_strain->values[c] : (*xi)[c] / length;
    strains.add({point[3 * c], point[3 * c + 1], en, et, force[c], static_cast<std::int64_t>(sliding[c]),
                 static_cast<std::int64_t>(pi[c]), static_cast<std::int64_t>(pj[c])});
  }
  out.add("fig05_event.csv", event);
  out.add("fig05_series.csv", series);
  out.add("fig05_particles.csv", cells);
  out.add("fig05_vertices.csv", vertices);
  out.add("fig05_contacts.csv", strains);
}

}  // namespace

int main(int argc, char** argv) {
  auto o = std::make_shared<Options>();
  Program p;
  p.name = "fig05_avalanche";
  p.description = "Fig. 5: one avalanche, K and F_s/F_n around it, rotations and contact strains before it";
  p.many_runs = false;
  p.options = [o](CLI::App& app) {
    app.add_option("--event", o->event,
                   "Row of events.csv (0-based, as in before_event_NNNNNN) whose snapshot to show (default: the "
                   "largest event with a kept snapshot)");
    app.add_option("--window", o->window, "Half-width in strain of the K and F_s/F_n panels around the event start")
        ->capture_default_str()
        ->check(CLI::PositiveNumber);
  };
  p.body = [o](std::span<const Run> runs, Outputs& out) { body(*o, runs, out); };
  return figure_main(p, argc, argv);
}
