// libFuzzer target: two convex polygons from the fuzz bytes, overlap() checked against
// Boost.Geometry and the kernel's invariants (finite output, area ≤ the smaller polygon,
// antisymmetry, the region's area). Any violation aborts with a message.
//
// Bytes: [mode][n][m] then the vertices. Mode bit 0: integer grid (exact shared edges, collinear
// edges, touching corners are frequent) or fine coordinates; bits 1-3: scale 10^(k-3).
// Each polygon is the convex hull of its points, so the input is always convex and CCW.
#define BOOST_GEOMETRY_NO_ROBUSTNESS
#include <gouge/geometry/boost_registration.hpp>
#include <gouge/geometry/overlap.hpp>
#include <gouge/geometry/polygon.hpp>

#include <boost/geometry.hpp>
#include <boost/multiprecision/cpp_int.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <limits>
#include <vector>

namespace {

using gouge::Vec2;
using gouge::geometry::Overlap;
using gouge::geometry::OverlapFlag;
using gouge::geometry::Polygon;
namespace bg = boost::geometry;
namespace geo = gouge::geometry;

struct Bytes {
  const std::uint8_t* p;
  std::size_t n;
  std::uint32_t take(int k) {
    std::uint32_t v = 0;
    for (int i = 0; i < k; ++i) {
      v = (v << 8) | (n > 0 ? *p : 0U);
      if (n > 0) ++p, --n;
    }
    return v;
  }
};

// Convex hull (Andrew's monotone chain), counter-clockwise, without collinear points.
std::vector<Vec2> hull(std::vector<Vec2> pts) {
  std::sort(pts.begin(), pts.end(), [](const Vec2& u, const Vec2& v) { return u.x() < v.x() || (u.x() == v.x() && u.y() < v.y()); });
  pts.erase(std::unique(pts.begin(), pts.end()), pts.end());
  if (pts.size() < 3) return {};
  std::vector<Vec2> h(2 * pts.size());
  std::size_t k = 0;
  for (int pass = 0; pass < 2; ++pass) {
    const std::size_t start = k;
    for (const Vec2& v : pts) {
      while (k >= start + 2 && gouge::cross(h[k - 1] - h[k - 2], v - h[k - 2]) <= 0) --k;
      h[k++] = v;
    }
    --k;  // the last point is the first of the other chain
    std::reverse(pts.begin(), pts.end());
  }
  h.resize(k);
  return h;
}

// Area of a ∩ b in exact rational arithmetic (Sutherland–Hodgman on cpp_rational), the arbiter
// when Boost.Geometry and overlap() disagree.
double exact_overlap_area(const Polygon& a, const Polygon& b) {
  using Q = boost::multiprecision::cpp_rational;
  struct P { Q x, y; };
  std::vector<P> ring;
  for (const Vec2& v : a) ring.push_back({Q(v.x()), Q(v.y())});
  for (int k = 0; k < b.size() && !ring.empty(); ++k) {
    const Vec2& s0 = b[k];
    const Vec2& s1 = b[(k + 1) % b.size()];
    const Q sx(s0.x()), sy(s0.y()), ex = Q(s1.x()) - sx, ey = Q(s1.y()) - sy;
    const auto dist = [&](const P& p) { return Q(ex * (p.y - sy) - ey * (p.x - sx)); };
    std::vector<P> out;
    for (std::size_t i = 0; i < ring.size(); ++i) {
      const P& p = ring[i];
      const P& q = ring[(i + 1) % ring.size()];
      const Q dp = dist(p), dq = dist(q);
      if (dp >= 0) out.push_back(p);
      if ((dp > 0 && dq < 0) || (dp < 0 && dq > 0)) {
        const Q t = dp / (dp - dq);
        out.push_back({Q(p.x + t * (q.x - p.x)), Q(p.y + t * (q.y - p.y))});
      }
    }
    ring = std::move(out);
  }
  if (ring.size() < 3) return 0;
  Q twice = 0;
  for (std::size_t i = 0; i < ring.size(); ++i) {
    const P& p = ring[i];
    const P& q = ring[(i + 1) % ring.size()];
    twice += p.x * q.y - q.x * p.y;
  }
  return static_cast<double>(twice / 2);
}

[[noreturn]] void fail(const char* what, const Polygon& a, const Polygon& b, const Overlap& o) {
  std::fprintf(stderr, "fuzz_overlap: %s\n  area %.17g flags %u crossings %d\n", what, o.area, o.flags, o.n_crossings);
  for (const Polygon* p : {&a, &b}) {
    std::fprintf(stderr, "  polygon:");
    for (const Vec2& v : *p) std::fprintf(stderr, " (%.17g, %.17g)", v.x(), v.y());
    std::fprintf(stderr, "\n");
  }
  std::abort();
}

// Flags of overlap(b, a) as overlap(a, b) reports them: a_in_b and b_in_a trade places.
std::uint32_t swap_ab(std::uint32_t f) {
  const auto a_in_b = static_cast<std::uint32_t>(OverlapFlag::a_in_b), b_in_a = static_cast<std::uint32_t>(OverlapFlag::b_in_a);
  return (f & ~(a_in_b | b_in_a)) | ((f & a_in_b) != 0 ? b_in_a : 0U) | ((f & b_in_a) != 0 ? a_in_b : 0U);
}

bool finite(const Overlap& o) {
  bool ok = std::isfinite(o.area) && o.centroid.allFinite() && o.line.allFinite() && o.normal.allFinite() &&
            std::isfinite(o.length) && o.n_crossings >= 0 && o.n_crossings <= geo::max_crossings;
  for (int k = 0; k < o.n_crossings; ++k) ok = ok && o.crossings[static_cast<std::size_t>(k)].point.allFinite();
  return ok;
}

}  // namespace

/// Bit-for-bit equality of two results (every field, the used crossings included).
static bool same(const Overlap& x, const Overlap& y) {
  if (x.area != y.area || x.centroid != y.centroid || x.line != y.line || x.normal != y.normal ||
      x.length != y.length || x.n_crossings != y.n_crossings || x.flags != y.flags)
    return false;
  for (int k = 0; k < x.n_crossings && k < static_cast<int>(x.crossings.size()); ++k) {
    const auto i = static_cast<std::size_t>(k);
    if (x.crossings[i].point != y.crossings[i].point || x.crossings[i].exit != y.crossings[i].exit) return false;
  }
  return true;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t n_bytes) {
  Bytes in{data, n_bytes};
  const std::uint32_t mode = in.take(1);
  const bool grid = (mode & 1U) != 0;
  const double scale = std::pow(10.0, static_cast<double>((mode >> 1) & 7U) - 3.0);
  Polygon poly[2];
  for (Polygon& p : poly) {
    const int count = 3 + static_cast<int>(in.take(1) % 14);
    std::vector<Vec2> pts;
    for (int k = 0; k < count; ++k) {
      const double x = grid ? static_cast<double>(in.take(1) % 16) : static_cast<double>(in.take(3)) / 0x1p24 * 16;
      const double y = grid ? static_cast<double>(in.take(1) % 16) : static_cast<double>(in.take(3)) / 0x1p24 * 16;
      pts.emplace_back(x, y);  // exact binary fractions: the hull's orientation tests are exact
    }
    std::vector<Vec2> h = hull(pts);
    if (h.size() < 3 || h.size() > static_cast<std::size_t>(geo::default_capacity)) return 0;
    for (Vec2& v : h) v *= scale;
    p = Polygon(h);
  }
  const Polygon& a = poly[0];
  const Polygon& b = poly[1];
  const double size = 16 * scale, area_a = geo::area(a), area_b = geo::area(b);

  geo::OverlapRegion region;
  const Overlap o = geo::overlap(a, b, region), r = geo::overlap(b, a);
  if (!finite(o) || !finite(r)) fail("non-finite result", a, b, o);
  if (o.has(OverlapFlag::bad_input)) fail("valid input flagged bad", a, b, o);
  if (o.area < 0 || o.area > std::min(area_a, area_b) * (1 + 1e-12) + 1e-12 * size * size) fail("area above the smaller polygon", a, b, o);
  if (!o.empty() && std::abs(geo::area(region) - o.area) > 1e-12 * size * size) fail("region area differs", a, b, o);
  if (!o.empty() && (o.length > 0) != (o.normal.norm() > 0.5) && !o.has(OverlapFlag::vanishing_line)) fail("normal not unit", a, b, o);
  // What the on-the-line tolerance can move in an area (touching vs sliver).
  const double area_tol = 1e-10 * size * size;
  // Antisymmetry is exact: the pair is computed in one canonical order whichever way it is given.
  if (o.area != r.area || o.flags != swap_ab(r.flags) || o.line != -r.line || o.centroid != r.centroid)
    fail("overlap(b, a) is not overlap(a, b) seen from b", a, b, o);

  // The boxed overload that the simulation calls gives the unboxed result bit for bit, also for
  // b's periodic image (b and its box shifted in x, as the contact loop makes them).
  {
    const Overlap boxed = geo::overlap(a, geo::bounding_box(a.vertices()), b, geo::bounding_box(b.vertices()));
    if (!same(boxed, geo::overlap(a, b))) fail("overlap(a, box_a, b, box_b) differs from overlap(a, b)", a, b, o);
    const double shift = static_cast<double>(static_cast<std::int32_t>(in.take(1) % 5) - 2) * size;
    Polygon image;
    for (const Vec2& v : b.vertices()) image.push_back({v.x() - shift, v.y()});
    geo::Box box_image = geo::bounding_box(b.vertices());
    box_image.lo.x() -= shift;
    box_image.hi.x() -= shift;
    const Overlap shifted = geo::overlap(a, geo::bounding_box(a.vertices()), image.vertices(), box_image);
    if (!same(shifted, geo::overlap(a, image))) fail("boxed overlap with a shifted image differs", a, image, shifted);
  }

  // Boost.Geometry as the oracle of the area.
  std::vector<bg::model::polygon<Vec2, false, false>> out;
  try {
    bg::intersection(a, b, out);
  } catch (const std::exception&) {
    return 0;  // Boost refuses some degenerate input; nothing to compare
  }
  double ref = 0;
  for (const auto& q : out) ref += bg::area(q);
  // Without its rescaling, Boost.Geometry itself fails on some degenerate pairs (e.g. a tiny
  // polygon on the edge of a large one sharing a vertex: it returns the large one). Such an
  // oracle answer breaks area(a ∩ b) ≤ min(area(a), area(b)) and is not compared.
  if (ref > std::min(area_a, area_b) * (1 + 1e-12) + area_tol) return 0;
  // Where Boost and overlap() disagree, exact rational arithmetic decides (the hull vertices are
  // binary fractions, so the clip below is exact): Boost 1.74 without rescaling is wrong on some
  // slivers (e.g. an exact area of 7.5e-17 where Boost returns more than 1e-10 size²).
  if (std::abs(ref - o.area) > area_tol + 1e-12 * ref) {
    const double exact = exact_overlap_area(a, b);
    if (std::abs(exact - o.area) > area_tol + 1e-12 * exact) fail("area differs from the exact area", a, b, o);
  }
  return 0;
}
