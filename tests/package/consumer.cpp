// An outside program that uses gouge through its CMake package: the kernel and the stats library.
#include <gouge/geometry/overlap.hpp>
#include <gouge/geometry/polygon.hpp>
#include <gouge/version.hpp>

#include <array>
#include <cmath>
#include <cstdio>

int main() {
  const std::array<gouge::Vec2, 4> square{{{0, 0}, {1, 0}, {1, 1}, {0, 1}}};
  const double a = gouge::geometry::area(square);
  // The same square moved up by 0.9 and right by 0.5: overlap 0.5 × 0.1, normal +y (from a into b).
  const std::array<gouge::Vec2, 4> moved{{{0.5, 0.9}, {1.5, 0.9}, {1.5, 1.9}, {0.5, 1.9}}};
  const gouge::geometry::Overlap o = gouge::geometry::overlap(square, moved);
  std::printf("gouge %s: unit square area %.3f, overlap area %.3f, normal (%.3f, %.3f)\n", gouge::version, a, o.area,
              o.normal.x(), o.normal.y());
  const bool ok = std::abs(a - 1.0) < 1e-15 && std::abs(o.area - 0.05) < 1e-15 && o.normal.y() > 0.98;
  return ok ? 0 : 1;
}
