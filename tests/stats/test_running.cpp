// Tests of include/gouge/stats/running.hpp.
#include <gouge/stats/random.hpp>
#include <gouge/stats/running.hpp>

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <vector>

namespace gs = gouge::stats;

TEST_CASE("running quantile: the exact order statistic of the last window's slots") {
  gs::Rng rng = gs::stream_rng(5, 0);
  gs::RunningQuantile q(25.6, 0.3);  // a slot every 0.1 s
  std::vector<double> taken;
  for (int j = 0; j < 5000; ++j) {
    const double t = 0.01 * j, x = gs::uniform01(rng);
    if (q.push(t, x)) taken.push_back(x);
    if (taken.empty()) continue;
    const std::size_t n = std::min<std::size_t>(taken.size(), gs::RunningQuantile::capacity);
    std::vector<double> last(taken.end() - static_cast<std::ptrdiff_t>(n), taken.end());
    std::sort(last.begin(), last.end());
    REQUIRE(q.value() == last[static_cast<std::size_t>(0.3 * static_cast<double>(n - 1))]);
    CHECK(q.ready() == (n == gs::RunningQuantile::capacity));
  }
  // a slot every 0.1 s of the 50 s fed: 500 samples taken, whatever the caller's cadence
  CHECK(taken.size() == 500);
}

TEST_CASE("running quantile: sampling the signal more often moves it by less than the caller's cadence") {
  gs::RunningQuantile coarse(12.8, 0.5), fine(12.8, 0.5);  // slots every 0.05 s
  for (int j = 0; j < 20000; ++j) {
    const double t = 0.001 * j, x = t * t;  // dx/dt = 2t
    fine.push(t, x);
    if (j % 10 != 0) continue;
    coarse.push(t, x);  // every 0.01 s: a slot's sample is taken up to 0.01 s later than the fine one's
    CHECK(std::abs(coarse.value() - fine.value()) <= 2.0 * t * 0.0101);
  }
}

TEST_CASE("trailing slope: exact on a line, over the requested span") {
  gs::TrailingSlope s(0.0016);
  CHECK(s.slope() == 0.0);
  for (int j = 0; j <= 4000; ++j) {
    const double x = 1e-6 * j;  // strain; y = 50 x + 3 (a stiffness of 50)
    s.push(x, 50.0 * x + 3.0);
    if (j > 0) CHECK(s.slope() == Approx(50.0).epsilon(1e-9));
    if (std::abs(x - 0.0016) > 1e-12) CHECK(s.ready() == (x > 0.0016));
  }
}

TEST_CASE("trailing slope: the stiffness of the last span only") {
  gs::TrailingSlope s(0.01);
  // y rises with slope 10 up to x = 1, then falls with slope -4
  for (int j = 0; j <= 2000; ++j) {
    const double x = 0.001 * j;
    s.push(x, x <= 1.0 ? 10.0 * x : 10.0 - 4.0 * (x - 1.0));
    if (x > 0.02 && x < 0.99) CHECK(s.slope() == Approx(10.0).epsilon(1e-9));
    if (x > 1.02) CHECK(s.slope() == Approx(-4.0).epsilon(1e-9));
  }
}
