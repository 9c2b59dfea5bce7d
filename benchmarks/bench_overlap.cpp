// overlap() against Boost.Geometry (intersection polygon, and the boundary crossing points) for
// 4, 6 and 8 vertices, face-to-face and random contacts. Each benchmark cycles through 1024
// pre-built overlapping pairs, so that no one configuration is timed alone. The branch predictor
// of this machine learns the whole cycle, as it learns a simulation's contacts, which come in the
// same order step after step; bm_overlap_unlearnt takes the same pairs in an order it cannot learn.
#define BOOST_GEOMETRY_NO_ROBUSTNESS
#include "../tests/geometry/pairs.hpp"

#include <gouge/geometry/boost_registration.hpp>
#include <gouge/geometry/overlap.hpp>

#include <benchmark/benchmark.h>
#include <boost/geometry.hpp>

#include <algorithm>
#include <array>
#include <cstdint>
#include <vector>

namespace {

namespace bg = boost::geometry;
using gouge::Vec2;
using gouge::geometry::Polygon;
namespace gt = gouge::testing;

struct Pair {
  Polygon a, b;
};

// Face contacts: regular-ish polygons, depth 1-5 % of the size, slid by up to a third of the edge.
// Random contacts: random convex polygons with centres 0.6-1.6 radii apart in a random direction.
std::vector<Pair> make_pairs(int n, bool face) {
  std::mt19937_64 rng(12345U + static_cast<unsigned>(n) * 2U + (face ? 1U : 0U));
  std::vector<Pair> pairs;
  while (pairs.size() < 1024) {
    Polygon a = gt::random_convex(rng, n), b = gt::random_convex(rng, n);
    if (face) {
      b = gt::face_contact(a, gt::uniform_int(rng, 0, n - 1), b, gt::uniform_int(rng, 0, n - 1),
                           gt::uniform(rng, 0.01, 0.05), gt::uniform(rng, -0.3, 0.3));
    } else {
      const double phi = gt::uniform(rng, 0, 6.283185307179586), r = gt::uniform(rng, 0.6, 1.6);
      b = gt::moved(b, 0, Vec2(r * std::cos(phi), r * std::sin(phi)));
    }
    if (!gouge::geometry::overlap(a, b).empty()) pairs.push_back({a, b});
  }
  return pairs;
}

void bm_overlap(benchmark::State& state, bool face) {
  const auto pairs = make_pairs(static_cast<int>(state.range(0)), face);
  std::size_t k = 0;
  for (auto _ : state) {
    const Pair& p = pairs[k++ & 1023U];
    benchmark::DoNotOptimize(gouge::geometry::overlap(p.a, p.b));
  }
}

// The same pairs in a pseudo-random order of 2^20 draws, which the branch predictor cannot learn:
// what a call costs when its branches are new (plus some cache misses, as the pairs no longer come
// in order).
void bm_overlap_unlearnt(benchmark::State& state, bool face) {
  const auto pairs = make_pairs(static_cast<int>(state.range(0)), face);
  std::vector<std::uint16_t> order(std::size_t{1} << 20);
  std::mt19937_64 rng(2026);
  for (std::uint16_t& i : order) i = static_cast<std::uint16_t>(rng() & 1023U);
  std::size_t k = 0;
  for (auto _ : state) {
    const Pair& p = pairs[order[k++ & (order.size() - 1)]];
    benchmark::DoNotOptimize(gouge::geometry::overlap(p.a, p.b));
  }
}

// overlap() given the two bounding boxes, as the simulation's contact loop calls it (it keeps a
// box per particle): the same result without the two passes that find the boxes.
void bm_overlap_boxes(benchmark::State& state, bool face) {
  const auto pairs = make_pairs(static_cast<int>(state.range(0)), face);
  std::vector<std::array<gouge::geometry::Box, 2>> boxes;
  for (const Pair& p : pairs) boxes.push_back({gouge::geometry::bounding_box(p.a), gouge::geometry::bounding_box(p.b)});
  std::size_t k = 0;
  for (auto _ : state) {
    const std::size_t i = k++ & 1023U;
    benchmark::DoNotOptimize(gouge::geometry::overlap(pairs[i].a, boxes[i][0], pairs[i].b, boxes[i][1]));
  }
}

// For scale, the reference the issue quotes: a plain Sutherland-Hodgman clip of a by every edge of b
// on stack buffers of raw doubles, area and centroid only (no tolerances, crossings, contact line
// or flags), kept out of line like overlap().
[[gnu::noinline]] gouge::geometry::Overlap plain_sutherland_hodgman(const Polygon& a, const Polygon& b) {
  constexpr std::size_t room = 2 * gouge::geometry::max_overlap_vertices + 1;
  std::array<double, room> x0, y0, x1, y1;
  std::size_t n = static_cast<std::size_t>(a.size());
  for (std::size_t i = 0; i < n; ++i) {
    x0[i] = a[static_cast<int>(i)].x();
    y0[i] = a[static_cast<int>(i)].y();
  }
  double *cx = x0.data(), *cy = y0.data(), *nx = x1.data(), *ny = y1.data();
  gouge::geometry::Overlap r;
  const auto m = static_cast<std::size_t>(b.size());
  for (std::size_t j = 0; j < m; ++j) {
    const Vec2 s = b[static_cast<int>(j)], e = b[static_cast<int>(j + 1 == m ? 0 : j + 1)] - s;
    cx[n] = cx[0];
    cy[n] = cy[0];
    std::size_t w = 0;
    double dp = e.x() * (cy[0] - s.y()) - e.y() * (cx[0] - s.x());
    for (std::size_t k = 0; k < n; ++k) {
      const double dq = e.x() * (cy[k + 1] - s.y()) - e.y() * (cx[k + 1] - s.x());
      if (dp >= 0) {
        nx[w] = cx[k];
        ny[w++] = cy[k];
      }
      if ((dp >= 0) != (dq >= 0)) {
        const double t = dp / (dp - dq);
        nx[w] = cx[k] + t * (cx[k + 1] - cx[k]);
        ny[w++] = cy[k] + t * (cy[k + 1] - cy[k]);
      }
      dp = dq;
    }
    n = w;
    std::swap(cx, nx);
    std::swap(cy, ny);
    if (n == 0) return r;
  }
  cx[n] = cx[0];
  cy[n] = cy[0];
  double a2 = 0, mx = 0, my = 0;
  for (std::size_t k = 0; k < n; ++k) {
    const double c = cx[k] * cy[k + 1] - cy[k] * cx[k + 1];
    a2 += c;
    mx += c * (cx[k] + cx[k + 1]);
    my += c * (cy[k] + cy[k + 1]);
  }
  r.area = 0.5 * a2;
  r.centroid = Vec2(mx, my) / (3 * a2);
  return r;
}

void bm_plain_clip(benchmark::State& state, bool face) {
  const auto pairs = make_pairs(static_cast<int>(state.range(0)), face);
  std::size_t k = 0;
  for (auto _ : state) {
    const Pair& p = pairs[k++ & 1023U];
    benchmark::DoNotOptimize(plain_sutherland_hodgman(p.a, p.b));
  }
}

void bm_boost_area(benchmark::State& state, bool face) {
  const auto pairs = make_pairs(static_cast<int>(state.range(0)), face);
  using BPolygon = bg::model::polygon<Vec2, false, false>;
  std::vector<BPolygon> out;
  std::size_t k = 0;
  for (auto _ : state) {
    const Pair& p = pairs[k++ & 1023U];
    out.clear();
    bg::intersection(p.a, p.b, out);
    double area = 0;
    Vec2 c = Vec2::Zero();
    for (const auto& q : out) {
      area += bg::area(q);
      bg::centroid(q, c);
    }
    benchmark::DoNotOptimize(area);
    benchmark::DoNotOptimize(c);
  }
}

void bm_boost_crossings(benchmark::State& state, bool face) {
  const auto pairs = make_pairs(static_cast<int>(state.range(0)), face);
  using Line = bg::model::linestring<Vec2>;
  const auto closed = [](const Polygon& p) {
    Line l(p.begin(), p.end());
    l.push_back(p[0]);
    return l;
  };
  std::vector<Line> la, lb;
  for (const Pair& p : pairs) {
    la.push_back(closed(p.a));
    lb.push_back(closed(p.b));
  }
  std::vector<Vec2> points;
  std::size_t k = 0;
  for (auto _ : state) {
    const std::size_t i = k++ & 1023U;
    points.clear();
    bg::intersection(la[i], lb[i], points);
    benchmark::DoNotOptimize(points.data());
  }
}

}  // namespace

BENCHMARK_CAPTURE(bm_overlap, face, true)->Arg(4)->Arg(6)->Arg(8);
BENCHMARK_CAPTURE(bm_overlap, random, false)->Arg(4)->Arg(6)->Arg(8);
BENCHMARK_CAPTURE(bm_overlap_unlearnt, face, true)->Arg(4)->Arg(6)->Arg(8);
BENCHMARK_CAPTURE(bm_overlap_unlearnt, random, false)->Arg(4)->Arg(6)->Arg(8);
BENCHMARK_CAPTURE(bm_overlap_boxes, face, true)->Arg(4)->Arg(6)->Arg(8);
BENCHMARK_CAPTURE(bm_overlap_boxes, random, false)->Arg(4)->Arg(6)->Arg(8);
BENCHMARK_CAPTURE(bm_plain_clip, face, true)->Arg(4)->Arg(6)->Arg(8);
BENCHMARK_CAPTURE(bm_plain_clip, random, false)->Arg(4)->Arg(6)->Arg(8);
BENCHMARK_CAPTURE(bm_boost_area, face, true)->Arg(4)->Arg(6)->Arg(8);
BENCHMARK_CAPTURE(bm_boost_area, random, false)->Arg(4)->Arg(6)->Arg(8);
BENCHMARK_CAPTURE(bm_boost_crossings, face, true)->Arg(4)->Arg(6)->Arg(8);
BENCHMARK_CAPTURE(bm_boost_crossings, random, false)->Arg(4)->Arg(6)->Arg(8);
