// Writes VTK, .pvd and CSV files with contents known in closed form, for check_vtk.py and
// check_plot_fig04.py. Usage: gouge_io_fixture OUTDIR
#include <gouge/experiment/columns.hpp>
#include <gouge/experiment/run_directory.hpp>
#include <gouge/io/csv.hpp>
#include <gouge/io/files.hpp>
#include <gouge/io/vtk.hpp>

#include <cmath>
#include <cstdio>
#include <exception>
#include <numbers>
#include <string>
#include <vector>

using namespace gouge::io;
using gouge::Vec2;

namespace {

void write_vtk(const std::filesystem::path& dir) {
  // Particle i: a regular polygon of 3 + i % 5 vertices around (2i, i/2), radius 0.4.
  constexpr int n = 7;
  std::vector<Vec2> vertices;
  std::vector<std::uint32_t> offsets{0};
  std::vector<Vec2> velocity, force;
  std::vector<double> omega, rotation, accumulated, torque;
  std::vector<std::int32_t> kind;
  std::vector<std::int64_t> id;
  for (int i = 0; i < n; ++i) {
    const int nv = 3 + i % 5;
    for (int k = 0; k < nv; ++k) {
      const double a = 2 * std::numbers::pi * k / nv + 0.1 * i;
      vertices.emplace_back(2.0 * i + 0.4 * std::cos(a), 0.5 * i + 0.4 * std::sin(a));
    }
    offsets.push_back(static_cast<std::uint32_t>(vertices.size()));
    velocity.emplace_back(0.5 * i, -1.0 * i);
    force.emplace_back(1.0 * i, 1.0 * i * i);
    omega.push_back(0.1 * i);
    rotation.push_back(0.01 * i);
    accumulated.push_back(-0.2 * i);
    torque.push_back(3.0 * i);
    kind.push_back(i % 3);
    id.push_back(100 + i);
  }
  const ParticleFrame particles{vertices, offsets, velocity, omega, rotation, accumulated, force, torque, kind, id};

  // Contact k: a line (k, 0) -> (k + 0.5, 1).
  constexpr int m = 5;
  std::vector<Vec2> from, to, point, normal;
  std::vector<double> fn, ft, delta, xi;
  std::vector<std::uint8_t> sliding;
  std::vector<std::int64_t> pi, pj;
  std::vector<double> normal_strain, tangential_strain;
  for (int k = 0; k < m; ++k) {
    from.emplace_back(k, 0.0);
    to.emplace_back(k + 0.5, 1.0);
    point.emplace_back(k + 0.25, 0.5);
    normal.emplace_back(std::cos(k), std::sin(k));
    fn.push_back(10.0 * k + 1.0);
    ft.push_back(-1.0 * k);
    delta.push_back(1e-3 * k);
    xi.push_back(2e-4 * k);
    sliding.push_back(static_cast<std::uint8_t>(k % 2));
    pi.push_back(k);
    pj.push_back(k + 1);
    normal_strain.push_back(1e-3 * k / std::hypot(0.5, 1.0));
    tangential_strain.push_back(2e-4 * k / std::hypot(0.5, 1.0));
  }
  const ContactFrame contacts{from, to, point, normal, fn, ft, delta, xi, sliding, pi, pj, normal_strain, tangential_strain};

  for (VtkEncoding e : {VtkEncoding::ascii, VtkEncoding::binary}) {
    const char* name = e == VtkEncoding::ascii ? "ascii" : "binary";
    write_particles(dir / (std::string("particles_") + name + ".vtp"), particles, e);
    write_contacts(dir / (std::string("contacts_") + name + ".vtp"), contacts, e);
  }
  PvdIndex pvd(dir / "snapshots.pvd");
  pvd.add({0.0, 0, "particles_binary.vtp"});
  pvd.add({0.0, 1, "contacts_binary.vtp"});
  pvd.add({2.5, 0, "particles_ascii.vtp"});
  pvd.add({2.5, 1, "contacts_ascii.vtp"});
}

/// A synthetic run: baseline K = 1e-5 J with two bursts, K0 = 1.2e-5 J, F_s/F_n dropping at each.
void write_run(const std::filesystem::path& dir) {
  gouge::experiment::prepare_output_dir(dir, gouge::experiment::ExistingRun::overwrite);
  const auto cols = gouge::experiment::csv_columns(gouge::experiment::timeseries_columns);
  CsvWriter ts = CsvWriter::create(dir / "timeseries.csv", cols);
  const double rate = 1.25e-5;
  const double bursts[2][3] = {{0.005, 1e-2, 2e-4}, {0.012, 3e-3, 1e-4}};  // strain, height, width
  std::vector<double> row(cols.size());
  for (int s = 0; s <= 400; ++s) {
    const double strain = 5e-5 * s;
    double k = 1e-5 * (1.0 + 0.1 * std::sin(0.7 * s));
    double ratio = 0.6;
    for (const auto& b : bursts) {
      const double z = (strain - b[0]) / b[2];
      k += b[1] * std::exp(-z * z);
      ratio -= strain > b[0] ? 0.1 * std::exp(-(strain - b[0]) / 1e-3) : 0.0;
    }
    const double fn = 100.0 + 1000.0 * strain;
    for (std::size_t c = 0; c < cols.size(); ++c) {
      const std::string& name = cols[c].name;
      row[c] = name == "time"             ? strain / rate
               : name == "strain"         ? strain
               : name == "kinetic_energy" ? k
               : name == "k0"             ? 1.2e-5
               : name == "shear_force"    ? ratio * fn
               : name == "normal_force"   ? fn
               : name == "friction_ratio" ? ratio
               : name == "step"           ? 100.0 * s
                                          : 0.5;
    }
    ts.write_row(row);
  }
  CsvWriter ev =
      CsvWriter::create(dir / "events.csv", gouge::experiment::csv_columns(gouge::experiment::event_columns));
  for (const auto& b : bursts) {
    std::vector<double> e(gouge::experiment::event_columns.size(), 1.0);
    const double half = 3 * b[2];
    e[0] = (b[0] - half) / rate;  // start_time
    e[1] = (b[0] + half) / rate;  // end_time
    e[2] = b[0] - half;           // start_strain
    e[3] = e[1] - e[0];           // duration
    e[6] = b[0] + half;           // end_strain
    ev.write_row(e);
  }
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fputs("usage: gouge_io_fixture OUTDIR\n", stderr);
    return 2;
  }
  try {
    const std::filesystem::path dir = argv[1];
    gouge::experiment::prepare_output_dir(dir, gouge::experiment::ExistingRun::overwrite);
    write_vtk(dir);
    write_run(dir / "run");
  } catch (const std::exception& e) {
    std::fprintf(stderr, "gouge_io_fixture: %s\n", e.what());
    return 1;
  }
  return 0;
}
