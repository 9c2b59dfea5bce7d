// Seismological estimators (docs/performance.md, "Statistics"): ETAS and Omori MLE on the SAPP
// aftershock catalogue (553 events with M >= 2.5), one ETAS likelihood evaluation, b-values on
// 10,000 magnitudes and the conditional-probability tables on 10^5 intervals.
#include <gouge/stats/bvalue.hpp>
#include <gouge/stats/conditional.hpp>
#include <gouge/stats/etas.hpp>
#include <gouge/stats/omori.hpp>
#include <gouge/stats/random.hpp>
#include <gouge/stats/table.hpp>

#include <benchmark/benchmark.h>

#include <string>
#include <vector>

namespace {
namespace gs = gouge::stats;

struct Sapp {
  std::vector<double> t, m;
  Sapp() {
    const auto tab = gs::read_table(std::string(GOUGE_SOURCE_DIR) + "/tests/stats/data/main2003JUL26.csv");
    for (std::size_t i = 0; i < tab.rows(); ++i)
      if (tab.column("magnitude")[i] >= 2.5) t.push_back(tab.column("time")[i]), m.push_back(tab.column("magnitude")[i]);
  }
};
const Sapp& sapp() {
  static const Sapp s;
  return s;
}
const std::vector<double>& magnitudes() {
  static const auto m = gs::read_column(std::string(GOUGE_SOURCE_DIR) + "/tests/stats/data/simulated_magnitudes.csv");
  return m;
}

void BM_EtasFitSapp(benchmark::State& state) {
  const gs::EtasData d{sapp().t, sapp().m, 0.01, 18.68, 6.2};
  for (auto _ : state) benchmark::DoNotOptimize(gs::fit_etas(d, {.fit_mu = state.range(0) != 0}));
}
BENCHMARK(BM_EtasFitSapp)->Arg(0)->Arg(1)->ArgName("fit_mu")->Unit(benchmark::kMillisecond);

void BM_EtasLikelihoodSapp(benchmark::State& state) {
  const gs::EtasData d{sapp().t, sapp().m, 0.01, 18.68, 6.2};
  for (auto _ : state) benchmark::DoNotOptimize(gs::etas_loglikelihood(d, {0.0, 69.845, 0.040761, 2.8263, 1.0024}));
}
BENCHMARK(BM_EtasLikelihoodSapp)->Unit(benchmark::kMicrosecond);

void BM_OmoriFitSapp(benchmark::State& state) {
  for (auto _ : state) benchmark::DoNotOptimize(gs::fit_omori(sapp().t, 0.01, 18.68));
}
BENCHMARK(BM_OmoriFitSapp)->Unit(benchmark::kMillisecond);

void BM_BValue(benchmark::State& state) {
  const auto method = static_cast<gs::BMethod>(state.range(0));
  for (auto _ : state)
    benchmark::DoNotOptimize(gs::b_value(magnitudes(), {.mc = 0.0, .dm = 0.1, .dmc = 0.3, .method = method}));
  state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(magnitudes().size()));
}
BENCHMARK(BM_BValue)->DenseRange(0, 3)->ArgName("method")->Unit(benchmark::kMicrosecond);

void BM_Conditional(benchmark::State& state) {
  gs::Rng rng(1);
  std::vector<double> x(100000);
  std::vector<std::uint8_t> a(x.size());
  for (std::size_t k = 0; k < x.size(); ++k) x[k] = gs::uniform01(rng), a[k] = gs::uniform01(rng) < 0.3;
  for (auto _ : state) benchmark::DoNotOptimize(gs::conditional_probabilities(x, a, 20));
}
BENCHMARK(BM_Conditional)->Unit(benchmark::kMillisecond);
}  // namespace
