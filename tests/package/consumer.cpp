// An outside program that uses gouge through its CMake package: the kernel and the stats library.
#include <gouge/geometry/polygon.hpp>
#include <gouge/version.hpp>

#include <array>
#include <cmath>
#include <cstdio>

int main() {
  const std::array<gouge::Vec2, 4> square{{{0, 0}, {1, 0}, {1, 1}, {0, 1}}};
  const double a = gouge::geometry::area(square);
  std::printf("gouge %s: unit square area %.3f\n", gouge::version, a);
  return std::abs(a - 1.0) < 1e-15 ? 0 : 1;
}
