// Prints every field of overlap() for a fixed set of pairs, bit for bit (doubles in hex), one line
// a call: the check that a change to the kernel leaves its results unchanged. Build it on both
// commits and compare:
//   build/release/benchmarks/overlap_dump > after.txt   (and before.txt from the other build)
//   cmp before.txt after.txt
// The pairs: 100,000 random pairs of 3–12-vertex convex polygons (a third pressed face to face, the
// rest at random offsets from concentric to apart), each in both argument orders, and 10,000
// pairs of unit squares on a half-unit grid (shared edges, corners, containment, touching).
#include "../tests/geometry/pairs.hpp"

#include <gouge/geometry/overlap.hpp>

#include <bit>
#include <cstdint>
#include <cstdio>
#include <numbers>

namespace {

namespace gt = gouge::testing;
using gouge::Vec2;
using gouge::geometry::Polygon;

void put(double v) { std::printf("%016llx ", static_cast<unsigned long long>(std::bit_cast<std::uint64_t>(v))); }

void dump(const Polygon& a, const Polygon& b) {
  const auto o = gouge::geometry::overlap(a, b);
  for (const double v : {o.area, o.centroid.x(), o.centroid.y(), o.line.x(), o.line.y(), o.normal.x(), o.normal.y(), o.length}) put(v);
  std::printf("%d %u", o.n_crossings, o.flags);
  for (int k = 0; k < o.n_crossings; ++k) {
    const auto& c = o.crossings[static_cast<std::size_t>(k)];
    std::printf(" ");
    put(c.point.x());
    put(c.point.y());
    std::printf("%d", c.exit ? 1 : 0);
  }
  std::printf("\n");
}

}  // namespace

int main() {
  std::mt19937_64 rng(777);
  for (int t = 0; t < 100000; ++t) {
    const int n = gt::uniform_int(rng, 3, 12), m = gt::uniform_int(rng, 3, 12);
    const Polygon a = gt::random_convex(rng, n);
    Polygon b = gt::random_convex(rng, m);
    if (t % 3 == 0) {
      b = gt::face_contact(a, gt::uniform_int(rng, 0, n - 1), b, gt::uniform_int(rng, 0, m - 1), gt::uniform(rng, 0.0, 0.1),
                           gt::uniform(rng, -0.5, 0.5));
    } else {
      const double phi = gt::uniform(rng, 0, 2 * std::numbers::pi), r = gt::uniform(rng, 0.0, 2.2);
      b = gt::moved(b, 0, Vec2(r * std::cos(phi), r * std::sin(phi)));
    }
    dump(a, b);
    dump(b, a);
    if (t % 10 == 0) {
      const Vec2 shift(0.5 * gt::uniform_int(rng, -2, 2), 0.5 * gt::uniform_int(rng, -2, 2));
      Polygon s1, s2;
      for (const Vec2& v : {Vec2(0, 0), Vec2(1, 0), Vec2(1, 1), Vec2(0, 1)}) {
        s1.push_back(v);
        s2.push_back(v + shift);
      }
      dump(s1, s2);
    }
  }
}
