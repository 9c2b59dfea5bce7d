// Verlet list against brute force on random configurations, periodic in x.
#include <gouge/neighbor/verlet_list.hpp>

#include <catch2/catch.hpp>

#include <cmath>
#include <cstdint>
#include <limits>
#include <random>
#include <stdexcept>
#include <vector>

namespace {

double uniform(std::mt19937_64& rng) { return static_cast<double>(rng() >> 11) * 0x1.0p-53; }

struct Config {
  std::vector<double> x, y, theta, radius;
  std::vector<std::uint8_t> group;
  gouge::NeighborInput input() const { return {x, y, theta, radius, group}; }
};

Config random_config(std::mt19937_64& rng, std::size_t n, double width, double height) {
  Config c;
  for (std::size_t k = 0; k < n; ++k) {
    // unwrapped x: some particles far outside [0, width) to test the wrapping
    c.x.push_back(width * (3.0 * uniform(rng) - 1.0));
    c.y.push_back(height * uniform(rng));
    c.theta.push_back(6.0 * uniform(rng));
    c.radius.push_back(0.2 + 0.5 * uniform(rng));
    c.group.push_back(static_cast<std::uint8_t>(k % 7 == 0 ? 1 : (k % 11 == 0 ? 2 : 0)));
  }
  return c;
}

std::vector<gouge::NeighborPair> brute_force(const Config& c, double width, double skin) {
  std::vector<gouge::NeighborPair> out;
  for (std::uint32_t i = 0; i < c.x.size(); ++i) {
    for (std::uint32_t j = i + 1; j < c.x.size(); ++j) {
      if (c.group[i] != 0 && c.group[i] == c.group[j]) continue;
      double dx = std::fmod(c.x[j] - c.x[i], width);  // minimum image by brute force over images
      double best = 1e300;
      for (int m = -4; m <= 4; ++m) best = std::min(best, std::abs(dx + m * width));
      const double dy = c.y[j] - c.y[i];
      const double reach = c.radius[i] + c.radius[j] + skin;
      if (best * best + dy * dy < reach * reach) out.push_back({i, j});
    }
  }
  return out;
}

}  // namespace

TEST_CASE("Verlet list equals brute force, including across x = Lx", "[neighbor]") {
  std::mt19937_64 rng(42);
  for (int trial = 0; trial < 40; ++trial) {
    const double width = 6.0 + 10.0 * uniform(rng), height = 2.0 + 10.0 * uniform(rng);
    const std::size_t n = 20 + static_cast<std::size_t>(uniform(rng) * 300.0);
    const Config c = random_config(rng, n, width, height);
    gouge::VerletList list(width, 0.15);
    list.build(c.input());
    const auto expected = brute_force(c, width, 0.15);
    const std::vector<gouge::NeighborPair> got(list.pairs().begin(), list.pairs().end());
    INFO("trial " << trial << ", n = " << n);
    REQUIRE(got.size() == expected.size());
    CHECK(got == expected);  // same pairs in the same (i, j) order
  }
}

TEST_CASE("Verlet list stays complete until needs_rebuild says so", "[neighbor]") {
  std::mt19937_64 rng(7);
  const double width = 12.0, height = 8.0, skin = 0.2;
  Config c = random_config(rng, 200, width, height);
  gouge::VerletList list(width, skin);
  list.build(c.input());
  int rebuilds = 0;
  for (int step = 0; step < 400; ++step) {
    for (std::size_t k = 0; k < c.x.size(); ++k) {  // small random moves and turns
      c.x[k] += 0.01 * (uniform(rng) - 0.5);
      c.y[k] += 0.01 * (uniform(rng) - 0.5);
      c.theta[k] += 0.01 * (uniform(rng) - 0.5);
    }
    if (list.needs_rebuild(c.input())) {
      list.build(c.input());
      ++rebuilds;
    }
    // every pair whose circles overlap now (skin 0) must be listed
    for (const auto& p : brute_force(c, width, 0.0)) {
      const bool listed = std::binary_search(list.pairs().begin(), list.pairs().end(), p);
      if (!listed) FAIL("pair " << p.i << "-" << p.j << " missing at step " << step);
    }
  }
  CHECK(rebuilds > 0);
  CHECK(rebuilds < 200);  // not every step
}

TEST_CASE("carry_over keeps the data of surviving pairs", "[neighbor]") {
  const std::vector<gouge::NeighborPair> before{{0, 1}, {0, 3}, {1, 2}, {2, 5}};
  const std::vector<int> data{10, 13, 12, 25};
  const std::vector<gouge::NeighborPair> now{{0, 2}, {0, 3}, {2, 5}, {3, 4}};
  std::vector<int> out;
  gouge::carry_over<int>(before, data, now, out, -1);
  CHECK(out == std::vector<int>{-1, 13, 25, -1});
}

TEST_CASE("Verlet list rejects a period too short for minimum image", "[neighbor]") {
  Config c;
  c.x = {0.0, 1.0};
  c.y = {0.0, 0.0};
  c.theta = {0.0, 0.0};
  c.radius = {1.0, 1.0};
  c.group = {0, 0};
  gouge::VerletList list(3.0, 0.1);
  CHECK_THROWS_WITH(list.build(c.input()), Catch::Contains("shorter than twice"));
  CHECK_THROWS_AS(gouge::VerletList(0.0, 0.1), std::invalid_argument);
}

TEST_CASE("Verlet list refuses positions it cannot grid with NeighborInputError, keeping its list", "[neighbor]") {
  std::mt19937_64 rng(7);
  const Config good = random_config(rng, 40, 12.0, 6.0);
  gouge::VerletList list(12.0, 0.15);
  list.build(good.input());
  const std::vector<gouge::NeighborPair> before(list.pairs().begin(), list.pairs().end());
  REQUIRE_FALSE(before.empty());
  const auto refused = [&](const Config& c) {
    try {
      list.build(c.input());
    } catch (const gouge::NeighborInputError& e) {
      CHECK(std::vector<gouge::NeighborPair>(list.pairs().begin(), list.pairs().end()) == before);
      CHECK(list.builds() == 1);
      return e;
    }
    FAIL("no NeighborInputError");
    throw std::logic_error("unreachable");
  };
  Config c = good;
  c.x[3] = std::numeric_limits<double>::quiet_NaN();
  c.y[9] = std::numeric_limits<double>::infinity();
  c.x[20] = 2e10 * 12.0;  // finite, but more than 10^9 periods out
  gouge::NeighborInputError e = refused(c);
  CHECK(e.non_finite());
  CHECK(e.particles() == std::vector<std::uint32_t>{3, 9, 20});
  CHECK_THAT(e.what(),
             Catch::Contains("3 at (nan,") && Catch::Contains(", inf) m") && Catch::Contains("20 at (2.4e+11"));
  c = good;
  c.x[20] = -2e10 * 12.0;
  e = refused(c);
  CHECK_FALSE(e.non_finite());
  CHECK(e.particles() == std::vector<std::uint32_t>{20});
  c = good;
  c.y[5] = 1e9;  // 10^9 m over ranges of about 1.5 m
  e = refused(c);
  CHECK_FALSE(e.non_finite());
  REQUIRE(e.particles().size() == 2);
  CHECK(e.particles()[1] == 5);
  CHECK_THAT(e.what(), Catch::Contains("spread over"));
  CHECK_NOTHROW(list.build(good.input()));  // still usable
  CHECK(list.builds() == 2);
}
