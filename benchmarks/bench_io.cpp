// Cost of the output side per call: a time-series row, a progress check, a checkpoint, a snapshot.
// Numbers in docs/io.md ("Cost").
#include <gouge/io/archive.hpp>
#include <gouge/experiment/columns.hpp>
#include <gouge/io/csv.hpp>
#include <gouge/io/progress.hpp>
#include <gouge/io/vtk.hpp>

#include <benchmark/benchmark.h>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <numbers>
#include <vector>

namespace {
namespace fs = std::filesystem;
using namespace gouge::io;

fs::path scratch() {
  const fs::path dir = fs::temp_directory_path() / "gouge_bench_io";
  fs::create_directories(dir);
  return dir;
}

void BM_TimeseriesRow(benchmark::State& state) {
  using namespace gouge::experiment;
  CsvWriter w = CsvWriter::create(scratch() / "ts.csv", csv_columns(timeseries_columns));
  gouge::Observables o;
  for (auto _ : state) {
    o.time += 0.5;
    o.strain = o.time * 1.25e-5;
    o.kinetic = 1e-5 * (1.0 + std::sin(o.time));
    w.write_row(row(timeseries_columns, TimeseriesRecord{o, 1e-6, 2e-6, 3e-6}));
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_TimeseriesRow);

void BM_ProgressUpdate(benchmark::State& state) {
  const bool active = state.range(0) != 0;
  std::FILE* null = std::fopen("/dev/null", "w");
  Progress p(0, UINT64_MAX, active ? null : nullptr,
             [] { return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count(); });
  std::uint64_t step = 0;
  for (auto _ : state) {
    p.update(++step, 1e-3, 2);
    benchmark::DoNotOptimize(step);
  }
  std::fclose(null);
}
BENCHMARK(BM_ProgressUpdate)->Arg(0)->Arg(1);

/// A checkpoint of N particles: Gear state (6 derivatives of x, y, θ), masses, ids, and 2N contacts.
void BM_Checkpoint(benchmark::State& state) {
  const auto n = static_cast<std::size_t>(state.range(0));
  std::vector<double> gear(18 * n, 0.25), mass(n, 10.0), contacts(2 * n * 6, 1e-3);
  std::vector<std::int64_t> ids(2 * n * 2, 7);
  const fs::path path = scratch() / "checkpoint.bin";
  for (auto _ : state) {
    BinaryWriter w("bench checkpoint", 1);
    w(gear, mass, contacts, ids);
    w.commit(path);
  }
  state.SetBytesProcessed(state.iterations() * static_cast<std::int64_t>(fs::file_size(path)));
}
BENCHMARK(BM_Checkpoint)->Arg(256)->Arg(1024)->Unit(benchmark::kMillisecond);

void BM_ParticleSnapshot(benchmark::State& state) {
  const auto n = static_cast<std::size_t>(state.range(0));
  std::vector<gouge::Vec2> vertices, velocity(n, gouge::Vec2(1, 2));
  std::vector<std::uint32_t> offsets{0};
  std::vector<double> omega(n, 0.1);
  for (std::size_t i = 0; i < n; ++i) {
    for (int k = 0; k < 6; ++k) {
      const double a = std::numbers::pi / 3 * k;
      vertices.emplace_back(static_cast<double>(i) + 0.5 * std::cos(a), 0.5 * std::sin(a));
    }
    offsets.push_back(static_cast<std::uint32_t>(vertices.size()));
  }
  const ParticleFrame frame{.vertices = vertices, .offsets = offsets, .velocity = velocity, .angular_velocity = omega};
  const auto encoding = state.range(1) ? VtkEncoding::binary : VtkEncoding::ascii;
  for (auto _ : state) write_particles(scratch() / "p.vtp", frame, encoding);
}
BENCHMARK(BM_ParticleSnapshot)->Args({256, 1})->Args({256, 0})->Unit(benchmark::kMillisecond);

}  // namespace
