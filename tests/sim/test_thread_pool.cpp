// The thread pool, and the simulation on several threads: bit for bit the serial run.
#include <gouge/io/archive.hpp>
#include <gouge/sample/sample.hpp>
#include <gouge/sim/simulation.hpp>
#include <gouge/sim/thread_pool.hpp>

#include <catch2/catch.hpp>

#include <algorithm>
#include <atomic>
#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

namespace {

using gouge::ThreadPool;

/// Every byte of a simulation's state (its checkpoint).
template <class Sim>
std::vector<std::byte> state_bytes(Sim& sim) {
  gouge::io::BinaryWriter w("test state", 1);
  sim.serialize(w);
  const auto bytes = w.bytes();
  return {bytes.begin(), bytes.end()};
}

gouge::SimulationParameters fast_shear() {
  gouge::SimulationParameters p;
  p.shear_rate = 2e-2;  // fast, so that contacts open and close and the list is rebuilt
  return p;
}

}  // namespace

TEST_CASE("a pool runs each block once, block 0 on the caller, round after round", "[sim][threads]") {
  for (const unsigned n : {1U, 2U, 3U, 5U}) {
    ThreadPool pool(n);
    CHECK(pool.size() == n);
    std::vector<std::atomic<int>> calls(n);
    std::vector<std::thread::id> ids(n);
    const int rounds = 2000;
    for (int round = 0; round < rounds; ++round) {
      pool.run([&](unsigned b) {
        calls[b].fetch_add(1);
        ids[b] = std::this_thread::get_id();
      });
    }
    for (unsigned b = 0; b < n; ++b) CHECK(calls[b].load() == rounds);
    CHECK(ids[0] == std::this_thread::get_id());
    for (unsigned b = 1; b < n; ++b) CHECK(ids[b] != ids[0]);
  }
  CHECK_THROWS_AS(ThreadPool(0), std::invalid_argument);
}

TEST_CASE("run_chunks covers the items once, chunk c on block c mod size", "[sim][threads]") {
  for (const unsigned n : {1U, 2U, 3U}) {
    ThreadPool pool(n);
    for (const std::size_t count : {0UL, 1UL, 7UL, 64UL, 1000UL, 1001UL}) {
      std::vector<int> seen(count, 0);
      std::vector<unsigned> block_of(count, 99);
      std::atomic<bool> well_formed{true};
      pool.run_chunks(count, 64, [&](unsigned b, std::size_t first, std::size_t last) {
        // each item belongs to one chunk, written by one thread: no two threads touch one element
        if (!(first % 64 == 0 && last > first && last - first <= 64 && last <= count)) well_formed = false;
        for (std::size_t k = first; k < last; ++k) {
          ++seen[k];
          block_of[k] = b;
        }
      });
      CHECK(well_formed.load());
      CHECK(std::all_of(seen.begin(), seen.end(), [](int c) { return c == 1; }));
      bool interleaved = true;
      for (std::size_t k = 0; k < count; ++k) interleaved = interleaved && block_of[k] == k / 64 % n;
      CHECK(interleaved);
    }
  }
}

TEST_CASE("an exception in a block reaches the caller, and the pool goes on", "[sim][threads]") {
  ThreadPool pool(3);
  const auto throwing = [](unsigned b) {
    if (b >= 1) throw std::runtime_error("block " + std::to_string(b));
  };
  CHECK_THROWS_WITH(pool.run(throwing), "block 1");  // the lowest block's
  std::atomic<int> sum{0};
  pool.run([&](unsigned b) { sum += static_cast<int>(b) + 1; });
  CHECK(sum.load() == 6);
  const ThreadPool copy(pool);  // a team of its own, of the same size
  CHECK(copy.size() == 3);
}

TEST_CASE("1, 2 and 3 threads give the serial run bit for bit", "[sim][threads]") {
  gouge::sample::SampleOptions so;
  so.nx = 12;
  so.ny = 12;
  const gouge::sample::Sample s = gouge::sample::generate(so);
  using Sim = gouge::Simulation<>;
  Sim serial(s, fast_shear());
  Sim two(s, fast_shear()), three(s, fast_shear());
  two.set_threads(2);
  three.set_threads(3);
  CHECK(two.threads() == 2);
  const std::uint64_t builds = serial.observe_scalars().neighbor_builds;
  bool same = true;
  for (int k = 0; k < 12 && same; ++k) {  // 12 × 100 steps, compared after each hundred
    serial.run(100);
    two.run(100);
    three.run(100);
    const auto bytes = state_bytes(serial);
    same = bytes == state_bytes(two) && bytes == state_bytes(three);
  }
  CHECK(same);
  CHECK(serial.observe_scalars().neighbor_builds > builds);  // rebuilds were part of the run
  CHECK(serial.observe().contacts > serial.bulk_count());
  // the thread count may change during a run
  serial.run(50);
  three.set_threads(1);
  three.run(25);
  three.set_threads(2);
  three.run(25);
  CHECK(state_bytes(serial) == state_bytes(three));
  CHECK_THROWS_AS(serial.set_threads(0), std::invalid_argument);
}
