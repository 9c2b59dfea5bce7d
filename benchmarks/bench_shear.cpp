// Steps per second of Simulation<DefaultLaw, Gear5> (and Verlet) on the paper's isotropic samples
// in steady shear: the sample is sheared through a transient first, then timed.
//
//   bench_shear --benchmark_filter='BM_Shear(Steady)?<' --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
//
// (without a filter every row runs, with the transients of 64 × 64 and 128 × 128: most of an hour,
// unless GOUGE_BENCH_STATE holds their states)
//
// Counters: steps_per_s, contacts_per_particle, and the share of each phase of the step.
// BM_ShearSteady: the 16 × 16 step after a transient five times longer, which the contact network
// has left (the figure to quote for steady shear: Verlet is the default integrator; BM_Shear's
// rows compare builds).
// BM_OverlapContacts: overlap() alone on the sheared 16 × 16 sample's contacts (the step's own pairs).
// BM_OverlapReplay: overlap() on 20 consecutive steady steps' contacts, as the force loop meets them.
// BM_ShearSize: the steady step of 16 × 16 to 128 × 128 with the phase clocks on: time per
// particle-step, contacts per particle, Verlet-list builds per 1000 steps and the phase shares
// (docs/performance.md, "Dynamics: cost and size").
// BM_ShearThreads: the same steps on 1 and 2 threads, in wall-clock time (Simulation::set_threads).
//
// The steady transient is 100,000 steps at every size (strain 0.625); at 128 × 128 that is minutes.
// With GOUGE_BENCH_STATE=DIR set, each state after its transient is kept in DIR as a checkpoint
// (exact: the restored simulation continues bit for bit) and read back by later runs:
//   GOUGE_BENCH_STATE=/tmp/bench-state bench_shear --benchmark_filter=BM_ShearSize
#include <gouge/boundary/shear_cell.hpp>
#include <gouge/geometry/box.hpp>
#include <gouge/geometry/overlap.hpp>
#include <gouge/io/archive.hpp>
#include <gouge/sample/sample.hpp>
#include <gouge/sim/simulation.hpp>

#include "steady_state.hpp"

#include <benchmark/benchmark.h>

#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <string>
#include <memory>
#include <utility>

namespace {

constexpr std::uint64_t transient_steps = 20000;  // strain 0.125 at the benchmark's shear rate
// Strain 0.625: after 20,000 steps the contact count is still rising (4.41 contacts per particle
// at 16 × 16, against 4.63 from about 65,000 steps on).
constexpr std::uint64_t steady_transient_steps = 100000;

/// A sheared simulation after `transient` steps, built once per (integrator, size, transient).
template <class Integ>
gouge::Simulation<gouge::DefaultLaw, Integ>& sheared(int n, std::uint64_t transient = transient_steps) {
  static std::map<std::pair<int, std::uint64_t>, std::unique_ptr<gouge::Simulation<gouge::DefaultLaw, Integ>>> cache;
  auto& slot = cache[{n, transient}];
  if (!slot) {
    gouge::sample::SampleOptions so;
    so.nx = n;
    so.ny = n;
    slot = std::make_unique<gouge::Simulation<gouge::DefaultLaw, Integ>>(gouge::sample::generate(so),
                                                                          gouge::bench::shear_parameters());
    // the state after the transient, from GOUGE_BENCH_STATE's directory when it is there
    const char* dir = std::getenv("GOUGE_BENCH_STATE");
    std::filesystem::path file;
    if (dir != nullptr && *dir != 0) {
      file = gouge::bench::state_file(dir, Integ::name, n, transient);
      if (std::filesystem::exists(file)) {
        gouge::io::BinaryReader r(file, gouge::bench::state_kind, 1);
        slot->serialize(r);
        r.finish();
        return *slot;
      }
    }
    slot->run(transient);
    if (!file.empty()) {
      std::filesystem::create_directories(file.parent_path());
      gouge::io::BinaryWriter w(gouge::bench::state_kind, 1);
      slot->serialize(w);
      w.commit(file);
    }
  }
  return *slot;
}

/// Times steps of sim, with the phase split when phases is set.
template <class Sim>
void time_steps(benchmark::State& state, Sim& sim, bool phases) {
  sim.reset_phase_times();
  sim.set_phase_timing(phases);
  for (auto _ : state) sim.step();
  sim.set_phase_timing(false);
  const auto o = sim.observe();
  state.counters["steps_per_s"] = benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
  state.counters["contacts_per_particle"] = o.coordination;
  state.counters["particles"] = static_cast<double>(sim.size());
  if (phases) {
    const auto& t = sim.phase_times();
    const double total = t.integration + t.neighbors + t.vertices + t.contacts;
    state.counters["share_integration"] = t.integration / total;
    state.counters["share_neighbors"] = t.neighbors / total;
    state.counters["share_vertices"] = t.vertices / total;
    state.counters["share_contacts"] = t.contacts / total;
  }
}

/// The steady step at one size with the phase clocks on, per particle (see the file's comment).
template <class Integ>
void BM_ShearSize(benchmark::State& state) {
  auto& sim = sheared<Integ>(static_cast<int>(state.range(0)), steady_transient_steps);
  const std::uint64_t builds = sim.observe_scalars().neighbor_builds;
  time_steps(state, sim, true);
  const double n = static_cast<double>(sim.size());
  const double steps = static_cast<double>(state.iterations());
  state.counters["particle_step"] = benchmark::Counter(steps * n, benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
  state.counters["pairs_per_particle"] = static_cast<double>(sim.pairs().size()) / n;
  state.counters["builds_per_1000"] = 1000.0 * static_cast<double>(sim.observe_scalars().neighbor_builds - builds) / steps;
}

/// BM_ShearThreads/N/T: the steady step of BM_ShearSize on T threads (Simulation::set_threads),
/// in wall-clock time; the phase split is of the whole step (each phase's wall time).
template <class Integ>
void BM_ShearThreads(benchmark::State& state) {
  auto& sim = sheared<Integ>(static_cast<int>(state.range(0)), steady_transient_steps);
  sim.set_threads(static_cast<unsigned>(state.range(1)));
  time_steps(state, sim, true);
  sim.set_threads(1);
  const double n = static_cast<double>(sim.size());
  state.counters["particle_step"] =
      benchmark::Counter(static_cast<double>(state.iterations()) * n, benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}

template <class Integ>
void BM_Shear(benchmark::State& state) {
  time_steps(state, sheared<Integ>(static_cast<int>(state.range(0))), state.range(1) != 0);
}

template <class Integ>
void BM_ShearSteady(benchmark::State& state) {
  time_steps(state, sheared<Integ>(static_cast<int>(state.range(0)), steady_transient_steps), false);
}

/// One step behind a call that is never inlined, so that callgrind counts exactly the timed steps
/// (the transient runs elsewhere): instructions per step = Ir / calls of shear_step_once.
[[gnu::noinline]] void shear_step_once(gouge::Simulation<gouge::DefaultLaw, gouge::Gear5>& sim) { sim.step(); }

/// The Gear5 step of BM_Shear for instruction counts (docs/performance.md, "Dynamics"):
///   valgrind --tool=callgrind --toggle-collect='*shear_step_once*' bench_shear --benchmark_filter='BM_ShearStep/16/0$'
/// BM_ShearStep/N/1: the steady step (after BM_ShearSteady's transient; GOUGE_BENCH_STATE applies).
void BM_ShearStep(benchmark::State& state) {
  auto& sim = sheared<gouge::Gear5>(static_cast<int>(state.range(0)), state.range(1) != 0 ? steady_transient_steps : transient_steps);
  for (auto _ : state) shear_step_once(sim);
}

/// overlap() alone on the contacts of the sheared 16 × 16 sample, as the step calls it (boxes
/// given, j's periodic image next to i): the kernel on the simulation's own pairs, which differ from
/// bench_overlap's (neighbouring cells share a face of about their own length, so the overlap
/// reaches both corners of it and needs more clips).
void overlap_contacts(benchmark::State& state, const gouge::Simulation<gouge::DefaultLaw, gouge::Gear5>& sim,
                      int copies = 1) {
  std::vector<gouge::bench::ContactPolygons> contacts;
  gouge::bench::for_each_contact_polygons(sim, [&](const gouge::bench::ContactPolygons& c) { contacts.push_back(c); });
  if (contacts.empty()) {
    state.SkipWithError("no contacts");
    return;
  }
  const std::size_t distinct = contacts.size();
  for (int c = 1; c < copies; ++c)
    for (std::size_t k = 0; k < distinct; ++k) contacts.push_back(contacts[k]);
  std::size_t k = 0;
  for (auto _ : state) {
    const gouge::bench::ContactPolygons& c = contacts[k];
    k = k + 1 == contacts.size() ? 0 : k + 1;
    benchmark::DoNotOptimize(gouge::geometry::overlap(c.a.vertices(), c.box_a, c.b.vertices(), c.box_b));
  }
  state.counters["contacts"] = static_cast<double>(contacts.size());
}

void BM_OverlapContacts(benchmark::State& state) {
  overlap_contacts(state, sheared<gouge::Gear5>(static_cast<int>(state.range(0))));
}

/// The same on the steady sample of each size (GOUGE_BENCH_STATE applies), the cycle of its
/// contacts repeated range(1) times: 16/4 has as many contacts (and bytes) as 32/1 but a quarter
/// of the distinct ones, which tells the branch predictor's part (it learns a short cycle) from
/// the caches'.
void BM_OverlapContactsSteady(benchmark::State& state) {
  overlap_contacts(state, sheared<gouge::Gear5>(static_cast<int>(state.range(0)), steady_transient_steps),
                   static_cast<int>(state.range(1)));
}

/// overlap() on 20 consecutive steps' contacts of the steady N × N sample (GOUGE_BENCH_STATE
/// applies), in the step's order, step after step, as the force loop meets them (the steps after
/// the steady state, stepped on a copy; the cycle wraps from the last step to the first): the
/// figure a per-contact memory of the kernel (a hint carried from step to step, docs/performance.md,
/// "Approaches tried and rejected") is judged on. Counter: calls in the cycle.
void BM_OverlapReplay(benchmark::State& state) {
  using gouge::Vec2;
  constexpr int steps = 20;
  struct Call {
    std::uint32_t a, na, b, nb, pair;  // offsets and counts in the vertex store, the pair (dense id)
    gouge::geometry::Box box_a, box_b;
  };
  struct Replay {
    std::vector<Vec2> vertices;
    std::vector<Call> calls;
  };
  static std::map<int, Replay> cache;
  const int n = static_cast<int>(state.range(0));
  Replay& rp = cache[n];
  if (rp.calls.empty()) {
    auto sim = sheared<gouge::Gear5>(n, steady_transient_steps);  // a copy: the cached state stays as it is
    std::map<std::pair<std::uint32_t, std::uint32_t>, std::uint32_t> ids;
    for (int s = 0; s < steps; ++s) {
      sim.step();
      gouge::bench::for_each_contact_polygons(sim, [&](const gouge::bench::ContactPolygons& k) {
        Call c{};
        c.a = static_cast<std::uint32_t>(rp.vertices.size());
        c.na = static_cast<std::uint32_t>(k.a.size());
        for (const Vec2& v : k.a) rp.vertices.push_back(v);
        c.b = static_cast<std::uint32_t>(rp.vertices.size());
        c.nb = static_cast<std::uint32_t>(k.b.size());
        for (const Vec2& v : k.b) rp.vertices.push_back(v);
        c.box_a = k.box_a;
        c.box_b = k.box_b;
        c.pair = ids.try_emplace({k.i, k.j}, static_cast<std::uint32_t>(ids.size())).first->second;
        rp.calls.push_back(c);
      });
    }
  }
  const std::span<const Vec2> v(rp.vertices);
  std::size_t k = 0;
  for (auto _ : state) {
    const Call& c = rp.calls[k];
    benchmark::DoNotOptimize(gouge::geometry::overlap(v.subspan(c.a, c.na), c.box_a, v.subspan(c.b, c.nb), c.box_b));
    k = k + 1 == rp.calls.size() ? 0 : k + 1;
  }
  state.counters["calls"] = static_cast<double>(rp.calls.size());
}

}  // namespace

// Args: {lattice size, phase timing}
BENCHMARK(BM_Shear<gouge::Gear5>)->Args({16, 0})->Args({32, 0})->Args({16, 1})->Args({32, 1})->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_Shear<gouge::VelocityVerlet>)->Args({16, 0})->Args({32, 0})->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_ShearSteady<gouge::Gear5>)->Arg(16)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_ShearSteady<gouge::VelocityVerlet>)->Arg(16)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_ShearSize<gouge::Gear5>)->Arg(16)->Arg(32)->Arg(64)->Arg(128)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_ShearThreads<gouge::Gear5>)
    ->ArgsProduct({{16, 32, 64, 128}, {1, 2}})
    ->ArgNames({"n", "threads"})
    ->UseRealTime()
    ->Unit(benchmark::kMicrosecond);
// Args: {lattice size, steady}
BENCHMARK(BM_ShearStep)->Args({16, 0})->Args({16, 1})->Args({32, 1})->Args({64, 1})->Args({128, 1})->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_OverlapContacts)->Arg(16);
BENCHMARK(BM_OverlapContactsSteady)->Args({16, 1})->Args({16, 4})->Args({16, 16})->Args({32, 1})->Args({64, 1})->Args({128, 1});
BENCHMARK(BM_OverlapReplay)->Arg(16)->Arg(32);
