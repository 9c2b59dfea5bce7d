// How often a contact's overlap keeps its combinatorial structure from one step to the next, on
// the steady sheared samples of bench_shear (docs/performance.md, "Approaches tried and rejected":
// temporal coherence of the overlap kernel).
//
//   GOUGE_BENCH_STATE=/tmp/bench-state overlap_coherence N STEPS
//
// Restores bench_shear's steady N × N state (its BM_ShearSize row writes it), steps it STEPS times
// and, after each step, calls overlap() on every contact of the step as the force loop does (boxes
// given, j's periodic image next to i). A contact's structure is its crossings, each as (edge of
// a, edge of b, entry or exit), and the vertices of a inside b and of b inside a (the overlap
// polygon's other vertices). Prints one JSON object: the contacts, the share that were contacts in
// the step before too (`persistent`), the share of those whose crossings lie on the same edge
// pairs (`same_crossings`) and whose whole structure is the same (`same_structure`), the share
// with more than two crossings, and the shares of the pairs' larger vertex count (3 to 16).
#include <gouge/boundary/shear_cell.hpp>
#include <gouge/geometry/box.hpp>
#include <gouge/geometry/overlap.hpp>
#include <gouge/io/archive.hpp>
#include <gouge/sample/sample.hpp>
#include <gouge/sim/simulation.hpp>

#include "steady_state.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <filesystem>
#include <map>
#include <string>
#include <tuple>
#include <utility>
#include <vector>

namespace {

using gouge::Vec2;
namespace geo = gouge::geometry;

// The edge of p nearest to x (the distance to the segment).
int nearest_edge(std::span<const Vec2> p, const Vec2& x) {
  int best = 0;
  double best_d = INFINITY;
  for (std::size_t k = 0; k < p.size(); ++k) {
    const Vec2 s = p[k], e = p[k + 1 == p.size() ? 0 : k + 1] - s;
    const double t = std::clamp((x - s).dot(e) / e.squaredNorm(), 0.0, 1.0);
    const double d = (s + t * e - x).norm();
    if (d < best_d) {
      best_d = d;
      best = static_cast<int>(k);
    }
  }
  return best;
}

// The indices of p's vertices that are vertices of the overlap region (to a relative 1e-9).
std::vector<int> region_vertices(std::span<const Vec2> p, const geo::OverlapRegion& region, double size) {
  std::vector<int> out;
  for (std::size_t k = 0; k < p.size(); ++k) {
    for (const Vec2& v : region) {
      if ((v - p[k]).norm() <= 1e-9 * size) {
        out.push_back(static_cast<int>(k));
        break;
      }
    }
  }
  return out;
}

}  // namespace

namespace {

int run(int n, long steps);

}  // namespace

int main(int argc, char** argv) {
  const int n = argc == 3 ? std::atoi(argv[1]) : 0;
  const long steps = argc == 3 ? std::atol(argv[2]) : 0;
  if (argc != 3 || n < 3 || steps < 1) {
    std::fprintf(stderr, "usage: GOUGE_BENCH_STATE=DIR overlap_coherence N STEPS (N >= 3, STEPS >= 1)\n");
    return 2;
  }
  try {
    return run(n, steps);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "overlap_coherence: %s\n", e.what());
    return 1;
  }
}

namespace {

int run(int n, long steps) {
  const char* dir = std::getenv("GOUGE_BENCH_STATE");
  if (dir == nullptr) {
    std::fprintf(stderr, "overlap_coherence: GOUGE_BENCH_STATE is not set\n");
    return 2;
  }
  // bench_shear's steady state (its sheared<Gear5>(n, 100000))
  gouge::sample::SampleOptions so;
  so.nx = n;
  so.ny = n;
  gouge::Simulation<gouge::DefaultLaw, gouge::Gear5> sim(gouge::sample::generate(so), gouge::bench::shear_parameters());
  const auto file = gouge::bench::state_file(dir, gouge::Gear5::name, n, 100000);
  if (!std::filesystem::exists(file)) {
    std::fprintf(stderr, "overlap_coherence: no state %s (run bench_shear's BM_ShearSize/%d first)\n", file.c_str(), n);
    return 1;
  }
  {
    gouge::io::BinaryReader r(file, gouge::bench::state_kind, 1);
    sim.serialize(r);
    r.finish();
  }
  struct PairState {
    std::vector<std::tuple<int, int, bool>> crossings;  // (edge of a, edge of b, exit), sorted
    std::vector<int> inside_a, inside_b;                // a's vertices in b, b's in a
    long step = -2;
  };
  std::map<std::pair<std::uint32_t, std::uint32_t>, PairState> state;
  long contacts = 0, persistent = 0, same_crossings = 0, same_structure = 0, multiple = 0;
  std::array<long, 17> sizes{};  // the larger vertex count of the pair
  for (long s = 0; s < steps; ++s) {
    sim.step();
    gouge::bench::for_each_contact_polygons(sim, [&](const gouge::bench::ContactPolygons& contact) {
      const geo::Polygon &a = contact.a, &b = contact.b;
      const geo::Box &ba = contact.box_a, &bb = contact.box_b;
      PairState& ps = state[{contact.i, contact.j}];
      const bool carried = ps.step == s - 1;
      const geo::Overlap plain = geo::overlap(a.vertices(), ba, b.vertices(), bb);
      geo::OverlapRegion region;
      (void)geo::overlap(a.vertices(), b.vertices(), region);
      const double size = std::max((ba.hi - ba.lo).maxCoeff(), (bb.hi - bb.lo).maxCoeff());
      ++contacts;
      if (carried) ++persistent;
      std::vector<std::tuple<int, int, bool>> cr;
      for (int k = 0; k < plain.n_crossings; ++k) {
        const auto& c = plain.crossings[static_cast<std::size_t>(k)];
        cr.emplace_back(nearest_edge(a.vertices(), c.point), nearest_edge(b.vertices(), c.point), c.exit);
      }
      std::sort(cr.begin(), cr.end());
      std::vector<int> in_a = region_vertices(a.vertices(), region, size), in_b = region_vertices(b.vertices(), region, size);
      if (carried && cr == ps.crossings) {
        ++same_crossings;
        if (in_a == ps.inside_a && in_b == ps.inside_b) ++same_structure;
      }
      ps.crossings = std::move(cr);
      ps.inside_a = std::move(in_a);
      ps.inside_b = std::move(in_b);
      ps.step = s;
      if (plain.n_crossings > 2) ++multiple;
      ++sizes[static_cast<std::size_t>(std::max(a.size(), b.size()))];
    });
  }
  const auto share = [](long x, long of) { return of > 0 ? static_cast<double>(x) / static_cast<double>(of) : 0.0; };
  std::printf("{\"n\": %d, \"steps\": %ld, \"contacts\": %ld, \"persistent\": %.6f, \"same_crossings\": %.6f, "
              "\"same_structure\": %.6f, \"multiple_crossings\": %.6f, \"larger_vertex_count\": [",
              n, steps, contacts, share(persistent, contacts), share(same_crossings, persistent),
              share(same_structure, persistent), share(multiple, contacts));
  for (std::size_t k = 3; k < sizes.size(); ++k) std::printf("%s%.6f", k > 3 ? ", " : "", share(sizes[k], contacts));
  std::printf("]}\n");
  return 0;
}

}  // namespace
