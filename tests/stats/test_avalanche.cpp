// Tests of include/gouge/stats/avalanche.hpp.
#include <gouge/stats/avalanche.hpp>
#include <gouge/stats/random.hpp>

#include <catch2/catch.hpp>

#include <cmath>
#include <cstring>

namespace {
namespace gs = gouge::stats;
using Catch::Matchers::WithinRel;

/// Samples at t = 0.5 j with the given K and extra channel 0 = 10 − j (a falling stress, say).
std::vector<gs::AvalancheSample> series_of(const std::vector<double>& k) {
  std::vector<gs::AvalancheSample> s(k.size());
  for (std::size_t j = 0; j < k.size(); ++j) {
    const double t = 0.5 * static_cast<double>(j);
    s[j] = {t, 0.01 * t, k[j], {10.0 - static_cast<double>(j), 0.0, 0.0, 0.0}};
  }
  return s;
}

std::vector<gs::Avalanche> stream(std::span<const gs::AvalancheSample> s, const gs::AvalancheOptions& o,
                                  std::size_t checkpoint_at = SIZE_MAX) {
  gs::AvalancheDetector d(o);
  std::vector<gs::Avalanche> events;
  gs::Avalanche e;
  for (std::size_t j = 0; j < s.size(); ++j) {
    if (j == checkpoint_at) {
      // Checkpoint: the state is plain bytes; restore it into a fresh object and go on.
      unsigned char bytes[sizeof(gs::AvalancheDetector)];
      std::memcpy(bytes, &d, sizeof d);
      gs::AvalancheDetector restored;
      std::memcpy(&restored, bytes, sizeof restored);
      d = restored;
    }
    if (d.push(s[j], e)) events.push_back(e);
  }
  if (d.finish(e)) events.push_back(e);
  return events;
}

bool same(const gs::Avalanche& a, const gs::Avalanche& b) {
  return a.start_time == b.start_time && a.end_time == b.end_time && a.start_strain == b.start_strain &&
         a.end_strain == b.end_strain && a.duration == b.duration && a.released_energy == b.released_energy &&
         a.size == b.size && a.peak == b.peak && a.n_samples == b.n_samples && a.n_runs == b.n_runs &&
         a.truncated == b.truncated && a.extra_before == b.extra_before && a.extra_drop == b.extra_drop &&
         a.k0 == b.k0 && a.threshold == b.threshold;
}
}  // namespace

TEST_CASE("avalanches: events of a hand-made series") {
  //                 j: 0  1  2  3  4  5  6  7  8  9  10
  const auto s = series_of({0, 2, 3, 0, 0, 5, 1, 0, 0, 4, 4});
  const gs::AvalancheOptions o{1.0, 0.0, 2.0};  // K0 = 1 (K = 1 is not above), no merging, shear rate 2
  const auto ev = gs::detect_avalanches(s, o);
  REQUIRE(ev.size() == 3);
  // Run 1: samples 1, 2 (end sample 3).
  CHECK(ev[0].start_time == 0.5);
  CHECK(ev[0].end_time == 1.5);
  CHECK(ev[0].duration == 1.0);
  CHECK(ev[0].n_samples == 2);
  CHECK(ev[0].released_energy == 2.0 * (2 + 3) * 0.5);
  CHECK(ev[0].size == ((2 - 1) + (3 - 1)) * 0.5);
  CHECK(ev[0].peak == 3.0);
  CHECK(ev[0].start_strain == 0.005);
  CHECK(ev[0].extra_before[0] == 10.0);      // at sample 0
  CHECK(ev[0].extra_drop[0] == 10.0 - 7.0);  // sample 3 has 7
  CHECK_FALSE(ev[0].truncated);
  // Run 2: sample 5 only (6 has K = K0: not active).
  CHECK(ev[1].start_time == 2.5);
  CHECK(ev[1].duration == 0.5);
  CHECK(ev[1].released_energy == 2.0 * 5 * 0.5);
  // Run 3: still active at the end: truncated, the last sample carries no weight.
  CHECK(ev[2].truncated);
  CHECK(ev[2].start_time == 4.5);
  CHECK(ev[2].end_time == 5.0);
  CHECK(ev[2].n_samples == 1);
  CHECK(ev[2].released_energy == 2.0 * 4 * 0.5);

  SECTION("a quiet gap shorter than min_gap merges runs, the gap's energy included") {
    const auto merged = gs::detect_avalanches(s, {1.0, 1.01, 2.0});  // gap 3 -> 5 is 1.0 s < 1.01
    REQUIRE(merged.size() == 2);
    CHECK(merged[0].n_runs == 2);
    CHECK(merged[0].start_time == 0.5);
    CHECK(merged[0].end_time == 3.0);
    CHECK(merged[0].n_samples == 5);
    CHECK(merged[0].released_energy == 2.0 * ((2 + 3) * 0.5 + (0 + 0) * 0.5 + 5 * 0.5));
    CHECK(merged[0].size == (1 + 2 + 4) * 0.5);
    CHECK(merged[0].peak == 5.0);
    CHECK(merged[0].extra_drop[0] == 10.0 - 4.0);
    CHECK(merged[1].truncated);  // the gap 6 -> 9 (1.5 s) is too long
    // A gap of exactly min_gap is not shorter than it: not merged.
    const auto exact = gs::detect_avalanches(s, {1.0, 1.0, 2.0});
    CHECK(exact.size() == 3);
    CHECK(gs::detect_avalanches(s, {1.0, 10.0, 2.0}).size() == 1);
  }
  SECTION("streaming gives the same events") {
    for (const double gap : {0.0, 1.0, 1.01, 1.6, 10.0}) {
      const gs::AvalancheOptions og{1.0, gap, 2.0};
      const auto batch = gs::detect_avalanches(s, og);
      const auto streamed = stream(s, og);
      REQUIRE(batch.size() == streamed.size());
      for (std::size_t i = 0; i < batch.size(); ++i) CHECK(same(batch[i], streamed[i]));
    }
  }
  CHECK(gs::detect_avalanches(series_of({0, 0, 0}), o).empty());
  CHECK(gs::detect_avalanches(std::vector<gs::AvalancheSample>{}, o).empty());
}

TEST_CASE("avalanches: batch and streaming (with a checkpoint) are bit-identical on a noisy signal") {
  // Bursty signal with uneven sampling: exponential bursts plus noise.
  gs::Rng rng = gs::stream_rng(17, 0);
  std::vector<gs::AvalancheSample> s(20000);
  double t = 0.0, k = 0.0;
  for (std::size_t j = 0; j < s.size(); ++j) {
    t += 0.005 * (0.5 + gs::uniform01(rng));
    k = 0.9 * k + (gs::uniform01(rng) < 0.01 ? gs::pareto(rng, 1.0, 2.0) : 0.0) + 0.02 * gs::uniform01(rng);
    s[j] = {t, 1e-3 * t, k, {std::sin(t), static_cast<double>(j), k * k, -k}};
  }
  for (const double k0 : {0.05, 0.3, 2.0})
    for (const double gap : {0.0, 0.02, 0.2}) {
      INFO("K0 " << k0 << " gap " << gap);
      const gs::AvalancheOptions o{k0, gap, 0.7};
      const auto batch = gs::detect_avalanches(s, o);
      const auto streamed = stream(s, o, 7777);
      REQUIRE(batch.size() == streamed.size());
      REQUIRE(!batch.empty());
      std::size_t mismatches = 0;
      for (std::size_t i = 0; i < batch.size(); ++i) mismatches += same(batch[i], streamed[i]) ? 0U : 1U;
      CHECK(mismatches == 0);
      // Merging only ever reduces the count; durations add up to the time above threshold or more.
      if (gap > 0.0) CHECK(batch.size() <= gs::detect_avalanches(s, {k0, 0.0, 0.7}).size());
    }
}

TEST_CASE("avalanches: with the running baseline, batch and streaming (with a checkpoint) are bit-identical") {
  gs::Rng rng = gs::stream_rng(23, 0);
  std::vector<gs::AvalancheSample> s(40000);
  double t = 0.0, k = 0.0;
  for (std::size_t j = 0; j < s.size(); ++j) {
    t += 0.005 * (0.5 + gs::uniform01(rng));
    const double floor = t < 60 ? 0.01 : 0.05;  // the quiet level steps up at t = 60 s
    k = 0.95 * k + (gs::uniform01(rng) < 0.003 ? gs::pareto(rng, 0.1, 1.5) : 0.0) + floor * (0.9 + 0.2 * gs::uniform01(rng));
    s[j] = {t, 1e-3 * t, k, {std::sin(t), static_cast<double>(j), k * k, -k, 2 * k, 3 * k}};
  }
  for (const double gap : {0.0, 0.05, 0.5}) {
    INFO("gap " << gap);
    const gs::AvalancheOptions o{.min_gap = gap, .shear_rate = 0.7, .baseline_window = 10.0, .threshold_factor = 3.0};
    const auto batch = gs::detect_avalanches(s, o);
    const auto streamed = stream(s, o, 12345);
    REQUIRE(batch.size() == streamed.size());
    REQUIRE(batch.size() > 10);
    std::size_t mismatches = 0;
    for (std::size_t i = 0; i < batch.size(); ++i) mismatches += same(batch[i], streamed[i]) ? 0U : 1U;
    CHECK(mismatches == 0);
    // nothing during the warm-up; each event's threshold is 3 K0 of its baseline; the baseline
    // follows the quiet level across its step (no event lasts from the step to the end)
    CHECK(batch.front().start_time >= 10.0);
    for (const auto& e : batch) {
      CHECK(e.threshold == 3.0 * e.k0);
      CHECK(e.duration < 20.0);
      if (e.start_time > 80.0) CHECK(e.k0 > 0.8);  // the AR(1) quiet level floor/(1 − 0.95): 0.2, then 1
      if (e.start_time < 55.0) CHECK(e.k0 < 0.3);
    }
    CHECK(!batch.back().truncated);
  }
}

TEST_CASE("avalanches: a fixed threshold never closes on a risen baseline, the running one does") {
  // K quiet at 1, steps to a quiet 10 at t = 100 s, with bursts of 100 every 20 s.
  std::vector<gs::AvalancheSample> s;
  for (int j = 0; j < 4000; ++j) {
    const double t = 0.1 * j;
    const bool burst = std::fmod(t, 20.0) >= 10.0 && std::fmod(t, 20.0) < 11.0;
    s.push_back({t, 0.0, burst ? 100.0 : (t < 100 ? 1.0 : 10.0), {}});
  }
  const auto fixed = gs::detect_avalanches(s, {.threshold = 3.0});
  REQUIRE(!fixed.empty());
  CHECK(fixed.back().truncated);  // one endless event from t = 100 s on
  const auto running = gs::detect_avalanches(s, {.baseline_window = 50.0, .threshold_factor = 3.0});
  // after the warm-up (t ≥ 50) the bursts at 50, 70, 90 and, once the window has forgotten the
  // step (the median of the last 50 s is 10 from t = 125 s on), at 130, 150, ..., 390 s
  std::size_t after_step = 0;
  for (const auto& e : running) {
    CHECK(!e.truncated);
    if (e.start_time > 125) {
      ++after_step;
      CHECK(e.duration == Approx(1.0).margin(1e-9));
      CHECK(e.k0 == 10.0);
    }
  }
  CHECK(after_step == 14);
  CHECK(running.front().start_time == Approx(50.0).margin(1e-9));
}

TEST_CASE("avalanches: threshold sweep recovers the exponent of burst energies") {
  // Isolated one-sample bursts of height h ~ x^-2 (h >= 2): E_r = rate * h * dt follows the same law.
  gs::Rng rng = gs::stream_rng(23, 0);
  std::vector<gs::AvalancheSample> s;
  double t = 0.0;
  for (int burst = 0; burst < 3000; ++burst) {
    for (int quiet = 0; quiet < 3; ++quiet, t += 0.01) s.push_back({t, t, 0.1, {}});
    s.push_back({t, t, gs::pareto(rng, 2.0, 2.0), {}});
    t += 0.01;
  }
  s.push_back({t, t, 0.1, {}});  // the last burst ends inside the series
  const std::vector<double> thresholds = {1.0, 1.5}, gaps = {0.0, 0.015};
  const auto sweep = gs::sweep_thresholds(s, thresholds, gaps, 1.0);
  REQUIRE(sweep.size() == 4);
  for (const auto& p : sweep) {
    INFO("K0 " << p.threshold << " gap " << p.min_gap);
    CHECK(p.n_events == 3000);  // every burst is above both thresholds; quiet gaps 0.03 s are not merged
    REQUIRE(p.fitted);
    CHECK(std::abs(p.energy.alpha - 2.0) < 4.0 * p.energy.sigma);
  }
}
