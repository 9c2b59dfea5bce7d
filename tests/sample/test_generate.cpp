// Tests of gouge::sample::generate: tiling, exact shared edges, periodicity, Voronoi property,
// stretch, determinism and option checking.
#include <gouge/geometry/overlap.hpp>
#include <gouge/sample/sample.hpp>

#include <catch2/catch.hpp>

#include <array>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <map>
#include <tuple>

using gouge::Vec2;
using gouge::sample::generate;
using gouge::sample::Kind;
using gouge::sample::Sample;
using gouge::sample::SampleOptions;
using gouge::sample::SampleReport;
namespace geo = gouge::geometry;

namespace {

constexpr double nan_d = std::numeric_limits<double>::quiet_NaN();
constexpr double inf_d = std::numeric_limits<double>::infinity();

SampleOptions options(int nx, int ny, double lambda = 1, double deg = 0, std::uint64_t seed = 1) {
  SampleOptions o;
  o.nx = nx, o.ny = ny, o.lambda = lambda, o.orientation_deg = deg, o.seed = seed;
  return o;
}

/// FNV-1a over every byte of the box and the vertices.
std::uint64_t hash(const Sample& s) {
  std::uint64_t h = 1469598103934665603ULL;
  auto add = [&h](double x) {
    unsigned char b[sizeof x];
    std::memcpy(b, &x, sizeof x);
    for (unsigned char c : b) h = (h ^ c) * 1099511628211ULL;
  };
  add(s.width), add(s.height);
  for (const auto& p : s.cells) {
    for (const Vec2& v : p) add(v.x()), add(v.y());
  }
  return h;
}

using Edge = std::tuple<double, double, double, double>;

/// The samples every structural test runs on: isotropic, H, V, an oblique angle, non-square boxes.
std::vector<SampleOptions> cases() {
  return {options(16, 16), options(16, 16, 2.3, 0), options(16, 16, 2.3, 90), options(12, 7, 1.8, 37, 5),
          options(3, 3, 1, 0, 9), options(5, 4, 2.0, -120, 3)};
}

}  // namespace

TEST_CASE("cells tile the box: areas sum to width × height, all convex, CCW, within capacity") {
  for (const SampleOptions& o : cases()) {
    CAPTURE(o.nx, o.ny, o.lambda, o.orientation_deg);
    SampleReport r;
    const Sample s = generate(o, &r);
    REQUIRE(s.cells.size() == static_cast<std::size_t>(o.nx * o.ny));
    REQUIRE(s.kinds.size() == s.cells.size());
    double total = 0;
    for (const auto& p : s.cells) {
      REQUIRE(geo::convexity_problem(p).empty());
      REQUIRE(geo::signed_area(p) > 0);
      REQUIRE(p.size() <= geo::default_capacity);
      for (const Vec2& v : p) REQUIRE((v.y() >= 0 && v.y() <= s.height));
      total += geo::area(p);
    }
    REQUIRE(std::abs(total - s.width * s.height) <= 1e-12 * s.width * s.height);
    REQUIRE(r.total_area == Approx(s.width * s.height).epsilon(1e-12));
    REQUIRE(gouge::sample::validation_problem(s).empty());
  }
}

TEST_CASE("neighbours share edges exactly, across x = Lx too, and their overlap is empty") {
  for (const SampleOptions& o : cases()) {
    CAPTURE(o.nx, o.ny, o.lambda, o.orientation_deg);
    const Sample s = generate(o);
    std::map<Edge, std::size_t> owner;
    for (std::size_t k = 0; k < s.cells.size(); ++k) {
      const auto& p = s.cells[k];
      for (int i = 0; i < p.size(); ++i) {
        const Vec2 a = p[i], b = p[(i + 1) % p.size()];
        REQUIRE(owner.emplace(Edge{a.x(), a.y(), b.x(), b.y()}, k).second);
      }
    }
    double bottom = 0, top = 0;
    int crossing = 0;
    for (const auto& [e, k] : owner) {
      const auto [ax, ay, bx, by] = e;
      if (ay == 0 && by == 0) { bottom += bx - ax; continue; }  // CCW: the bottom face runs left to right
      if (ay == s.height && by == s.height) { top += ax - bx; continue; }
      int found = 0;
      for (int image = -1; image <= 1; ++image) {
        const double dx = image * s.width;
        const auto it = owner.find(Edge{bx + dx, by, ax + dx, ay});
        if (it == owner.end()) continue;
        ++found;
        crossing += image != 0;
        geo::Polygon other = s.cells[it->second];
        for (Vec2& v : other) v.x() -= dx;
        const geo::Overlap ov = geo::overlap(s.cells[k], other);
        REQUIRE(ov.empty());
        REQUIRE(ov.area == 0);
        REQUIRE(std::isfinite(ov.centroid.x()));
        REQUIRE(std::isfinite(ov.centroid.y()));
      }
      REQUIRE(found == 1);
    }
    REQUIRE(crossing > 0);
    // The faces are covered exactly once: flat bottom and top of length Lx.
    REQUIRE(bottom == Approx(s.width).epsilon(1e-13));
    REQUIRE(top == Approx(s.width).epsilon(1e-13));
  }
}

TEST_CASE("a cell that crosses x = Lx matches its image near x = 0 bit for bit") {
  const Sample s = generate(options(8, 8, 2.3, 90, 11));
  std::map<std::pair<double, double>, int> vertices;
  for (const auto& p : s.cells) {
    for (const Vec2& v : p) ++vertices[{v.x(), v.y()}];
  }
  int checked = 0;
  for (const auto& p : s.cells) {
    for (const Vec2& v : p) {
      if (v.x() < s.width) continue;
      const double back = v.x() - s.width;
      REQUIRE(back + s.width == v.x());  // the image relation is exact both ways
      REQUIRE(vertices.count({back, v.y()}) == 1);
      ++checked;
    }
  }
  REQUIRE(checked > 0);
}

TEST_CASE("cells are the Voronoi cells of one seed per lattice cell") {
  SampleReport r;
  const SampleOptions o = options(10, 8, 1, 0, 4);
  const Sample s = generate(o, &r);
  REQUIRE(r.seeds.size() == s.cells.size());
  for (std::size_t k = 0; k < s.cells.size(); ++k) {
    const Vec2 seed = r.seeds[k];
    const auto i = static_cast<double>(k % 10), j = static_cast<double>(k / 10);
    REQUIRE((seed.x() > i && seed.x() < i + 1 && seed.y() > j && seed.y() < j + 1));
    for (const Vec2& v : s.cells[k]) {
      const double own = (v - seed).norm();
      int ties = 0;
      for (std::size_t m = 0; m < s.cells.size(); ++m) {
        for (int image = -1; image <= 1; ++image) {
          if (m == k && image == 0) continue;
          const double d = (v - r.seeds[m] - Vec2(image * s.width, 0)).norm();
          REQUIRE(own <= d + 1e-12);
          ties += d <= own + 1e-12;
        }
      }
      // A vertex is equidistant from at least three seeds, or from two on a face.
      const bool on_face = v.y() == 0 || v.y() == s.height;
      REQUIRE(ties >= (on_face ? 1 : 2));
    }
  }
}

TEST_CASE("seeds are uniform in their lattice cells") {
  SampleReport r;
  const Sample s = generate(options(64, 64, 1, 0, 2), &r);
  // Offsets within the cell, binned 4 × 4: chi-square with 15 degrees of freedom.
  std::array<int, 16> bins{};
  double mx = 0, my = 0;
  for (std::size_t k = 0; k < r.seeds.size(); ++k) {
    const double fx = r.seeds[k].x() - static_cast<double>(k % 64), fy = r.seeds[k].y() - static_cast<double>(k / 64);
    mx += fx, my += fy;
    ++bins[static_cast<std::size_t>(std::floor(fx * 4) + 4 * std::floor(fy * 4))];
  }
  const double n = static_cast<double>(r.seeds.size()), expect = n / 16;
  double chi2 = 0;
  for (int b : bins) chi2 += (b - expect) * (b - expect) / expect;
  REQUIRE(chi2 < 37.7);  // 0.1 % upper quantile of χ²(15)
  REQUIRE(std::abs(mx / n - 0.5) < 4 * std::sqrt(1.0 / 12 / n));
  REQUIRE(std::abs(my / n - 0.5) < 4 * std::sqrt(1.0 / 12 / n));
}

TEST_CASE("the stretch hits the requested mean aspect ratio, H and V") {
  for (const double deg : {0.0, 90.0}) {
    SampleReport r;
    const Sample s = generate(options(16, 16, 2.3, deg), &r);
    REQUIRE(std::abs(r.mean_lambda - 2.3) < 0.05);
    // Recomputed from the cells, not just reported.
    REQUIRE(gouge::sample::measure(s).mean_lambda == Approx(r.mean_lambda).epsilon(1e-12));
    // Long axes along x for H (cos 2θ → +1), along y for V (cos 2θ → −1).
    double c2 = 0;
    for (const auto& p : s.cells) c2 += std::cos(2 * geo::orientation(p));
    c2 /= static_cast<double>(s.cells.size());
    REQUIRE((deg == 0 ? c2 : -c2) > 0.8);
    REQUIRE(r.nematic_order >= std::abs(c2) - 1e-12);
    REQUIRE(r.sd_lambda > 0);
    // Box: H makes it wide and flat by √s, V narrow and tall; area kept.
    const double root_s = std::sqrt(r.stretch);
    REQUIRE(s.width == Approx(deg == 0 ? 16 * root_s : 16 / root_s).epsilon(1e-14));
    REQUIRE(s.height == Approx(deg == 0 ? 16 / root_s : 16 * root_s).epsilon(1e-14));
    REQUIRE(r.map_b == 0);
  }
}

TEST_CASE("the map is upper triangular with U Uᵀ = R diag(s, 1/s) Rᵀ") {
  SampleReport r;
  const double deg = 30;
  (void)generate(options(8, 8, 2.0, deg, 7), &r);
  const double s = r.stretch, t = deg * M_PI / 180;
  Eigen::Matrix2d u, rot;
  u << r.map_a, r.map_b, 0, r.map_d;
  rot << std::cos(t), -std::sin(t), std::sin(t), std::cos(t);
  const Eigen::Matrix2d want = rot * Eigen::Vector2d(s, 1 / s).asDiagonal() * rot.transpose();
  REQUIRE((u * u.transpose() - want).norm() < 1e-12 * want.norm());
  REQUIRE(r.map_a * r.map_d == Approx(1).epsilon(1e-14));
}

TEST_CASE("lambda = 1 is the unstretched tiling of the lattice") {
  SampleReport r;
  const Sample s = generate(options(16, 16), &r);
  REQUIRE(s.width == 16);
  REQUIRE(s.height == 16);
  REQUIRE(r.stretch == 1);
  REQUIRE(r.mean_lambda > 1.3);  // Voronoi cells of a jittered lattice: ⟨λ⟩ ≈ 1.45
  REQUIRE(r.mean_lambda < 1.6);
  REQUIRE(r.nematic_order < 0.2);
  REQUIRE(r.n_wall == 32);
  for (std::size_t k = 0; k < s.cells.size(); ++k) {
    REQUIRE(s.kinds[k] == (k < 16 ? Kind::bottom_wall : k >= 240 ? Kind::top_wall : Kind::bulk));
  }
}

TEST_CASE("the spacing only scales the sample (exactly, for a power of two)") {
  SampleOptions o = options(9, 6, 2.3, 90, 3);
  const Sample unit = generate(o);
  o.spacing = 0.25;
  const Sample quarter = generate(o);
  REQUIRE(quarter.width == unit.width * 0.25);
  for (std::size_t k = 0; k < unit.cells.size(); ++k) {
    for (int i = 0; i < unit.cells[k].size(); ++i) REQUIRE(quarter.cells[k][i] == unit.cells[k][i] * 0.25);
  }
}

TEST_CASE("same seed, same sample bit for bit; another seed, another sample") {
  const SampleOptions o = options(16, 16, 2.3, 0, 42);
  const Sample a = generate(o), b = generate(o);
  REQUIRE(hash(a) == hash(b));
  SampleOptions other = o;
  other.seed = 43;
  REQUIRE(hash(generate(other)) != hash(a));
}

TEST_CASE("shrink scales every cell about its centroid and leaves gaps") {
  SampleOptions o = options(8, 8, 2.3, 0, 1);
  const Sample full = generate(o);
  o.shrink = 0.9;
  SampleReport r;
  const Sample small = generate(o, &r);
  for (std::size_t k = 0; k < full.cells.size(); ++k) {
    REQUIRE(geo::area(small.cells[k]) == Approx(0.81 * geo::area(full.cells[k])).epsilon(1e-12));
    REQUIRE((geo::centroid(small.cells[k]) - geo::centroid(full.cells[k])).norm() < 1e-12);
  }
  REQUIRE(r.total_area == Approx(0.81 * full.width * full.height).epsilon(1e-12));
  REQUIRE(gouge::sample::validation_problem(small).empty());
}

TEST_CASE("bad options are refused with a message naming them") {
  using Catch::Matchers::Contains;
  SampleOptions o;
  o.nx = 2;
  REQUIRE_THROWS_WITH(generate(o), Contains("nx must be at least 3"));
  o = {}, o.ny = -5;
  REQUIRE_THROWS_WITH(generate(o), Contains("ny must be at least 3"));
  for (const double bad : {0.0, -1.0, nan_d, inf_d}) {
    o = {}, o.spacing = bad;
    REQUIRE_THROWS_WITH(generate(o), Contains("spacing"));
  }
  for (const double bad : {0.99, -2.3, nan_d, inf_d}) {
    o = {}, o.lambda = bad;
    REQUIRE_THROWS_WITH(generate(o), Contains("lambda"));
  }
  o = {}, o.lambda = 1.2;  // below the ⟨λ⟩ ≈ 1.45 of the unstretched tiling: no stretch reaches it
  REQUIRE_THROWS_WITH(generate(o), Contains("not above the mean aspect ratio"));
  for (const double bad : {0.0, 1.5, -0.5, nan_d}) {
    o = {}, o.shrink = bad;
    REQUIRE_THROWS_WITH(generate(o), Contains("shrink"));
  }
  o = {}, o.orientation_deg = nan_d;
  REQUIRE_THROWS_WITH(generate(o), Contains("orientation"));
  o = {}, o.nx = 1 << 22;
  REQUIRE_THROWS_WITH(generate(o), Contains("too large"));
  REQUIRE_THROWS_AS(generate(o), std::invalid_argument);
}
