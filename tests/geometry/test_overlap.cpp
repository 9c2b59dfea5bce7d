// overlap(): against Boost.Geometry on 100,000 random pairs, the contact-model identities
// (antisymmetry, δ = d for flat and d/2 for vertex contacts) and every degenerate case.
#define BOOST_GEOMETRY_NO_ROBUSTNESS
#include <gouge/geometry/boost_registration.hpp>
#include <gouge/geometry/overlap.hpp>

#include "pairs.hpp"

#include <boost/geometry.hpp>
#include <catch2/catch.hpp>

#include <cmath>
#include <limits>
#include <numbers>
#include <vector>

using gouge::Vec2;
using gouge::geometry::Overlap;
using gouge::geometry::OverlapFlag;
using gouge::geometry::Polygon;
namespace bg = boost::geometry;
namespace geo = gouge::geometry;
namespace gt = gouge::testing;

namespace {

Polygon rectangle(double x0, double y0, double x1, double y1) {
  const std::array<Vec2, 4> v{{{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}}};
  return Polygon(v);
}

bool finite(const Overlap& o) {
  bool ok = std::isfinite(o.area) && o.centroid.allFinite() && o.line.allFinite() && o.normal.allFinite() &&
            std::isfinite(o.length) && o.n_crossings >= 0 && o.n_crossings <= geo::max_crossings;
  for (int k = 0; k < o.n_crossings; ++k) ok = ok && o.crossings[static_cast<std::size_t>(k)].point.allFinite();
  return ok;
}

// Boost.Geometry's intersection: total area and centroid.
struct Oracle {
  double area = 0;
  Vec2 centroid = Vec2::Zero();
};
Oracle boost_overlap(const Polygon& a, const Polygon& b) {
  std::vector<bg::model::polygon<Vec2, false, false>> out;
  bg::intersection(a, b, out);
  Oracle o;
  Vec2 moment = Vec2::Zero();
  for (const auto& p : out) {
    const double ar = bg::area(p);
    Vec2 c;
    bg::centroid(p, c);
    o.area += ar;
    moment += ar * c;
  }
  if (o.area > 0) o.centroid = moment / o.area;
  return o;
}

// Boost.Geometry's crossing points of the two boundaries.
std::vector<Vec2> boost_crossings(const Polygon& a, const Polygon& b) {
  const auto closed = [](const Polygon& p) {
    bg::model::linestring<Vec2> l(p.begin(), p.end());
    l.push_back(p[0]);
    return l;
  };
  std::vector<Vec2> points;
  bg::intersection(closed(a), closed(b), points);
  return points;
}

}  // namespace

TEST_CASE("Boost.Geometry registration: Vec2 is a point, ConvexPolygon an open CCW ring", "[geometry][boost]") {
  const Polygon p = rectangle(0, 0, 2, 1.5);
  CHECK(bg::area(p) == Approx(3.0).epsilon(1e-15));
  CHECK(bg::within(Vec2(1, 1), p));
  CHECK_FALSE(bg::within(Vec2(3, 1), p));
  CHECK(bg::perimeter(p) == Approx(7.0).epsilon(1e-15));
  CHECK(bg::is_valid(p));
}

TEST_CASE("100,000 random pairs against Boost.Geometry: area, centroid, crossings, antisymmetry",
          "[geometry][overlap][boost]") {
  std::mt19937_64 rng(20261212);
  int compared = 0, crossings_compared = 0;
  double worst_area = 0, worst_centroid = 0, worst_anti = 0, worst_cross = 0;
  for (int t = 0; t < 100000; ++t) {
    const int n = gt::uniform_int(rng, 3, 12), m = gt::uniform_int(rng, 3, 12);
    const Polygon a = gt::random_convex(rng, n, gt::uniform(rng, 0.4, 1.0));
    Polygon b = gt::random_convex(rng, m, gt::uniform(rng, 0.4, 1.0));
    const int ia = gt::uniform_int(rng, 0, n - 1), ib = gt::uniform_int(rng, 0, m - 1);
    if (t % 2 == 0) {
      b = gt::face_contact(a, ia, b, ib, gt::uniform(rng, 0.01, 0.3), gt::uniform(rng, -0.4, 0.4));
    } else {
      b = gt::vertex_contact(a, ia, b, ib, gt::uniform(rng, 0.01, 0.3), gt::uniform(rng, 0.1, 0.9),
                             gt::uniform(rng, -0.3, 0.3));
    }
    const Overlap o = geo::overlap(a, b), r = geo::overlap(b, a);
    REQUIRE(finite(o));
    REQUIRE(finite(r));
    const Oracle ref = boost_overlap(a, b);
    const double size = 2.0;  // both polygons fit in [-1, 1]²
    if (ref.area < 1e-6) continue;  // the generators rarely make a sliver; those are tested below
    ++compared;
    worst_area = std::max(worst_area, std::abs(o.area - ref.area) / ref.area);
    worst_centroid = std::max(worst_centroid, (o.centroid - ref.centroid).norm() / size);
    worst_anti = std::max({worst_anti, (o.line + r.line).norm() / size, std::abs(o.area - r.area) / ref.area});
    // Crossing points: the same set as Boost's boundary intersection (for a fifth of the pairs).
    if (t % 5 == 0) {
      const std::vector<Vec2> ref_points = boost_crossings(a, b);
      if (static_cast<int>(ref_points.size()) == o.n_crossings) {
        ++crossings_compared;
        for (int k = 0; k < o.n_crossings; ++k) {
          double nearest = std::numeric_limits<double>::infinity();
          for (const Vec2& q : ref_points) nearest = std::min(nearest, (q - o.crossings[static_cast<std::size_t>(k)].point).norm());
          worst_cross = std::max(worst_cross, nearest / size);
        }
      } else {
        FAIL_CHECK("pair " << t << ": " << o.n_crossings << " crossings, Boost finds " << ref_points.size());
      }
    }
  }
  INFO("compared " << compared << " pairs, crossings of " << crossings_compared);
  CHECK(compared > 99000);
  CHECK(crossings_compared > 19000);
  CHECK(worst_area <= 1e-12);
  CHECK(worst_centroid <= 1e-12);
  CHECK(worst_anti == 0);  // exact: one canonical clipping order for both argument orders
  CHECK(worst_cross <= 1e-12);
}

TEST_CASE("two crossings: S = P_out − P_in, normal from a into b", "[geometry][overlap]") {
  const Polygon a = rectangle(0, 0, 1, 1), b = rectangle(0.2, 0.9, 1.2, 1.9);
  const Overlap o = geo::overlap(a, b);
  REQUIRE(o.n_crossings == 2);
  CHECK(o.flags == 0);
  CHECK(o.area == Approx(0.08).epsilon(1e-14));
  CHECK((o.centroid - Vec2(0.6, 0.95)).norm() < 1e-14);
  // a's boundary enters b on its right edge at (1, 0.9) and leaves on its top edge at (0.2, 1).
  const auto& in = o.crossings[0].exit ? o.crossings[1] : o.crossings[0];
  const auto& out = o.crossings[0].exit ? o.crossings[0] : o.crossings[1];
  CHECK((in.point - Vec2(1, 0.9)).norm() < 1e-14);
  CHECK((out.point - Vec2(0.2, 1)).norm() < 1e-14);
  CHECK((o.line - (out.point - in.point)).norm() < 1e-15);
  CHECK(o.length == Approx(std::hypot(0.8, 0.1)).epsilon(1e-14));
  CHECK((o.normal - Vec2(0.1, 0.8) / std::hypot(0.1, 0.8)).norm() < 1e-14);
  CHECK(o.normal.dot(geo::centroid(b) - geo::centroid(a)) > 0);
  // The region overload gives the same numbers and the overlap polygon itself.
  geo::OverlapRegion region;
  const Overlap o2 = geo::overlap(a, b, region);
  CHECK(o2.area == o.area);
  CHECK(region.size() == 4);
  CHECK(geo::area(region) == Approx(o.area).epsilon(1e-14));
}

TEST_CASE("flat contact: δ = a/|S| is the depth d", "[geometry][overlap][depth]") {
  // Rectangles face to face, b shifted by half a width: overlap w × d, S = (−w, d) exactly,
  // so δ = d w / √(w² + d²) = d (1 + O(d²/w²)).
  for (double d : {1e-6, 1e-4, 1e-3, 0.01, 0.05}) {
    const double w = 0.5;
    const Overlap o = geo::overlap(rectangle(0, 0, 1, 1), rectangle(0.5, 1 - d, 1.5, 2 - d));
    CAPTURE(d);
    CHECK(o.area == Approx(w * d).epsilon(1e-9));
    CHECK(o.depth() == Approx(d * w / std::hypot(w, d)).epsilon(1e-9));
    CHECK(std::abs(o.depth() - d) <= d * d * d / (w * w) + 1e-9 * d);  // + round-off of 1 − d
  }
  // Random polygons pressed face to face by a depth well below their edges: δ → d.
  std::mt19937_64 rng(7);
  for (int t = 0; t < 2000; ++t) {
    const int n = gt::uniform_int(rng, 3, 12);
    const Polygon a = gt::random_convex(rng, n), b0 = gt::random_convex(rng, n);
    const Polygon b = gt::face_contact(a, 0, b0, 0, 1e-7, 0.0);
    const Overlap o = geo::overlap(a, b);
    REQUIRE_FALSE(o.empty());
    CHECK(o.depth() == Approx(1e-7).epsilon(1e-5));  // trapezoid: relative corrections O(d/edge)
  }
}

TEST_CASE("vertex in an edge: δ = a/|S| is half the depth, for any vertex angle and tilt",
          "[geometry][overlap][depth]") {
  // a = d² (tan β1 + tan β2)/2 and |S| = d (tan β1 + tan β2) for the two half-angles of the
  // vertex measured from the edge normal: δ = d/2 exactly while the overlap is a triangle.
  std::mt19937_64 rng(11);
  int triangles = 0;
  for (int t = 0; t < 5000; ++t) {
    const int n = gt::uniform_int(rng, 3, 12), m = gt::uniform_int(rng, 3, 12);
    const Polygon a = gt::random_convex(rng, n), b0 = gt::random_convex(rng, m);
    const int ib = gt::uniform_int(rng, 0, m - 1);
    const double d = gt::uniform(rng, 1e-6, 1e-3), tilt = gt::uniform(rng, -0.2, 0.2);
    // Half-angles of b's vertex from the edge normal: keep both below 75° so that the overlap is
    // the small triangle (a flatter vertex would lie along a's edge).
    const Vec2 u = b0[(ib + m - 1) % m] - b0[ib], v = b0[(ib + 1) % m] - b0[ib];
    const double alpha = std::acos(u.normalized().dot(v.normalized()));
    if (alpha / 2 + std::abs(tilt) > 75 * std::numbers::pi / 180) continue;
    const Polygon b = gt::vertex_contact(a, gt::uniform_int(rng, 0, n - 1), b0, ib, d, gt::uniform(rng, 0.3, 0.7), tilt);
    geo::OverlapRegion region;
    const Overlap o = geo::overlap(a, b, region);
    REQUIRE(region.size() == 3);
    REQUIRE(o.n_crossings == 2);
    ++triangles;
    CAPTURE(d, o.depth() / (d / 2) - 1, o.area * 1e12, alpha, tilt);
    CHECK(o.depth() == Approx(d / 2).epsilon(1e-8).margin(1e-13));  // round-off ~1e-13 × size
    CHECK(o.normal.dot(geo::centroid(b) - geo::centroid(a)) > 0);
  }
  CHECK(triangles > 3000);
}

TEST_CASE("touching polygons: zero area, flagged, no NaN", "[geometry][overlap][degenerate]") {
  SECTION("sharing an edge, as in the packed tiling") {
    const Overlap o = geo::overlap(rectangle(0, 0, 1, 1), rectangle(1, 0, 2, 1));
    CHECK(o.empty());
    CHECK(o.area == 0);
    CHECK(o.has(OverlapFlag::touching));
    CHECK(o.has(OverlapFlag::collinear));
    CHECK(finite(o));
    CHECK((o.centroid - Vec2(1, 0.5)).norm() < 1e-15);
  }
  SECTION("sharing part of an edge, with round-off below the tolerance") {
    const Polygon a = gt::moved(rectangle(0, 0, 1, 1), 0.3, Vec2(5, 5));
    const Polygon b = gt::moved(rectangle(1, 0.4, 2.1, 1.7), 0.3, Vec2(5, 5));
    const Overlap o = geo::overlap(a, b), r = geo::overlap(b, a);
    CHECK(o.empty());
    CHECK(r.empty());
    CHECK(o.has(OverlapFlag::touching));
    CHECK(r.has(OverlapFlag::touching));
    CHECK(finite(o));
  }
  SECTION("a corner on an edge") {
    const std::array<Vec2, 3> tri{{{0.5, 1}, {1, 2}, {0, 2}}};
    const Overlap o = geo::overlap(rectangle(0, 0, 1, 1), tri);
    CHECK(o.empty());
    CHECK(o.has(OverlapFlag::touching));
    CHECK_FALSE(o.has(OverlapFlag::collinear));
    CHECK((o.centroid - Vec2(0.5, 1)).norm() < 1e-15);
  }
  SECTION("corner to corner") {
    const Overlap o = geo::overlap(rectangle(0, 0, 1, 1), rectangle(1, 1, 2, 2));
    CHECK(o.empty());
    CHECK(o.has(OverlapFlag::touching));
    CHECK(finite(o));
  }
  SECTION("separated: empty and no flag") {
    const Overlap o = geo::overlap(rectangle(0, 0, 1, 1), rectangle(1.5, 0, 2, 1));
    CHECK(o.empty());
    CHECK(o.flags == 0);
    const std::array<Vec2, 3> t1{{{0, 0}, {1, 0}, {0, 1}}}, t2{{{0.9, 0.9}, {1.5, 0.6}, {1.2, 1.5}}};
    CHECK(geo::overlap(t1, t2).flags == 0);  // separated by an edge of a only
    CHECK(geo::overlap(t2, t1).flags == 0);
    CHECK(geo::overlap(t1, t2).empty());
  }
}

TEST_CASE("collinear edges with overlap: area, contact line across the overlap", "[geometry][overlap][degenerate]") {
  // a = [0,2]×[0,1], b = [1,3]×[0,1]: bottoms and tops on the same lines.
  const Overlap o = geo::overlap(rectangle(0, 0, 2, 1), rectangle(1, 0, 3, 1));
  CHECK(o.area == Approx(1.0).epsilon(1e-15));
  CHECK(o.has(OverlapFlag::collinear));
  CHECK_FALSE(o.has(OverlapFlag::touching));
  // The shared bottom and top count half for each polygon; the four ends of the shared segments
  // are listed as crossings; S = (0, 1), from (1, 0) where b's edge starts to (1, 1).
  CHECK(o.n_crossings == 4);
  CHECK(o.has(OverlapFlag::multiple_crossings));
  CHECK((o.line - Vec2(0, 1)).norm() < 1e-15);
  CHECK((o.normal - Vec2(1, 0)).norm() < 1e-15);
  CHECK(o.depth() == Approx(1.0));
  const Overlap r = geo::overlap(rectangle(1, 0, 3, 1), rectangle(0, 0, 2, 1));
  CHECK((o.line + r.line).norm() < 1e-15);
}

TEST_CASE("an edge shared in the same direction: S stays antisymmetric", "[geometry][overlap][degenerate]") {
  // Found by the fuzzer: both triangles have the diagonal (15000, 15000) → (0, 0) as an edge.
  const std::array<Vec2, 3> a{{{0, 0}, {15000, 12000}, {15000, 15000}}}, b{{{0, 0}, {11000, 0}, {15000, 15000}}};
  const Overlap o = geo::overlap(a, b), r = geo::overlap(b, a);
  CHECK(o.has(OverlapFlag::collinear));
  CHECK(o.area == Approx(r.area).epsilon(1e-15));
  CHECK((o.line + r.line).norm() < 1e-9);
  // The crossing of a's first edge with b's second: on both boundaries.
  const Vec2 x = 11000.0 / 11800 * Vec2(15000, 12000);  // (15000s, 12000s) = (11000 + 4000t, 15000t)
  CHECK(o.area == Approx(0.5 * std::abs(gouge::cross(x, Vec2(15000, 15000)))).epsilon(1e-14));
}

TEST_CASE("slivers: correct, flagged, and the normal is still defined", "[geometry][overlap][degenerate]") {
  for (double d : {1e-12, 1e-11, 3e-6}) {
    const Overlap o = geo::overlap(rectangle(0, 0, 1, 1), rectangle(0.25, 1 - d, 1.25, 2 - d));
    CAPTURE(d);
    CHECK(o.area == Approx(0.75 * d).epsilon(1e-3));
    CHECK(o.has(OverlapFlag::sliver) == (0.75 * d <= geo::sliver_area * 4));  // L = 2 here
    CHECK_FALSE(o.has(OverlapFlag::touching));
    CHECK((o.normal - Vec2(d, 0.75) / std::hypot(d, 0.75)).norm() < 1e-9);  // S = (−0.75, d)
    CHECK(o.depth() == Approx(d).epsilon(1e-3));
  }
  // Below the tolerance (overlap_tolerance · L) it counts as touching.
  const Overlap t = geo::overlap(rectangle(0, 0, 1, 1), rectangle(0.25, 1 - 1e-14, 1.25, 2));
  CHECK(t.empty());
  CHECK(t.has(OverlapFlag::touching));
}

TEST_CASE("containment: a in b, b in a, identical polygons", "[geometry][overlap][degenerate]") {
  const Polygon big = rectangle(0, 0, 4, 4), small = gt::moved(rectangle(-0.5, -0.5, 0.5, 0.5), 0.4, Vec2(2, 2));
  const Overlap ab = geo::overlap(small, big), ba = geo::overlap(big, small);
  CHECK(ab.area == Approx(1.0).epsilon(1e-14));
  CHECK(ba.area == Approx(1.0).epsilon(1e-14));
  CHECK((ab.centroid - Vec2(2, 2)).norm() < 1e-14);
  CHECK(ab.has(OverlapFlag::a_in_b));
  CHECK(ba.has(OverlapFlag::b_in_a));
  CHECK(ab.n_crossings == 0);
  CHECK(ab.has(OverlapFlag::vanishing_line));
  CHECK(ab.normal == Vec2::Zero());  // left for the caller's fallback
  CHECK(finite(ab));
  CHECK(finite(ba));

  const Overlap same = geo::overlap(big, big);
  CHECK(same.area == Approx(16.0).epsilon(1e-15));
  CHECK(same.has(OverlapFlag::collinear));
  CHECK(same.has(OverlapFlag::vanishing_line));
  CHECK((same.has(OverlapFlag::a_in_b) || same.has(OverlapFlag::b_in_a)));
  // Inside, sharing one edge.
  const Overlap edge = geo::overlap(rectangle(0, 0, 1, 1), rectangle(0, 0, 3, 3));
  CHECK(edge.area == Approx(1.0));
  CHECK(edge.has(OverlapFlag::a_in_b));
  CHECK(edge.has(OverlapFlag::collinear));
}

TEST_CASE("more than two crossings: square and the same square turned 45°", "[geometry][overlap][degenerate]") {
  const Polygon sq = rectangle(-0.5, -0.5, 0.5, 0.5), turned = gt::moved(sq, std::numbers::pi / 4, Vec2::Zero());
  const Overlap o = geo::overlap(sq, turned);
  CHECK(o.n_crossings == 8);
  CHECK(o.has(OverlapFlag::multiple_crossings));
  CHECK(o.area == Approx(2 * (std::numbers::sqrt2 - 1)).epsilon(1e-14));  // regular octagon, inradius 1/2
  CHECK(o.centroid.norm() < 1e-15);
  CHECK(o.has(OverlapFlag::vanishing_line));  // the four chains cancel
  CHECK(finite(o));
  int exits = 0;
  for (int k = 0; k < o.n_crossings; ++k) exits += o.crossings[static_cast<std::size_t>(k)].exit ? 1 : 0;
  CHECK(exits == 4);
  // Shifted: still 8 crossings, S no longer vanishes, points from a towards b, and S(a,b) = −S(b,a).
  const Polygon shifted = gt::moved(turned, 0, Vec2(0.05, 0.02));
  const Overlap s = geo::overlap(sq, shifted), r = geo::overlap(shifted, sq);
  CHECK(s.n_crossings == 8);
  CHECK_FALSE(s.has(OverlapFlag::vanishing_line));
  CHECK((s.line + r.line).norm() < 1e-15);
  CHECK(s.normal.dot(Vec2(0.05, 0.02)) > 0);
}

TEST_CASE("scale invariance of the tolerances", "[geometry][overlap][degenerate]") {
  for (double scale : {1e-9, 1e-3, 1.0, 1e4, 1e9}) {
    const auto sc = [&](const Polygon& p) {
      Polygon q;
      for (const Vec2& v : p) q.push_back(scale * v + Vec2(3 * scale, -7 * scale));
      return q;
    };
    CAPTURE(scale);
    const Overlap touch = geo::overlap(sc(rectangle(0, 0, 1, 1)), sc(rectangle(1, 0, 2, 1)));
    CHECK(touch.has(OverlapFlag::touching));
    CHECK(touch.has(OverlapFlag::collinear));
    const Overlap o = geo::overlap(sc(rectangle(0, 0, 1, 1)), sc(rectangle(0.2, 0.9, 1.2, 1.9)));
    CHECK(o.area == Approx(0.08 * scale * scale).epsilon(1e-12));
    CHECK(o.flags == 0);
  }
}

TEST_CASE("bad input: flagged, empty, never NaN", "[geometry][overlap][degenerate]") {
  const Polygon sq = rectangle(0, 0, 1, 1);
  const std::array<Vec2, 2> two{{{0, 0}, {1, 1}}};
  CHECK(geo::overlap(sq, two).has(OverlapFlag::bad_input));
  CHECK(geo::overlap(two, sq).has(OverlapFlag::bad_input));
  std::vector<Vec2> many;
  for (int k = 0; k < geo::default_capacity + 1; ++k) {
    const double t = 2 * std::numbers::pi * k / (geo::default_capacity + 1);
    many.emplace_back(std::cos(t), std::sin(t));
  }
  CHECK(geo::overlap(sq, many).has(OverlapFlag::bad_input));
  for (double bad : {std::nan(""), std::numeric_limits<double>::infinity(), 1e200}) {
    Polygon p = sq;
    p[2] = Vec2(bad, 1);
    const Overlap o = geo::overlap(p, sq);
    CHECK(o.has(OverlapFlag::bad_input));
    CHECK(o.empty());
    CHECK(finite(o));
  }
  // Non-convex or clockwise vertex lists are outside the contract, but give finite results.
  std::mt19937_64 rng(3);
  for (int t = 0; t < 20000; ++t) {
    Polygon p, q;
    const int n = gt::uniform_int(rng, 3, geo::default_capacity), m = gt::uniform_int(rng, 3, geo::default_capacity);
    for (int k = 0; k < n; ++k) p.push_back(Vec2(gt::uniform(rng, -1, 1), gt::uniform(rng, -1, 1)));
    for (int k = 0; k < m; ++k) q.push_back(Vec2(gt::uniform(rng, -1, 1), gt::uniform(rng, -1, 1)));
    REQUIRE(finite(geo::overlap(p, q)));
  }
}

// overlap(b, a) is overlap(a, b) seen from b, bit for bit: area, centroid and flags equal (a_in_b
// and b_in_a swapped), S and the normal negated, the crossings the same points with entries and
// exits swapped.
namespace {
void check_swapped(std::span<const Vec2> a, std::span<const Vec2> b) {
  const Overlap ab = geo::overlap(a, b), ba = geo::overlap(b, a);
  CHECK(ab.area == ba.area);
  CHECK(ab.centroid == ba.centroid);
  CHECK(ab.line == -ba.line);
  CHECK(ab.normal == -ba.normal);
  CHECK(ab.length == ba.length);
  const auto in_b = static_cast<std::uint32_t>(OverlapFlag::a_in_b), in_a = static_cast<std::uint32_t>(OverlapFlag::b_in_a);
  CHECK((ab.flags & ~(in_a | in_b)) == (ba.flags & ~(in_a | in_b)));
  CHECK(ab.has(OverlapFlag::a_in_b) == ba.has(OverlapFlag::b_in_a));
  CHECK(ab.has(OverlapFlag::b_in_a) == ba.has(OverlapFlag::a_in_b));
  REQUIRE(ab.n_crossings == ba.n_crossings);
  for (std::size_t k = 0; k < static_cast<std::size_t>(ab.n_crossings); ++k) {
    CHECK(ab.crossings[k].point == ba.crossings[k].point);
    CHECK(ab.crossings[k].exit != ba.crossings[k].exit);
  }
}
}  // namespace

// Found by the fuzzer: a's edge (0, 0)–(9.5e-10, 0), about 6e-8 of the pair's size, lies within the
// on-the-line tolerance of b's first edge. Clipping a by b saw three crossings, clipping b by a two,
// and S(a, b) + S(b, a) was 4.8e-10 (that edge's length). Now each pair is clipped in one canonical
// order whichever way it is given, and the antisymmetry is exact.
TEST_CASE("antisymmetry of S with a sub-tolerance collinear micro-edge", "[geometry][overlap][degenerate]") {
  const std::vector<gouge::Vec2> a{{0, 0}, {9.5367431640625002e-10, 0}, {4.8095703125000002e-05, 1.4215469360351563e-05},
                                   {0.0039529409408569334, 0.0039529409408569334}, {0.0039529409408569334, 0.015999815940856935}};
  const std::vector<gouge::Vec2> b{{0, 0}, {0.0074999999999999997, 1.2397766113281251e-08},
                                   {0.015313097953796387, 0.007529296875}, {0.0039375123977661132, 0.015313342094421386}};
  check_swapped(a, b);
  const Oracle ref = boost_overlap(Polygon(std::span<const Vec2>(a)), Polygon(std::span<const Vec2>(b)));
  CHECK(geo::overlap(a, b).area == Approx(ref.area).epsilon(1e-12));
}

// Found by the fuzzer: two thin triangles crossing at a grazing angle; the two clipping orders
// found 4 and 6 crossings and |S(a, b) + S(b, a)| was 3.4e-9 of the pair's size.
TEST_CASE("antisymmetry of S for grazing thin triangles", "[geometry][overlap][degenerate]") {
  const std::vector<gouge::Vec2> a{{0, 2.8610229492187501e-09}, {1.318359375e-05, 0}, {2.5558471679687502e-07, 0.015999998092651367}};
  const std::vector<gouge::Vec2> b{{0, 0}, {0.015947997093200685, 0.015993951797485351}, {4.7683715820312501e-09, 0.015999996185302734}};
  check_swapped(a, b);
  const Oracle ref = boost_overlap(Polygon(std::span<const Vec2>(a)), Polygon(std::span<const Vec2>(b)));
  CHECK(geo::overlap(a, b).area == Approx(ref.area).epsilon(1e-9));
}

TEST_CASE("argument order: overlap(b, a) is overlap(a, b) seen from b, bit for bit", "[geometry][overlap]") {
  std::mt19937_64 rng(77);
  for (int t = 0; t < 2000; ++t) {
    const int n = gt::uniform_int(rng, 3, 12), m = gt::uniform_int(rng, 3, 12);
    const Polygon a = gt::random_convex(rng, n, gt::uniform(rng, 0.4, 1.0));
    const Polygon b = t % 2 == 0 ? gt::face_contact(a, gt::uniform_int(rng, 0, n - 1), gt::random_convex(rng, m), gt::uniform_int(rng, 0, m - 1),
                                                    gt::uniform(rng, 0.01, 0.3), gt::uniform(rng, -0.4, 0.4))
                                 : gt::vertex_contact(a, gt::uniform_int(rng, 0, n - 1), gt::random_convex(rng, m), gt::uniform_int(rng, 0, m - 1),
                                                      gt::uniform(rng, 0.01, 0.3), gt::uniform(rng, 0.1, 0.9), gt::uniform(rng, -0.3, 0.3));
    check_swapped(a, b);
  }
}

// overlap(a, box_a, b, box_b) with the exact bounding boxes is overlap(a, b) bit for bit, for
// contacts, apart pairs, shared edges, a periodic-image-like shift of both polygon and box, and
// it still refuses a non-finite box.
namespace {
void check_same(const Polygon& a, const Polygon& b) {
  const Overlap plain = geo::overlap(a, b), boxed = geo::overlap(a, geo::bounding_box(a), b, geo::bounding_box(b));
  CHECK(plain.area == boxed.area);
  CHECK(plain.centroid == boxed.centroid);
  CHECK(plain.line == boxed.line);
  CHECK(plain.normal == boxed.normal);
  CHECK(plain.length == boxed.length);
  CHECK(plain.flags == boxed.flags);
  REQUIRE(plain.n_crossings == boxed.n_crossings);
  for (std::size_t k = 0; k < static_cast<std::size_t>(plain.n_crossings); ++k) {
    CHECK(plain.crossings[k].point == boxed.crossings[k].point);
    CHECK(plain.crossings[k].exit == boxed.crossings[k].exit);
  }
}
}  // namespace

TEST_CASE("overlap with the caller's boxes: the same result bit for bit", "[geometry][overlap]") {
  std::mt19937_64 rng(78);
  for (int t = 0; t < 3000; ++t) {
    const int n = gt::uniform_int(rng, 3, 12), m = gt::uniform_int(rng, 3, 12);
    const Polygon a = gt::random_convex(rng, n, gt::uniform(rng, 0.4, 1.0));
    Polygon b = t % 3 == 0 ? gt::face_contact(a, gt::uniform_int(rng, 0, n - 1), gt::random_convex(rng, m), gt::uniform_int(rng, 0, m - 1),
                                              gt::uniform(rng, 0.0, 0.3), gt::uniform(rng, -0.4, 0.4))
                           : gt::moved(gt::random_convex(rng, m), 0, Vec2(gt::uniform(rng, -2.2, 2.2), gt::uniform(rng, -2.2, 2.2)));
    check_same(a, b);
    check_same(b, a);
    // far from the origin, as a periodic image is: vertices and boxes shifted alike
    const Vec2 far(1e3 * gt::uniform(rng, -1, 1), 0);
    check_same(gt::moved(a, 0, far), gt::moved(b, 0, far));
  }
  check_same(rectangle(0, 0, 1, 1), rectangle(1, 0, 2, 1));      // a shared edge: touching
  check_same(rectangle(0, 0, 1, 1), rectangle(0.5, 0, 1.5, 1));  // collinear edges with overlap
  check_same(rectangle(0, 0, 1, 1), rectangle(0.2, 0.2, 0.8, 0.8));  // containment
  const Polygon sq = rectangle(0, 0, 1, 1);
  geo::Box bad = geo::bounding_box(sq);
  bad.hi.x() = std::numeric_limits<double>::infinity();
  CHECK(geo::overlap(sq, bad, sq, geo::bounding_box(sq)).has(OverlapFlag::bad_input));
  bad.hi.x() = std::nan("");
  CHECK(geo::overlap(sq, geo::bounding_box(sq), sq, bad).has(OverlapFlag::bad_input));
}
