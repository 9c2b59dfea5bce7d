// Crafted checkpoints: a state patched after serialize() (as a file with a recomputed checksum
// would hold it) is refused on restore with std::runtime_error naming what is wrong, never read
// out of bounds, and the simulation keeps the state it had. Runs clean under ASan (asan preset).
#include <gouge/io/archive.hpp>
#include <gouge/sample/sample.hpp>
#include <gouge/sim/simulation.hpp>

#include <catch2/catch.hpp>

#include <cstddef>
#include <cstdint>
#include <cstring>
#include <limits>
#include <map>
#include <stdexcept>
#include <string>
#include <string_view>
#include <type_traits>
#include <vector>

namespace {

using Bytes = std::vector<std::byte>;
constexpr const char* kind = "crafted checkpoint";

/// Where an entry lies in an io::BinaryWriter payload: [u32 name size][name][value], a vector's
/// value being [u64 count][elements].
struct Entry {
  std::size_t start = 0;     ///< offset of the entry (its name size)
  std::size_t count_at = 0;  ///< offset of a vector's u64 element count (vectors only)
  std::size_t data = 0;      ///< offset of the data (scalar bytes or elements)
  std::size_t size = 0;      ///< data bytes
  std::size_t element = 0;   ///< bytes per element of a vector, 0 for a scalar
};

template <class T>
struct IsVector : std::false_type {};
template <class T, class A>
struct IsVector<std::vector<T, A>> : std::true_type {};

/// An io::BinaryWriter that notes where every named entry went (so that a test can patch it).
struct LayoutWriter {
  static constexpr bool reading = false;
  gouge::io::BinaryWriter w{kind, 1};
  std::map<std::string, Entry, std::less<>> entries;
  template <class T>
  void operator()(std::string_view name, const T& value) {
    const std::size_t start = w.payload().size();
    w(name, value);
    Entry e;
    e.start = start;
    e.data = start + 4 + name.size();
    if constexpr (IsVector<T>::value) {
      static_assert(std::is_trivially_copyable_v<typename T::value_type>);
      e.count_at = e.data;
      e.data += 8;
      e.element = sizeof(typename T::value_type);
    }
    e.size = w.payload().size() - e.data;
    entries.emplace(name, e);
  }
};

/// A payload and its layout.
struct State {
  Bytes payload;
  std::map<std::string, Entry, std::less<>> entries;
  friend bool operator==(const State& a, const State& b) { return a.payload == b.payload; }
};

/// The archive file (header with kind, version, size and checksum) holding `payload`.
Bytes file_of(const Bytes& payload) {
  gouge::io::BinaryWriter w(kind, 1);
  w.raw(payload.data(), payload.size());
  return w.bytes();
}

const Entry& find(const State& s, std::string_view name) {
  const auto it = s.entries.find(name);
  if (it == s.entries.end()) throw std::logic_error("no entry " + std::string(name));
  return it->second;
}

template <class T>
T get(const State& s, std::string_view name, std::size_t index = 0) {
  const Entry& e = find(s, name);
  T v;
  std::memcpy(&v, s.payload.data() + e.data + index * sizeof(T), sizeof(T));
  return v;
}

template <class T>
State set(State s, std::string_view name, const T& value, std::size_t index = 0) {
  const Entry& e = find(s, name);
  REQUIRE((index + 1) * sizeof(T) <= e.size);
  std::memcpy(s.payload.data() + e.data + index * sizeof(T), &value, sizeof(T));
  return s;
}

/// Replaces a vector entry's elements (any number; the count is set to match). The offsets of
/// the entries after it move.
State replace(const State& s, std::string_view name, const Bytes& data) {
  const Entry e = find(s, name);
  REQUIRE(e.element > 0);
  REQUIRE(data.size() % e.element == 0);
  State out = s;
  Bytes& b = out.payload;
  b.assign(s.payload.begin(), s.payload.begin() + static_cast<std::ptrdiff_t>(e.count_at));
  const std::uint64_t n = data.size() / e.element;
  const auto* np = reinterpret_cast<const std::byte*>(&n);
  b.insert(b.end(), np, np + 8);
  b.insert(b.end(), data.begin(), data.end());
  b.insert(b.end(), s.payload.begin() + static_cast<std::ptrdiff_t>(e.data + e.size), s.payload.end());
  const auto shift = static_cast<std::ptrdiff_t>(data.size()) - static_cast<std::ptrdiff_t>(e.size);
  for (auto& [key, entry] : out.entries) {
    if (entry.data > e.data) {
      entry.start = static_cast<std::size_t>(static_cast<std::ptrdiff_t>(entry.start) + shift);
      if (entry.count_at > 0) entry.count_at = static_cast<std::size_t>(static_cast<std::ptrdiff_t>(entry.count_at) + shift);
      entry.data = static_cast<std::size_t>(static_cast<std::ptrdiff_t>(entry.data) + shift);
    }
  }
  out.entries.at(std::string(name)).size = data.size();
  return out;
}

/// The elements of a vector entry.
Bytes elements(const State& s, std::string_view name) {
  const Entry& e = find(s, name);
  return {s.payload.begin() + static_cast<std::ptrdiff_t>(e.data),
          s.payload.begin() + static_cast<std::ptrdiff_t>(e.data + e.size)};
}

/// Removes element `index` (of `element` bytes) from a vector entry.
State erase(const State& s, std::string_view name, std::size_t index, std::size_t element) {
  const Entry& e = find(s, name);
  REQUIRE(e.element == element);
  Bytes data = elements(s, name);
  data.erase(data.begin() + static_cast<std::ptrdiff_t>(index * e.element),
             data.begin() + static_cast<std::ptrdiff_t>((index + 1) * e.element));
  return replace(s, name, data);
}

template <class Sim>
State state_of(Sim& sim) {
  LayoutWriter w;
  sim.serialize(w);
  return {Bytes(w.w.payload().begin(), w.w.payload().end()), std::move(w.entries)};
}

template <class Sim>
gouge::SimulationParameters params() {
  gouge::SimulationParameters p;
  p.shear_rate = 1e-3;  // contacts change within a short run
  if constexpr (std::is_same_v<typename Sim::integrator_type, gouge::Gear5>) p.dt /= 2;  // Gear's stable Δt
  return p;
}

/// The 16×16 default sample (256 particles, as in the reported crashes), sheared 300 steps.
template <class Sim>
struct Fixture {
  gouge::sample::Sample sample = gouge::sample::generate({});
  Sim sim{sample, params<Sim>()};
  State good;
  Fixture() {
    sim.run(300);
    good = state_of(sim);
  }
  /// Restores `bytes` into a fresh simulation that ran 100 steps; checks that it throws with
  /// `message` and that the fresh simulation's state did not change.
  void refused(const State& state, const std::string& message) { refused(state.payload, message); }
  void refused(const Bytes& payload, const std::string& message) {
    Sim fresh(sample, params<Sim>());
    fresh.run(100);
    const State before = state_of(fresh);
    gouge::io::BinaryReader r(file_of(payload), "crafted.bin", kind, 1);
    CHECK_THROWS_AS(fresh.serialize(r), std::runtime_error);
    gouge::io::BinaryReader r2(file_of(payload), "crafted.bin", kind, 1);
    CHECK_THROWS_WITH(fresh.serialize(r2), Catch::Contains(message));
    CHECK(state_of(fresh) == before);
    fresh.run(10);  // still usable
    CHECK(fresh.steps() == 110);
  }
};

using Pair = gouge::NeighborPair;

}  // namespace

TEST_CASE("a valid checkpoint still restores exactly", "[sim][checkpoint]") {
  Fixture<gouge::Simulation<>> f;
  REQUIRE(f.sim.size() == 256);
  gouge::Simulation<> c(f.sample, params<gouge::Simulation<>>());
  gouge::io::BinaryReader r(file_of(f.good.payload), "good.bin", kind, 1);
  c.serialize(r);
  r.finish();
  CHECK(state_of(c) == f.good);
  f.sim.run(50);
  c.run(50);
  CHECK(state_of(c) == state_of(f.sim));
}

TEST_CASE("crafted neighbour pairs are refused, not read out of bounds", "[sim][checkpoint]") {
  Fixture<gouge::Simulation<>> f;
  const auto pairs = f.sim.pairs();
  REQUIRE(pairs.size() > 10);
  const std::size_t last = pairs.size() - 1;
  SECTION("index 0x7fffffff (was a segfault)") {
    f.refused(set(f.good, "neighbor.pairs", Pair{pairs[last].i, 0x7fffffffU}, last), "beyond the 256 particles");
  }
  SECTION("index 300 of 256 particles (was a heap-buffer-overflow in reset_pair_cache)") {
    f.refused(set(f.good, "neighbor.pairs", Pair{pairs[last].i, 300U}, last), "(" + std::to_string(pairs[last].i) + ", 300)");
    f.refused(set(f.good, "neighbor.pairs", Pair{300U, 301U}, last), "beyond the 256 particles");
  }
  SECTION("i >= j") {
    f.refused(set(f.good, "neighbor.pairs", Pair{pairs[0].j, pairs[0].i}, 0), "i < j");
    f.refused(set(f.good, "neighbor.pairs", Pair{pairs[0].i, pairs[0].i}, 0), "i < j");
  }
  SECTION("out of (i, j) order or repeated") {
    f.refused(set(f.good, "neighbor.pairs", pairs[0], 1), "order");
    State b = set(f.good, "neighbor.pairs", pairs[2], 1);
    f.refused(set(b, "neighbor.pairs", pairs[1], 2), "order");
  }
  SECTION("a pair left out, or a valid pair that the reference configuration does not give") {
    State b = erase(f.good, "neighbor.pairs", 3, sizeof(Pair));
    b = erase(b, "sim.records", 3, sizeof(gouge::Simulation<>::Record));
    f.refused(b, "differs from the list its reference configuration gives");
    REQUIRE(pairs[last] < Pair{254U, 255U});
    const Pair extra{254U, 255U};
    const auto* ep = reinterpret_cast<const std::byte*>(&extra);
    Bytes list = elements(f.good, "neighbor.pairs");
    list.insert(list.end(), ep, ep + sizeof(Pair));
    b = replace(f.good, "neighbor.pairs", list);
    Bytes recs = elements(b, "sim.records");
    recs.resize(recs.size() + sizeof(gouge::Simulation<>::Record));
    f.refused(replace(b, "sim.records", recs), "differs from the list its reference configuration gives");
  }
  SECTION("more records than pairs, or fewer") {
    f.refused(erase(f.good, "sim.records", 0, sizeof(gouge::Simulation<>::Record)), "sim.records has");
    f.refused(erase(f.good, "neighbor.pairs", last, sizeof(Pair)), "neighbor.pairs");
  }
  SECTION("reference arrays of the wrong size or not finite") {
    f.refused(erase(f.good, "neighbor.y_ref", 7, sizeof(double)), "neighbor.y_ref has 255 values, expected 256");
    f.refused(set(f.good, "neighbor.theta_ref", std::numeric_limits<double>::quiet_NaN(), 9),
              "neighbor.theta_ref[9] is not finite");
    f.refused(set(f.good, "neighbor.y_ref", 1e300, 9), "neighbor.y_ref spans");
    f.refused(set(f.good, "neighbor.x_ref", 1e300, 9), "neighbor.x_ref[9]");
  }
}

TEST_CASE("a crafted step count is refused", "[sim][checkpoint]") {
  Fixture<gouge::Simulation<>> f;
  SECTION("2^62 (was reported completed: true)") {
    f.refused(set(f.good, "sim.step", std::uint64_t{1} << 62), "above 2^53");
  }
  SECTION("below 2^53 but not where the walls are") {
    f.refused(set(f.good, "sim.step", std::uint64_t{1} << 50), "sim.step = 1125899906842624 puts it at");
    f.refused(set(f.good, "sim.step", std::uint64_t{301}), "puts it at");
  }
}

TEST_CASE("non-finite or misplaced positions and velocities are refused", "[sim][checkpoint]") {
  const double nan = std::numeric_limits<double>::quiet_NaN(), inf = std::numeric_limits<double>::infinity();
  SECTION("velocity Verlet") {
    Fixture<gouge::Simulation<gouge::DefaultLaw, gouge::VelocityVerlet>> f;
    f.refused(set(f.good, "verlet.x", nan, 100), "verlet.x[100] is not finite");
    f.refused(set(f.good, "verlet.v", inf, 3), "verlet.v[3] is not finite");
    f.refused(set(f.good, "verlet.a", -inf, 700), "verlet.a[700] is not finite");
    f.refused(erase(f.good, "verlet.vp", 0, sizeof(double)), "verlet.vp has 767 values, expected 768");
    f.refused(set(f.good, "verlet.x", 1e300, 256 + 100), "particle 100 is at y = 1e+300 m");
    f.refused(set(f.good, "verlet.x", 1e300, 100), "particle 100 is at x = 1e+300 m");
    f.refused(set(f.good, "sim.force", nan, 5), "sim.force[5] is not finite");
    f.refused(set(f.good, "sim.stored_energy", nan), "sim.stored_energy is not finite");
  }
  SECTION("Gear") {
    Fixture<gouge::Simulation<gouge::DefaultLaw, gouge::Gear5>> f;
    f.refused(set(f.good, "gear.r0", nan, 10), "gear.r0[10] is not finite");
    f.refused(set(f.good, "gear.r5", inf, 10), "gear.r5[10] is not finite");
    f.refused(erase(f.good, "gear.r3", 1, sizeof(double)), "gear.r3 has 767 values");
  }
}

TEST_CASE("records, counters and profile bins must match the configuration", "[sim][checkpoint]") {
  using Sim = gouge::Simulation<>;
  Fixture<Sim> f;
  const auto records = f.sim.records();
  std::size_t active = 0;
  while (active < records.size() && records[active].active == 0) ++active;
  REQUIRE(active < records.size());
  Sim::Record r = records[active];
  r.fn = std::numeric_limits<double>::quiet_NaN();
  f.refused(set(f.good, "sim.records", r, active), "sim.records[" + std::to_string(active) + "] holds a non-finite");
  r = records[active];
  r.active = 7;
  f.refused(set(f.good, "sim.records", r, active), "flag other than 0 or 1");
  r = records[active];
  r.active = 0;
  f.refused(set(f.good, "sim.records", r, active), "records are active");
  f.refused(set(f.good, "sim.contacts", std::uint32_t{0xffffffffU}), "sim.contacts = 4294967295");
  f.refused(set(f.good, "sim.sliding", get<std::uint32_t>(f.good, "sim.contacts") + 1), "exceeds sim.contacts");
  f.refused(erase(f.good, "sim.profile_sum", 0, sizeof(double)), "sim.profile_sum has");
  f.refused(replace(f.good, "sim.profile_count", {}), "sim.profile_count has 0 values");
  f.refused(set(f.good, "sim.profile_count", -1.0), "sim.profile_count[0] is negative");
  f.refused(erase(f.good, "sim.wall_force", 0, sizeof(double)), "sim.wall_force has 3 values, expected 4");
  f.refused(erase(f.good, "sim.acc", 0, sizeof(double)), "sim.acc has 767 values");
  f.refused(set(f.good, "sim.particles", std::size_t{100000}), "does not fit");
}

TEST_CASE("truncated or reordered checkpoints are refused", "[sim][checkpoint]") {
  Fixture<gouge::Simulation<>> f;
  const Bytes& good = f.good.payload;
  for (const std::size_t keep : {std::size_t{0}, std::size_t{5}, std::size_t{40}, good.size() / 2, good.size() - 1})
    f.refused(Bytes(good.begin(), good.begin() + static_cast<std::ptrdiff_t>(keep)), "crafted.bin: ");
  // sim.acc written before sim.force
  const Entry& force = find(f.good, "sim.force");
  const Entry& acc = find(f.good, "sim.acc");
  REQUIRE(force.data + force.size == acc.start);
  const auto at = [&](std::size_t k) { return good.begin() + static_cast<std::ptrdiff_t>(k); };
  Bytes swapped(good.begin(), at(force.start));
  swapped.insert(swapped.end(), at(acc.start), at(acc.data + acc.size));
  swapped.insert(swapped.end(), at(force.start), at(force.data + force.size));
  swapped.insert(swapped.end(), at(acc.data + acc.size), good.end());
  REQUIRE(swapped.size() == good.size());
  f.refused(swapped, "entry \"sim.acc\" found where \"sim.force\" was expected");
}
