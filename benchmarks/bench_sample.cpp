// Sample generation: Voronoi tiling, periodic matching, stretch search and the checks of a file read.
#include <gouge/sample/sample.hpp>

#include <benchmark/benchmark.h>

namespace {

gouge::sample::SampleOptions square(std::int64_t n, double lambda) {
  gouge::sample::SampleOptions o;
  o.nx = o.ny = static_cast<int>(n);
  o.lambda = lambda;
  return o;
}

/// Isotropic (λ = 1) sample of n × n cells.
void BM_generate_isotropic(benchmark::State& state) {
  const auto o = square(state.range(0), 1.0);
  for (auto _ : state) benchmark::DoNotOptimize(gouge::sample::generate(o));
  state.SetItemsProcessed(state.iterations() * state.range(0) * state.range(0));
}

/// Anisotropic sample of the paper (⟨λ⟩ = 2.3, H): adds the search for the stretch.
void BM_generate_stretched(benchmark::State& state) {
  const auto o = square(state.range(0), 2.3);
  for (auto _ : state) benchmark::DoNotOptimize(gouge::sample::generate(o));
  state.SetItemsProcessed(state.iterations() * state.range(0) * state.range(0));
}

/// The checks read_sample makes (convexity, box, pairwise overlap with a cell grid).
void BM_validate(benchmark::State& state) {
  const auto s = gouge::sample::generate(square(state.range(0), 2.3));
  for (auto _ : state) benchmark::DoNotOptimize(gouge::sample::validation_problem(s));
  state.SetItemsProcessed(state.iterations() * state.range(0) * state.range(0));
}

}  // namespace

BENCHMARK(BM_generate_isotropic)->Arg(16)->Arg(32)->Arg(256)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_generate_stretched)->Arg(16)->Arg(32)->Arg(256)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_validate)->Arg(16)->Arg(32)->Arg(256)->Unit(benchmark::kMillisecond);
