// Voronoi tiling of a jittered square lattice, exactly periodic in x, stretched by an affine map.
// The algorithm and the reasons for it are in docs/samples.md ("Algorithm").
#include <gouge/sample/sample.hpp>

#include <boost/polygon/voronoi.hpp>
#include <fmt/format.h>

#include <algorithm>
#include <climits>
#include <cmath>
#include <cstdint>
#include <map>
#include <numeric>
#include <random>
#include <stdexcept>
#include <vector>

namespace gouge::sample {
namespace {

using IntPoint = boost::polygon::point_data<int>;
using Diagram = boost::polygon::voronoi_diagram<double>;

/// Where a Voronoi site comes from: lattice seed k, shifted by `shift` periods in x, and either
/// itself (mirror 0) or its mirror image in y = 0 (mirror 1) or in y = H (mirror 2).
struct Site {
  int k;
  int shift;
  int mirror;
};

/// Union-find over the diagram's vertices, to merge vertices that Boost left a few ulps apart.
struct UnionFind {
  std::vector<std::size_t> parent;
  explicit UnionFind(std::size_t n) : parent(n) { std::iota(parent.begin(), parent.end(), std::size_t{0}); }
  std::size_t find(std::size_t i) {
    while (parent[i] != i) i = parent[i] = parent[parent[i]];
    return i;
  }
  void unite(std::size_t a, std::size_t b) {
    a = find(a), b = find(b);
    if (a != b) parent[std::max(a, b)] = std::min(a, b);
  }
};

/// Per merged vertex: the smallest and largest period shift of its sites, and whether it touches
/// a mirror site (then it lies exactly on the bottom or top face).
struct VertexClass {
  int shift_min = INT_MAX;
  int shift_max = INT_MIN;
  bool bottom = false;
  bool top = false;
};

/// Eigen-decomposition free λ of a 2×2 symmetric second-moment tensor.
double lambda_of(double jxx, double jxy, double jyy) noexcept {
  const double half_trace = 0.5 * (jxx + jyy);
  const double root = std::hypot(0.5 * (jxx - jyy), jxy);
  const double small = half_trace - root;
  return small > 0 ? std::sqrt((half_trace + root) / small) : HUGE_VAL;
}

/// The upper-triangular map U = [[a, b], [0, d]] with U Uᵀ = R(θ0) diag(s, 1/s) R(θ0)ᵀ.
struct Map {
  double a = 1, b = 0, d = 1;
};
/// Matching U Uᵀ = [[a² + b², b d], [b d, d²]] term by term gives d² = m22, b d = m12 and, as
/// det(U Uᵀ) = 1, a = 1/d. c, sn: cos θ0, sin θ0.
Map stretch_map(double s, double c, double sn) noexcept {
  const double m22 = s * sn * sn + c * c / s;
  const double m12 = (s - 1 / s) * sn * c;
  const double d = std::sqrt(m22);
  return {1 / d, m12 / d, d};
}

/// Mean λ of the cells after the map, from their second moments J (J' = U J Uᵀ since det U = 1).
double mean_lambda(const std::vector<Eigen::Matrix2d>& moments, const Map& u) noexcept {
  double sum = 0;
  for (const Eigen::Matrix2d& j : moments) {
    const double xx = u.a * u.a * j(0, 0) + 2 * u.a * u.b * j(0, 1) + u.b * u.b * j(1, 1);
    const double xy = u.d * (u.a * j(0, 1) + u.b * j(1, 1));
    const double yy = u.d * u.d * j(1, 1);
    sum += lambda_of(xx, xy, yy);
  }
  return sum / static_cast<double>(moments.size());
}

void check_options(const SampleOptions& o) {
  if (o.nx < 3) throw std::invalid_argument(fmt::format("nx must be at least 3 (got {})", o.nx));
  if (o.ny < 3) throw std::invalid_argument(fmt::format("ny must be at least 3 (got {})", o.ny));
  if (static_cast<std::int64_t>(o.nx) * o.ny > (std::int64_t{1} << 24) || std::max(o.nx, o.ny) > (1 << 21)) {
    throw std::invalid_argument(
        fmt::format("nx × ny = {} × {} is too large (at most 2^24 cells, 2^21 per side)", o.nx, o.ny));
  }
  if (!(o.spacing >= 1e-9 && o.spacing <= 1e9)) {
    throw std::invalid_argument(fmt::format(
        "spacing must be a length from 1e-9 to 1e9 m, so that areas, masses and contact times stay representable "
        "(got {:g})",
        o.spacing));
  }
  if (!(o.lambda >= 1 && o.lambda <= max_lambda)) {
    throw std::invalid_argument(fmt::format(
        "lambda must be an aspect ratio from 1 to {:g} (the stretch saturates near 5e7, and a cell of aspect ratio "
        "{:g} already spans {:g} lattice spacings) (got {:g})",
        max_lambda, max_lambda, std::sqrt(max_lambda), o.lambda));
  }
  if (!std::isfinite(o.orientation_deg)) {
    throw std::invalid_argument(fmt::format("orientation must be a finite angle in degrees (got {})", o.orientation_deg));
  }
  if (!(o.shrink > 0 && o.shrink <= 1)) {
    throw std::invalid_argument(fmt::format("shrink must be in (0, 1], 1 meaning no shrink (got {})", o.shrink));
  }
}

}  // namespace

Sample generate(const SampleOptions& o, SampleReport* report) {
  check_options(o);
  const int nx = o.nx, ny = o.ny;
  const auto n = static_cast<std::size_t>(nx) * static_cast<std::size_t>(ny);

  // Integer lattice: a cell is W = 2^(bits+1) units wide and its seed sits at an odd offset 2u + 1,
  // u uniform in [0, 2^bits): never on a face, never on a mirror of another seed. Coordinates,
  // images and mirrors stay below 2^30 in magnitude (Boost.Polygon takes 32-bit input).
  int bits = 20;
  while ((static_cast<std::int64_t>(std::max(nx + 3, ny + 2)) << (bits + 1)) > (std::int64_t{1} << 30)) --bits;
  const int w = 1 << (bits + 1);
  const int lx_int = nx * w, h_int = ny * w;

  std::mt19937_64 rng(o.seed);
  std::vector<IntPoint> points;
  std::vector<Site> sites;
  points.reserve(n + static_cast<std::size_t>(6 * ny + 8 * nx + 48));
  for (int j = 0; j < ny; ++j) {
    for (int i = 0; i < nx; ++i) {
      const auto ux = static_cast<int>(rng() >> (63 - bits));  // top `bits` + 1 bits → an odd offset below w
      const auto uy = static_cast<int>(rng() >> (63 - bits));
      points.emplace_back(i * w + (ux | 1), j * w + (uy | 1));
      sites.push_back({j * nx + i, 0, 0});
    }
  }
  // Periodic images of the three columns next to each side: a cell lies within √2 ℓ of its seed,
  // so the sites that shape it lie within 2√2 ℓ < 3 ℓ.
  for (std::size_t t = 0; t < n; ++t) {
    const int i = sites[t].k % nx;
    if (i >= nx - 3) points.emplace_back(points[t].x() - lx_int, points[t].y()), sites.push_back({sites[t].k, -1, 0});
    if (i <= 2) points.emplace_back(points[t].x() + lx_int, points[t].y()), sites.push_back({sites[t].k, +1, 0});
  }
  // Mirror images in y = 0 and y = H of the two rows next to each face: the bisector of a seed and
  // its mirror is the face itself, so the cells of the real seeds end exactly there.
  const std::size_t n_unmirrored = points.size();
  for (std::size_t t = 0; t < n_unmirrored; ++t) {
    const int j = sites[t].k / nx;
    if (j <= 1) points.emplace_back(points[t].x(), -points[t].y()), sites.push_back({sites[t].k, sites[t].shift, 1});
    if (j >= ny - 2) {
      points.emplace_back(points[t].x(), 2 * h_int - points[t].y()), sites.push_back({sites[t].k, sites[t].shift, 2});
    }
  }

  Diagram vd;
  boost::polygon::construct_voronoi(points.begin(), points.end(), &vd);
  const Diagram::vertex_type* const v_base = vd.vertices().data();
  auto vid = [v_base](const Diagram::vertex_type* v) { return static_cast<std::size_t>(v - v_base); };

  // Merge vertices Boost left within 10⁻³ integer units (≈ 5·10⁻¹⁰ ℓ) of each other: the corners
  // where four sites are cocircular (a seed, a neighbour and their mirrors) may come out as two.
  UnionFind uf(vd.vertices().size());
  for (const auto& e : vd.edges()) {
    if (e.is_finite() && std::hypot(e.vertex0()->x() - e.vertex1()->x(), e.vertex0()->y() - e.vertex1()->y()) < 1e-3) {
      uf.unite(vid(e.vertex0()), vid(e.vertex1()));
    }
  }
  std::vector<VertexClass> cls(vd.vertices().size());
  for (const auto& e : vd.edges()) {
    if (e.vertex0() == nullptr) continue;
    const Site& s = sites[e.cell()->source_index()];
    VertexClass& c = cls[uf.find(vid(e.vertex0()))];
    c.shift_min = std::min(c.shift_min, s.shift);
    c.shift_max = std::max(c.shift_max, s.shift);
    c.bottom = c.bottom || s.mirror == 1;
    c.top = c.top || s.mirror == 2;
  }

  // Each real seed's cell as a counter-clockwise list of merged vertices.
  std::vector<const Diagram::cell_type*> cell_of(n, nullptr);
  for (const auto& c : vd.cells()) {
    if (c.source_index() < n) cell_of[c.source_index()] = &c;
  }
  std::vector<std::size_t> ring, offsets{0};
  ring.reserve(7 * n);
  for (std::size_t k = 0; k < n; ++k) {
    const Diagram::edge_type* const first = cell_of[k]->incident_edge();
    const Diagram::edge_type* e = first;
    const std::size_t begin = ring.size();
    do {
      if (!e->is_finite()) throw std::logic_error(fmt::format("sample: cell {} is unbounded (internal error)", k));
      const std::size_t r = uf.find(vid(e->vertex0()));
      if (ring.size() == begin || ring.back() != r) ring.push_back(r);
      e = e->next();
    } while (e != first);
    if (ring.size() - begin > 1 && ring.back() == ring[begin]) ring.pop_back();
    const std::size_t count = ring.size() - begin;
    if (count > static_cast<std::size_t>(geometry::default_capacity)) {
      throw std::length_error(fmt::format("sample: cell {} (column {}, row {}) has {} vertices, more than "
                                          "geometry::default_capacity = {}",
                                          k, k % static_cast<std::size_t>(nx), k / static_cast<std::size_t>(nx), count,
                                          geometry::default_capacity));
    }
    offsets.push_back(ring.size());
  }

  // Periodicity: a vertex whose sites include the −Lx images is the translate of the vertex whose
  // site set is shifted by one period; identify it by that site set and take its coordinates
  // (minus Lx, exactly). Only the few vertices near x = 0 and x = Lx need keys.
  std::vector<char> keyed(cls.size(), 0);
  for (const std::size_t r : ring) {
    if (cls[r].shift_min < 0) keyed[r] = 1;
  }
  for (std::size_t r = 0; r < cls.size(); ++r) {
    if (uf.parent[r] == r && cls[r].shift_min == 0 && cls[r].shift_max > 0) keyed[r] = 1;
  }
  std::vector<std::pair<std::size_t, std::int64_t>> members;
  const auto n64 = static_cast<std::int64_t>(n);
  for (const auto& e : vd.edges()) {
    if (e.vertex0() == nullptr) continue;
    const std::size_t r = uf.find(vid(e.vertex0()));
    if (!keyed[r]) continue;
    const Site& s = sites[e.cell()->source_index()];
    members.emplace_back(r, (static_cast<std::int64_t>(s.shift - cls[r].shift_min) * 3 + s.mirror) * n64 + s.k);
  }
  std::sort(members.begin(), members.end());
  members.erase(std::unique(members.begin(), members.end()), members.end());
  std::map<std::vector<std::int64_t>, std::size_t> translates;  // key → class with shift_min 0
  std::vector<std::pair<std::size_t, std::vector<std::int64_t>>> wanted;  // class with shift_min < 0, key
  for (std::size_t a = 0; a < members.size();) {
    std::size_t b = a;
    std::vector<std::int64_t> key;
    while (b < members.size() && members[b].first == members[a].first) key.push_back(members[b++].second);
    const std::size_t r = members[a].first;
    if (cls[r].shift_min == 0) translates.emplace(std::move(key), r);
    else wanted.emplace_back(r, std::move(key));
    a = b;
  }
  std::vector<std::size_t> canonical(cls.size());
  std::iota(canonical.begin(), canonical.end(), std::size_t{0});
  for (const auto& [r, key] : wanted) {
    const auto it = translates.find(key);
    if (it == translates.end() || cls[r].shift_min != -1) {
      throw std::logic_error(fmt::format("sample: vertex near x = 0 has no periodic image (internal error)"));
    }
    canonical[r] = it->second;
  }

  // Unstretched world coordinates (metres). A face vertex lies exactly on the face.
  const double ell = o.spacing, to_m = ell / w;
  const double lx = nx * ell, h = ny * ell;
  auto pre = [&](std::size_t r) -> Vec2 {
    const std::size_t c = canonical[r];
    const auto& v = vd.vertices()[c];
    const double y = cls[c].bottom ? 0.0 : cls[c].top ? h : v.y() * to_m;
    return {v.x() * to_m + (c != r ? -lx : 0.0), y};
  };

  // Stretch: bisection on log s for the requested ⟨λ⟩ (λ = 1 means no stretch).
  double c = 1, sn = 0;
  {
    double deg = std::fmod(o.orientation_deg, 180.0);
    if (deg < 0) deg += 180.0;
    if (deg == 90.0) c = 0, sn = 1;
    else if (deg != 0.0) c = std::cos(deg * M_PI / 180.0), sn = std::sin(deg * M_PI / 180.0);
  }
  double s = 1;
  if (o.lambda != 1.0) {
    std::vector<Eigen::Matrix2d> moments(n);
    for (std::size_t k = 0; k < n; ++k) {
      geometry::Polygon p;
      for (std::size_t t = offsets[k]; t < offsets[k + 1]; ++t) p.push_back(pre(ring[t]));
      moments[k] = geometry::second_moment(p);
    }
    const double base = mean_lambda(moments, {});
    if (o.lambda <= base) {
      throw std::invalid_argument(fmt::format(
          "lambda {} is not above the mean aspect ratio {:.4f} of the unstretched tiling; ask for lambda 1 "
          "(no stretch) or a value above {:.4f}",
          o.lambda, base, base));
    }
    double lo = 1, hi = 2;
    while (mean_lambda(moments, stretch_map(hi, c, sn)) < o.lambda) {
      lo = hi, hi *= 2;
      if (hi > 1e12) throw std::invalid_argument(fmt::format("lambda {} cannot be reached by stretching", o.lambda));
    }
    for (int it = 0; it < 200 && hi / lo - 1 > 1e-14; ++it) {
      const double mid = std::sqrt(lo * hi);
      (mean_lambda(moments, stretch_map(mid, c, sn)) < o.lambda ? lo : hi) = mid;
    }
    s = 0.5 * (lo + hi);
  }
  const Map u = stretch_map(s, c, sn);

  // Final coordinates on a dyadic grid q fine enough to cost nothing (2⁻⁵⁰ of the largest
  // coordinate) and coarse enough that any coordinate ± Lx is exact.
  const double bound = (std::abs(u.a) + std::abs(u.b) + std::abs(u.d)) * (std::max(nx, ny) + 3) * ell;
  const double q = std::ldexp(1.0, std::ilogb(bound) - 50);
  auto snap = [q](double x) { return std::nearbyint(x / q) * q; };
  Sample out;
  out.width = snap(u.a * lx);
  out.height = snap(u.d * h);
  std::vector<Vec2> final_xy(cls.size(), Vec2(NAN, NAN));
  auto world = [&](std::size_t r) -> Vec2 {
    const std::size_t cr = canonical[r];
    Vec2& f = final_xy[cr];
    if (std::isnan(f.x())) {
      const Vec2 p = pre(cr);
      f = {snap(u.a * p.x() + u.b * p.y()), cls[cr].bottom ? 0.0 : cls[cr].top ? out.height : snap(u.d * p.y())};
      f.y() = std::clamp(f.y(), 0.0, out.height);
    }
    return cr == r ? f : Vec2(f.x() - out.width, f.y());
  };
  out.cells.resize(n);
  out.kinds.resize(n, Kind::bulk);
  for (std::size_t k = 0; k < n; ++k) {
    geometry::Polygon& p = out.cells[k];
    for (std::size_t t = offsets[k]; t < offsets[k + 1]; ++t) p.push_back(world(ring[t]));
    if (o.shrink != 1.0) {
      const Vec2 g = geometry::centroid(p);
      for (Vec2& v : p) v = g + o.shrink * (v - g);
    }
    const std::size_t row = k / static_cast<std::size_t>(nx);
    if (row == 0) out.kinds[k] = Kind::bottom_wall;
    if (row + 1 == static_cast<std::size_t>(ny)) out.kinds[k] = Kind::top_wall;
  }
  if (report != nullptr) {
    *report = measure(out);
    report->stretch = s;
    report->map_a = u.a, report->map_b = u.b, report->map_d = u.d;
    report->seeds.resize(n);
    for (std::size_t k = 0; k < n; ++k) {
      const double x = points[k].x() * to_m, y = points[k].y() * to_m;
      report->seeds[k] = {u.a * x + u.b * y, u.d * y};
    }
  }
  return out;
}

}  // namespace gouge::sample
