#include <gouge/geometry/box.hpp>
#include <gouge/geometry/overlap.hpp>

#include <algorithm>
#include <cmath>

namespace gouge::geometry {
namespace {

constexpr std::size_t cap = static_cast<std::size_t>(default_capacity);
constexpr int ring_cap = max_overlap_vertices;

constexpr std::uint32_t bit(OverlapFlag f) noexcept { return static_cast<std::uint32_t>(f); }

// The polygon being clipped, in coordinates relative to a local origin, stored as separate x and y
// arrays so that the distance loops vectorise. on_a[k] tells on whose boundary the edge from
// vertex k to vertex k + 1 lies: a's (1), an edge line of b (0), or both (shared: an edge of a on
// an edge line of b, the two interiors on the same side). A vertex where the owner changes from a
// to b is a P_out, from b to a a P_in. lo, hi: the bounding box of the vertices.
constexpr unsigned char owner_b = 0, owner_a = 1, owner_both = 2;

// Room for one clip of a full ring (a clip at most doubles the count) and a copy of vertex 0 after
// the last one (x[n] = x[0], y[n] = y[0]; on_a[n] is read but never used), so that the loops over
// the edges need no wrap-around; compute() refuses a ring above ring_cap vertices, which only
// non-convex input can make.
struct Ring {
  std::array<double, 2 * ring_cap + 1> x, y;
  std::array<unsigned char, 2 * ring_cap + 1> on_a;
  int n = 0;
  Vec2 lo, hi;

  void bound() noexcept {
    lo = hi = Vec2(x[0], y[0]);
    for (std::size_t k = 1; k < static_cast<std::size_t>(n); ++k) {
      lo = lo.cwiseMin(Vec2(x[k], y[k]));
      hi = hi.cwiseMax(Vec2(x[k], y[k]));
    }
  }
};

// An edge line of b: the point s, the direction e and the on-the-line tolerance of the distance
// measure d(p) = cross(e, p − s), which is positive on b's side.
struct Line {
  Vec2 s;
  Vec2 e;
  double tol;
};

// Bounding box of a vertex list (at least one vertex) and the sum of its coordinates, in one pass:
// the sum is non-finite if any coordinate is (or the coordinates are absurdly large).
inline double box_and_sum(std::span<const Vec2> p, Box& box) noexcept {
  Vec2 lo = p[0], hi = p[0], sum = p[0];
  for (std::size_t k = 1; k < p.size(); ++k) {
    sum += p[k];
    lo = lo.cwiseMin(p[k]);
    hi = hi.cwiseMax(p[k]);
  }
  box.lo = lo;
  box.hi = hi;
  return sum.x() + sum.y();
}

// True when the box [lo, hi] lies strictly on b's side of the line: then so does the ring.
bool box_inside(const Line& l, const Vec2& lo, const Vec2& hi) noexcept {
  const double x = l.e.y() >= 0 ? hi.x() : lo.x(), y = l.e.x() >= 0 ? lo.y() : hi.y();
  return l.e.x() * (y - l.s.y()) - l.e.y() * (x - l.s.x()) > l.tol;
}

// The ring's distances from a line (with d[n] = d[0]) and how many vertices are inside (d > tol)
// and outside.
struct Side {
  std::array<double, 2 * ring_cap + 1> d;
  int in, out;
};

void side(const Ring& r, const Line& l, Side& sd) noexcept {
  int in = 0, out = 0;
  for (std::size_t k = 0; k < static_cast<std::size_t>(r.n); ++k) {
    const double d = l.e.x() * (r.y[k] - l.s.y()) - l.e.y() * (r.x[k] - l.s.x());
    sd.d[k] = d;
    in += d > l.tol ? 1 : 0;
    out += d < -l.tol ? 1 : 0;
  }
  sd.d[static_cast<std::size_t>(r.n)] = sd.d[0];
  sd.in = in;
  sd.out = out;
}

// Marks the ring's edges of a that lie on the line as shared; true if there is one.
bool mark_shared(Ring& r, const Side& sd, double tol) noexcept {
  bool any = false;
  for (int k = 0; k < r.n; ++k) {
    const auto ku = static_cast<std::size_t>(k), kn = static_cast<std::size_t>(k + 1 == r.n ? 0 : k + 1);
    if (std::abs(sd.d[ku]) <= tol && std::abs(sd.d[kn]) <= tol) {
      any = true;
      if (r.on_a[ku] == owner_a) r.on_a[ku] = owner_both;
    }
  }
  return any;
}

// Clips `in` by b's side of a line, given the vertices' distances, into `out` (at most 2·in.n
// vertices).
void clip(const Ring& in, const Side& sd, double tol, Ring& out, bool& collinear) noexcept {
  std::size_t w = 0;
  const auto emit = [&](double x, double y, unsigned char on_a) {
    out.x[w] = x;
    out.y[w] = y;
    out.on_a[w++] = on_a;
  };
  const auto n = static_cast<std::size_t>(in.n);
  // The current vertex k (xc, yc, its distance dc and owner oc) is carried over from the previous
  // step's next vertex.
  double xc = in.x[0], yc = in.y[0], dc = sd.d[0];
  unsigned char oc = in.on_a[0];
  for (std::size_t k = 0; k < n; ++k) {
    const std::size_t kn = k + 1;
    const double xn = in.x[kn], yn = in.y[kn], dn = sd.d[kn];
    const unsigned char on = in.on_a[kn];  // unused after the last step
    const bool next_out = dn < -tol;
    const auto crossing = [&](unsigned char on_a) {
      const double t = dc / (dc - dn);
      emit(xc + t * (xn - xc), yc + t * (yn - yc), on_a);
    };
    if (dc > tol) {  // inside: keep it; leaving? add the crossing, from which the edge follows b
      emit(xc, yc, oc);
      if (next_out) crossing(owner_b);
    } else if (dc >= -tol) {  // on the line: keep it; the edge follows b if the next is outside
      const bool next_on = dn <= tol && !next_out;  // then this edge lies on the line
      collinear = collinear || next_on;
      emit(xc, yc, next_out ? owner_b : next_on && oc == owner_a ? owner_both : oc);
    } else if (dn > tol) {  // outside, next inside: the crossing, continuing along the old edge
      crossing(oc);
    }
    xc = xn;
    yc = yn;
    dc = dn;
    oc = on;
  }
  out.n = static_cast<int>(w);
  out.x[w] = out.x[0];
  out.y[w] = out.y[0];
  out.on_a[w] = out.on_a[0];
}

// True when p comes before q in the lexicographic order of their coordinates: the canonical order
// in which a pair is computed, so that swapping the arguments gives the same overlap seen from the
// other side (S exactly negated).
bool precedes(std::span<const Vec2> p, std::span<const Vec2> q) noexcept {
  const std::size_t k = std::min(p.size(), q.size());
  for (std::size_t i = 0; i < k; ++i) {
    if (p[i].x() != q[i].x()) return p[i].x() < q[i].x();
    if (p[i].y() != q[i].y()) return p[i].y() < q[i].y();
  }
  return p.size() < q.size();
}

template <bool WithRegion>
Overlap compute(std::span<const Vec2> a_in, std::span<const Vec2> b_in, OverlapRegion* region) noexcept {
  Overlap r;
  // a is clipped by b, in the pair's canonical order; when the arguments came the other way round
  // (swapped), the result is turned to the caller's a and b at the end
  const bool swapped = precedes(b_in, a_in);
  const std::span<const Vec2> a = swapped ? b_in : a_in, b = swapped ? a_in : b_in;
  if constexpr (WithRegion) region->clear();
  const std::size_t n = a.size(), m = b.size();
  if (n < 3 || m < 3 || n > cap || m > cap) {
    r.flags = bit(OverlapFlag::bad_input);
    return r;
  }
  Box ba, bb;
  const double sum = box_and_sum(a, ba) + box_and_sum(b, bb);
  const double size = std::max(ba.extent(), bb.extent());
  if (!std::isfinite(sum) || !(size >= 1e-150 && size <= 1e150)) {
    r.flags = bit(OverlapFlag::bad_input);
    return r;
  }
  const double tol = overlap_tolerance * size;
  if (!boxes_overlap(ba, bb, tol)) return r;

  // Work relative to the centre of the boxes' intersection, so that round-off scales with the
  // overlap, not with the distance from the world origin.
  const Vec2 o = 0.5 * (ba.lo.cwiseMax(bb.lo) + ba.hi.cwiseMin(bb.hi));
  // b's edge lines, once: vertex, edge vector and on-the-line tolerance of each edge. In the same
  // pass, find the edge of b that faces a most directly (largest cosine between its outward normal
  // and the direction u from b's box centre to a's): in a face contact that is the face, and
  // clipping by it first leaves a small ring for the other edges.
  const Vec2 u = 0.5 * (ba.lo + ba.hi - bb.lo - bb.hi);
  std::size_t first = 0;
  double best_s = -1, best_q = 1;  // the best cosine² is best_s² / best_q, for best_s > 0
  std::array<Line, cap> lines;
  for (std::size_t j = 0; j < m; ++j) lines[j].s = b[j] - o;
  for (std::size_t j = 0; j < m; ++j) {
    const Vec2 e = lines[j + 1 == m ? 0 : j + 1].s - lines[j].s;
    lines[j].e = e;
    lines[j].tol = tol * (std::abs(e.x()) + std::abs(e.y()));
    const double s = e.y() * u.x() - e.x() * u.y(), q = e.squaredNorm();
    if (s > 0 && (best_s < 0 || s * s * best_q > best_s * best_s * q)) {
      first = j;
      best_s = s;
      best_q = q;
    }
  }
  Ring r0, r1;
  for (std::size_t i = 0; i < n; ++i) {
    r0.x[i] = a[i].x() - o.x();
    r0.y[i] = a[i].y() - o.y();
    r0.on_a[i] = owner_a;
  }
  r0.x[n] = r0.x[0];
  r0.y[n] = r0.y[0];
  r0.on_a[n] = owner_a;
  r0.n = static_cast<int>(n);
  r0.lo = ba.lo - o;
  r0.hi = ba.hi - o;

  // Clip a by the half-planes of b's edges. An edge with the ring strictly outside is a separating
  // axis; one with the ring outside or on it means touching; one with the ring's bounding box or
  // all its vertices inside is skipped.
  Ring* cur = &r0;
  Ring* next = &r1;
  Side sd;
  bool collinear = false;
  for (std::size_t jj = 0; jj < m; ++jj) {
    const std::size_t j = first + jj < m ? first + jj : first + jj - m;
    const Line& l = lines[j];
    if (box_inside(l, cur->lo, cur->hi)) continue;
    side(*cur, l, sd);
    if (sd.out == 0) {  // nothing to cut; on the line?
      if (sd.in < cur->n && mark_shared(*cur, sd, l.tol)) collinear = true;
      continue;
    }
    if (sd.in == 0) {
      if (sd.out == cur->n) return r;  // all strictly outside: a separating axis
      Vec2 c = Vec2::Zero();  // touching: report the common points' mean
      for (std::size_t k = 0; k < static_cast<std::size_t>(cur->n); ++k) {
        if (sd.d[k] >= -l.tol) c += Vec2(cur->x[k], cur->y[k]);
      }
      r.centroid = c / (cur->n - sd.out) + o;
      r.flags |= bit(OverlapFlag::touching);
      if (mark_shared(*cur, sd, l.tol) || collinear) r.flags |= bit(OverlapFlag::collinear);
      return r;
    }
    clip(*cur, sd, l.tol, *next, collinear);
    if (next->n > ring_cap) {  // more than convex input can make
      r.flags = bit(OverlapFlag::bad_input);
      return r;
    }
    if (jj + 1 < m) next->bound();  // the box is only needed for the next edge
    std::swap(cur, next);
  }
  if (collinear) r.flags |= bit(OverlapFlag::collinear);

  // Area, centroid and crossings in one pass, about the ring's first vertex p0 so that round-off
  // scales with the overlap's own size (an overlap far smaller than the pair stays accurate).
  const int k_n = cur->n;
  const Vec2 p0(cur->x[0], cur->y[0]);
  constexpr std::array<double, 3> weight{0.0, 1.0, 0.5};
  double a2 = 0;
  Vec2 mom = Vec2::Zero(), mean = Vec2::Zero(), s = Vec2::Zero();
  bool any_a = false, any_b = false;
  // p (vertex k) and before (the owner of the edge ending at it) are carried over from step k − 1.
  Vec2 p = Vec2::Zero();
  unsigned char before = cur->on_a[static_cast<std::size_t>(k_n - 1)];
  for (int k = 0; k < k_n; ++k) {
    const auto ku = static_cast<std::size_t>(k), kn = ku + 1;
    const Vec2 q = Vec2(cur->x[kn], cur->y[kn]) - p0;
    const double c = cross(p, q);
    a2 += c;
    mom += c * (p + q);
    mean += p;
    // S = Σ over a's edges of the edge vector (+ half of each shared edge) = Σ_k (w_{k−1} − w_k) p_k
    // with weights w = 0, 1, ½ for b, a, shared: the chains' Σ (P_out − P_in), antisymmetric even
    // when edges are shared (shared edges are half a's and half b's from either side).
    const unsigned char now = cur->on_a[ku];
    any_a = any_a || now == owner_a;
    any_b = any_b || now == owner_b;
    if (now != before) {
      const double dw = weight[before] - weight[now];
      s += dw * p;
      if (r.n_crossings < max_crossings) r.crossings[static_cast<std::size_t>(r.n_crossings++)] = {p + p0 + o, (dw > 0) != swapped};
    }
    if constexpr (WithRegion) region->push_back(p + p0 + o);
    p = q;
    before = now;
  }
  if (r.n_crossings > 2) r.flags |= bit(OverlapFlag::multiple_crossings);
  r.line = swapped ? Vec2(-s) : s;
  r.length = s.norm();
  if (!(0.5 * a2 > tol * size)) {
    r.centroid = mean / static_cast<double>(k_n) + p0 + o;
    r.flags |= bit(OverlapFlag::touching);
    return r;
  }
  r.area = 0.5 * a2;
  r.centroid = mom / (3 * a2) + p0 + o;
  if (r.area <= sliver_area * size * size) r.flags |= bit(OverlapFlag::sliver);
  if (!any_b) r.flags |= bit(swapped ? OverlapFlag::b_in_a : OverlapFlag::a_in_b);
  if (!any_a) r.flags |= bit(swapped ? OverlapFlag::a_in_b : OverlapFlag::b_in_a);
  if (r.length > vanishing_line_length * size) {
    r.normal = Vec2(r.line.y(), -r.line.x()) / r.length;
  } else {
    r.flags |= bit(OverlapFlag::vanishing_line);
  }
  return r;
}

}  // namespace

Overlap overlap(std::span<const Vec2> a, std::span<const Vec2> b) noexcept {
  return compute<false>(a, b, nullptr);
}

Overlap overlap(std::span<const Vec2> a, std::span<const Vec2> b, OverlapRegion& region) noexcept {
  return compute<true>(a, b, &region);
}

}  // namespace gouge::geometry
