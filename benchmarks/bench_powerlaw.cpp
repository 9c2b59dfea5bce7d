// Power-law estimators on the Clauset et al. data sets (docs/performance.md, "Statistics"):
// full xmin scan + fit on fires.txt (203,785 values), bootstrap sets on words.txt, the Hurwitz
// zeta function and the streaming avalanche detector.
#include <gouge/stats/avalanche.hpp>
#include <gouge/stats/powerlaw.hpp>
#include <gouge/stats/random.hpp>
#include <gouge/stats/special.hpp>
#include <gouge/stats/table.hpp>

#include <benchmark/benchmark.h>

#include <map>
#include <string>

namespace {
namespace gs = gouge::stats;

const std::vector<double>& data(const std::string& name) {
  static std::map<std::string, std::vector<double>> cache;
  auto& v = cache[name];
  if (v.empty()) v = gs::read_column(std::string(GOUGE_SOURCE_DIR) + "/tests/stats/data/" + name);
  return v;
}

gs::PowerLawOptions discrete() {
  gs::PowerLawOptions o;
  o.discrete = true;
  return o;
}

void BM_FitFires(benchmark::State& state) {
  const auto& x = data("fires.txt");
  for (auto _ : state) benchmark::DoNotOptimize(gs::fit_power_law(x));
  state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(x.size()));
}
BENCHMARK(BM_FitFires)->Unit(benchmark::kMillisecond);

void BM_FitContinuousData(benchmark::State& state) {
  const auto& x = data("continuous_data.txt");
  for (auto _ : state) benchmark::DoNotOptimize(gs::fit_power_law(x));
}
BENCHMARK(BM_FitContinuousData)->Unit(benchmark::kMillisecond);

void BM_FitWordsDiscrete(benchmark::State& state) {
  const auto& x = data("words.txt");
  for (auto _ : state) benchmark::DoNotOptimize(gs::fit_power_law(x, discrete()));
}
BENCHMARK(BM_FitWordsDiscrete)->Unit(benchmark::kMillisecond);

/// 1,000 bootstrap sets on Moby Dick (discrete, xmin scan in every set); argument = threads.
void BM_BootstrapWords1000(benchmark::State& state) {
  const auto& x = data("words.txt");
  const auto fit = gs::fit_power_law(x, discrete());
  const auto threads = static_cast<unsigned>(state.range(0));
  for (auto _ : state) benchmark::DoNotOptimize(gs::bootstrap_power_law(x, fit, discrete(), {1000, 1, threads}).p_value);
}
BENCHMARK(BM_BootstrapWords1000)->Arg(1)->Arg(2)->Unit(benchmark::kSecond)->Iterations(1)->UseRealTime();

void BM_HurwitzZetaDerivatives(benchmark::State& state) {
  double s = 2.5;
  for (auto _ : state) {
    benchmark::DoNotOptimize(gs::hurwitz_zeta_derivatives(s, 7.0));
    s = s < 3.0 ? s + 1e-9 : 2.5;
  }
}
BENCHMARK(BM_HurwitzZetaDerivatives);

void BM_StreamingDetector(benchmark::State& state) {
  gs::Rng rng = gs::stream_rng(1, 0);
  std::vector<gs::AvalancheSample> s(1 << 16);
  double k = 0.0;
  for (std::size_t j = 0; j < s.size(); ++j) {
    k = 0.9 * k + (gs::uniform01(rng) < 0.01 ? gs::pareto(rng, 1.0, 2.0) : 0.0);
    s[j] = {0.005 * static_cast<double>(j), 0.0, k, {}};
  }
  gs::AvalancheDetector d(gs::AvalancheOptions{0.1, 0.02, 1.0});
  gs::Avalanche e;
  std::size_t events = 0;
  for (auto _ : state) {
    for (const auto& sample : s) events += d.push(sample, e) ? 1U : 0U;
    events += d.finish(e) ? 1U : 0U;
  }
  benchmark::DoNotOptimize(events);
  state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(s.size()));
}
BENCHMARK(BM_StreamingDetector);

}  // namespace
