#include <gouge/geometry/box.hpp>
#include <gouge/geometry/overlap.hpp>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

namespace gouge::geometry {
namespace {

constexpr std::size_t cap = static_cast<std::size_t>(default_capacity);
constexpr int ring_cap = max_overlap_vertices;

constexpr std::uint32_t bit(OverlapFlag f) noexcept { return static_cast<std::uint32_t>(f); }

// The polygon being clipped, in coordinates relative to a local origin, each vertex one packed
// (x, y) pair, so that its distance, crossing point and box update are one vector operation each.
// on_a[k] tells on whose boundary the edge from vertex k to vertex k + 1 lies: a's (2), an edge
// line of b (0), or both (1; shared: an edge of a on an edge line of b, the two interiors on the
// same side). A vertex where the owner changes from a to b is a P_out, from b to a a P_in; the
// codes are ordered as the owners' weights in S (b 0, shared ½, a 1), so that a change to a
// smaller code is an exit. lo, hi: the bounding box of the vertices, for the skip test.
constexpr unsigned char owner_b = 0, owner_both = 1, owner_a = 2;

// What a clip saw (bits of its result): a vertex inside, one outside, an edge on the line.
constexpr unsigned seen_inside = 1, seen_outside = 2, seen_on_line = 4;

// True when a clip left nothing inside and something outside: the pair is apart or touching.
constexpr bool apart_or_touching(unsigned seen) noexcept {
  return (seen & (seen_inside | seen_outside)) == seen_outside;
}

// Room for one clip of a full ring (a clip at most doubles the count) and a copy of vertex 0 after
// the last one (p[n] = p[0]; on_a[n] is read but never used), so that the loops over the edges
// need no wrap-around; compute() refuses a ring above ring_cap vertices, which only non-convex
// input can make.
struct Ring {
  std::array<Vec2, 2 * ring_cap + 1> p;
  std::array<unsigned char, 2 * ring_cap + 1> on_a;
  int n = 0;
  Vec2 lo, hi;  // the bounding box
  // the interface clip() reads its input through (shared with PolygonSource): the vertex count,
  // a pointer to the stored vertices (clip() walks it), the vertex a stored one stands for, and the
  // owner of vertex k's outgoing edge
  [[nodiscard]] int size() const noexcept { return n; }
  [[nodiscard]] const Vec2* points() const noexcept { return p.data(); }
  [[nodiscard]] static Vec2 point(const Vec2* q) noexcept { return *q; }
  [[nodiscard]] unsigned char owner(std::size_t k) const noexcept { return on_a[k]; }
};

// The polygon a itself, relative to the local origin o, read as the first ring to clip: every
// edge is a's, and there is no copy to make.
struct PolygonSource {
  std::span<const Vec2> p;
  Vec2 o;
  [[nodiscard]] int size() const noexcept { return static_cast<int>(p.size()); }
  [[nodiscard]] const Vec2* points() const noexcept { return p.data(); }
  [[nodiscard]] Vec2 point(const Vec2* q) const noexcept { return *q - o; }
  [[nodiscard]] static unsigned char owner(std::size_t) noexcept { return owner_a; }
};

// An edge line of b: the point s, the normal v = (−e_y, e_x) of the edge vector e (pointing into
// b), the on-the-line tolerance of the distance measure d(p) = v·(p − s) = cross(e, p − s), which is
// positive on b's side, and skip_above = v·s + the pair's skip margin, for the skip test.
struct Line {
  Vec2 s;
  Vec2 v;
  double tol;
  double skip_above;
};

// Bounding box of a vertex list (at least one vertex) and the sum of its coordinates, in one pass:
// the sum is non-finite if any coordinate is (or the coordinates are absurdly large).
inline double box_and_sum(std::span<const Vec2> p, Box& box) noexcept {
  // two vertices a step (the lists have at least three), so that the loop carries less
  Vec2 lo = p[0].cwiseMin(p[1]), hi = p[0].cwiseMax(p[1]), sum = p[0] + p[1];
  std::size_t k = 2;
  for (; k + 1 < p.size(); k += 2) {
    sum += p[k] + p[k + 1];
    // (lo last, so that it is updated in place, as in clip(); the order matters only on a tie of +0
    // and −0, whichever zero is kept)
    lo = p[k].cwiseMin(p[k + 1]).cwiseMin(lo);
    hi = p[k].cwiseMax(p[k + 1]).cwiseMax(hi);
  }
  if (k < p.size()) {
    sum += p[k];
    lo = p[k].cwiseMin(lo);
    hi = p[k].cwiseMax(hi);
  }
  box.lo = lo;
  box.hi = hi;
  return sum.x() + sum.y();
}

// True when the ring's bounding box lies on b's side of the line by more than the skip margin:
// then every vertex is inside (d > tol), and the line cuts nothing. The distance of the box's
// corner nearest the line (the one that minimises d) is v·corner − v·s, and v·corner takes per
// coordinate the smaller of v·lo and v·hi. The margin is at least twice the line's tolerance, as
// this rounds differently from the distances of the vertices; the test only decides whether a
// clip that would change nothing is run, so it cannot change a result.
bool box_inside(const Line& l, const Ring& r) noexcept {
  const Vec2 near = l.v.cwiseProduct(r.lo).cwiseMin(l.v.cwiseProduct(r.hi));
  return near.x() + near.y() > l.skip_above;
}

// For a ring that a line leaves outside or touching (nothing inside): the mean of its vertices on
// the line (d ≥ −tol), or false when all are strictly outside (a separating axis).
bool common_points(const Ring& r, const Line& l, Vec2& mean) noexcept {
  Vec2 sum = Vec2::Zero();
  int on = 0;
  for (std::size_t k = 0; k < static_cast<std::size_t>(r.n); ++k) {
    if (l.v.dot(r.p[k] - l.s) >= -l.tol) {
      sum += r.p[k];
      ++on;
    }
  }
  if (on == 0) return false;
  mean = sum / on;
  return true;
}

// Clips `in` by b's side of a line into `out` (at most 2·in.n vertices), computing the vertices'
// distances on the way, and returns what it saw: seen_inside (some d > tol), seen_outside (some
// d < −tol), seen_on_line (an edge on the line). When nothing is outside, `out` is `in` with its
// edges on the line marked as shared; when nothing is inside, `in` is untouched and the caller
// handles the pair as separated or touching. (One result in a register: counts and a flag through
// references cost 22 instructions a face/6 pair in stores, reloads and registers to save.)
template <class Source>
unsigned clip(const Source& in, const Line& l, Ring& out) noexcept {
  // the output, written through pointers (a 16-byte stride is no addressing mode), and its
  // bounding box (for the skip test of the next edge)
  Vec2* out_p = out.p.data();
  unsigned char* out_on_a = out.on_a.data();
  Vec2 lo = Vec2::Constant(std::numeric_limits<double>::infinity()), hi = -lo;
  const auto emit = [&](Vec2 p, unsigned char on_a) {
    *out_p++ = p;
    *out_on_a++ = on_a;
    // (p first: Eigen's min(x, y) is minpd with y as destination, so this updates lo in place;
    // lo.cwiseMin(p) costs two register copies more, 32 instructions a face/6 pair. The order
    // only matters for NaN, which cannot get here, and for ±0, which the skip test, the box's only
    // reader, cannot tell apart.)
    lo = p.cwiseMin(lo);
    hi = p.cwiseMax(hi);
  };
  const double tol = l.tol;
  // (loaded through a Map: a plain copy made GCC 12 pass both through the stack, on the path to
  // every distance)
  const Vec2 s = Eigen::Map<const Vec2, Eigen::Aligned16>(l.s.data());
  const Vec2 v = Eigen::Map<const Vec2, Eigen::Aligned16>(l.v.data());
  // v·(p − s) = −e_y (x − s_x) + e_x (y − s_y): the same bits as cross(e, p − s) =
  // e_x (y − s_y) − e_y (x − s_x), as negation is exact and addition commutes
  const auto distance = [&](const Vec2& p) { return v.dot(p - s); };
  // The current vertex (pc, its distance dc and the owner oc of its outgoing edge) is carried over
  // from the previous step's next vertex.
  const Vec2* q = in.points();
  const Vec2 p0 = in.point(q);
  const double d0 = distance(p0);
  const unsigned char o0 = in.owner(0);
  Vec2 pc = p0;
  double dc = d0;
  unsigned char oc = o0;
  unsigned seen = 0;
  const auto step = [&](Vec2 pn, double dn, unsigned char on) {
    const bool next_out = dn < -tol;
    const auto crossing = [&](unsigned char on_a) {
      const double t = dc / (dc - dn);
      emit(pc + t * (pn - pc), on_a);
    };
    if (dc > tol) {  // inside: keep it; leaving? add the crossing, from which the edge follows b
      seen |= seen_inside;
      emit(pc, oc);
      if (next_out) crossing(owner_b);
    } else if (dc >= -tol) [[unlikely]] {  // on the line: keep it; the edge follows b if next is out
      const bool next_on = dn <= tol && !next_out;  // then this edge lies on the line
      seen |= next_on ? seen_on_line : 0U;
      emit(pc, next_out ? owner_b : next_on && oc == owner_a ? owner_both : oc);
    } else {
      seen |= seen_outside;
      if (dn > tol) crossing(oc);  // outside, next inside: the crossing, continuing along the old edge
    }
    pc = pn;
    dc = dn;
    oc = on;
  };
  const auto n = static_cast<std::size_t>(in.size());
  for (std::size_t k = 1; k < n; ++k) {
    const Vec2 pn = in.point(++q);
    step(pn, distance(pn), in.owner(k));
  }
  step(p0, d0, o0);
  out.n = static_cast<int>(out_p - out.p.data());
  *out_p = out.p[0];
  *out_on_a = out.on_a[0];
  out.lo = lo;
  out.hi = hi;
  return seen;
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

// given_a, given_b: the caller's bounding boxes of a_in and b_in, or null to find them here.
template <bool WithRegion>
Overlap compute(std::span<const Vec2> a_in, std::span<const Vec2> b_in, OverlapRegion* region,
                const Box* given_a = nullptr, const Box* given_b = nullptr) noexcept {
  Overlap r;
  // a is clipped by b, in the pair's canonical order; when the arguments came the other way round
  // (swapped), the result is turned to the caller's a and b at the end
  const bool swapped = precedes(b_in, a_in);
  const std::span<const Vec2> a = swapped ? b_in : a_in, b = swapped ? a_in : b_in;
  if constexpr (WithRegion) region->clear();
  const std::size_t n = a.size(), m = b.size();
  if (n < 3 || m < 3 || n > cap || m > cap) [[unlikely]] {
    r.flags = bit(OverlapFlag::bad_input);
    return r;
  }
  Box ba, bb;
  double sum;  // finite unless some coordinate is (of the given boxes only, when they are given)
  if (given_a != nullptr) {
    const Box box_a = *given_a, box_b = *given_b;
    ba = swapped ? box_b : box_a;
    bb = swapped ? box_a : box_b;
    sum = (ba.lo + ba.hi + bb.lo + bb.hi).sum();
  } else {
    // (the boxes of the arguments as given, then swapped: the loads do not wait for the order)
    Box box_a, box_b;
    sum = box_and_sum(a_in, box_a) + box_and_sum(b_in, box_b);
    ba = swapped ? box_b : box_a;
    bb = swapped ? box_a : box_b;
  }
  const double size = std::max(ba.extent(), bb.extent());
  if (!std::isfinite(sum) || !(size >= 1e-150 && size <= 1e150)) [[unlikely]] {
    r.flags = bit(OverlapFlag::bad_input);
    return r;
  }
  const double tol = overlap_tolerance * size;
  if (!boxes_overlap(ba, bb, tol)) return r;

  // Work relative to the centre of the boxes' intersection, so that round-off scales with the
  // overlap, not with the distance from the world origin.
  const Vec2 o = 0.5 * (ba.lo.cwiseMax(bb.lo) + ba.hi.cwiseMin(bb.hi));
  // b's edge lines, once: vertex, normal, on-the-line tolerance and skip threshold of each edge.
  // (in one pass, each edge's end carried over as the next edge's start; the last edge ends at
  // the first vertex)
  std::array<Line, cap> lines;
  // the skip test's margin: twice the largest on-the-line tolerance an edge can have (|e_x| + |e_y|
  // is at most 2·size), one value for the pair, so that the threshold waits for no edge's tolerance
  const double skip_margin = 4 * tol * size;
  // Each line from its edge's start and end: s = start, v = (−e_y, e_x) for e = end − start,
  // tol = tol·(|e_x| + |e_y|), skip_above = v·s + skip_margin.
#if defined(__SSE2__)
  // The same arithmetic, packed: v is one swap and one sign flip, and the sums |e_x| + |e_y| and
  // v_x s_x + v_y s_y are one addition, scaled and shifted together into (tol, skip_above) (GCC 12
  // assembles v from two halves and adds each sum on its own: 26 more instructions a face/6 pair).
  static_assert(offsetof(Line, skip_above) == offsetof(Line, tol) + sizeof(double) &&
                offsetof(Line, tol) % 16 == 0);
  const __m128d sign_y = _mm_set_pd(0.0, -0.0);
  const __m128d abs_mask = _mm_castsi128_pd(_mm_set1_epi64x(0x7fffffffffffffff));
  const __m128d scale = _mm_set_pd(1.0, tol), shift = _mm_set_pd(skip_margin, 0.0);
  const auto set_line = [&](Line& l, const Vec2& start, const Vec2& end) {
    const Vec2 e = end - start;
    l.s = start;
    const __m128d ep = _mm_load_pd(e.data());  // (Vec2 is 16-byte aligned)
    const __m128d v = _mm_xor_pd(_mm_shuffle_pd(ep, ep, 1), sign_y);
    _mm_store_pd(l.v.data(), v);
    const __m128d abs_e = _mm_and_pd(ep, abs_mask);
    const __m128d vs = _mm_mul_pd(v, _mm_load_pd(start.data()));
    const __m128d sums = _mm_add_pd(_mm_unpacklo_pd(abs_e, vs), _mm_unpackhi_pd(abs_e, vs));
    _mm_store_pd(&l.tol, _mm_add_pd(_mm_mul_pd(sums, scale), shift));
  };
#else
  const auto set_line = [&](Line& l, const Vec2& start, const Vec2& end) {
    const Vec2 e = end - start;
    l.s = start;
    l.v = Vec2(-e.y(), e.x());
    l.tol = tol * (std::abs(e.x()) + std::abs(e.y()));
    l.skip_above = l.v.dot(l.s) + skip_margin;
  };
#endif
  {
    const Vec2* q = b.data();
    const Vec2 s0 = q[0] - o;
    Vec2 start = s0;
    // (kept a loop: GCC 12's unrolled copy of a leaner variant stored each normal in two halves,
    // which the clip's whole-vector load then waited for, 45 % slower in all)
#pragma GCC unroll 1
    for (std::size_t j = 0; j + 1 < m; ++j) {
      const Vec2 end = q[j + 1] - o;
      set_line(lines[j], start, end);
      start = end;
    }
    set_line(lines[m - 1], start, s0);
  }
  // The edge of b that faces a most directly (largest cosine between its outward normal and the
  // direction u from b's box centre to a's): in a face contact that is the face, and clipping by
  // it first leaves a small ring for the other edges. b's outward normals turn monotonically, so
  // it is one of the two edges at b's support vertex in direction u.
  const Vec2 u = 0.5 * (ba.lo + ba.hi - bb.lo - bb.hi);
  std::size_t first = 0;
  double best = u.dot(lines[0].s);
  for (std::size_t j = 1; j < m; ++j) {
    const double d = u.dot(lines[j].s);
    // which vertex wins is random, yet the compiler's branches here measured faster than a
    // branch-free mask, which chains every comparison to the next
    const bool better = d > best;
    first = better ? j : first;
    best = better ? d : best;
  }
  {
    const std::size_t before = first == 0 ? m - 1 : first - 1;
    const Line& l1 = lines[first];
    const Line& l0 = lines[before];
    const double s1 = -l1.v.dot(u), s0 = -l0.v.dot(u);  // cross(u, e), rounded as e_y u_x − e_x u_y
    // cos² = s²/|e|² with the sign of s: take the edge into the support vertex when it faces u more
    // (or as much, and comes first: ties go to the lower index)
    const double c0 = s0 * std::abs(s0) * l1.v.squaredNorm(), c1 = s1 * std::abs(s1) * l0.v.squaredNorm();
    const bool take_before = c0 > c1 || (c0 == c1 && s0 > 0 && first != 0);
    // (a mask, not a branch: which edge wins is random from pair to pair; as a branch it cost
    // face/6 68 ns in one build and 84 in another that differed only in code layout, by whether
    // the predictor learnt the benchmark's repeating pairs)
    const std::size_t mask = std::size_t{0} - static_cast<std::size_t>(take_before);
    first = (before & mask) | (first & ~mask);
  }
  // Clip a by the half-planes of b's edges, the facing one first (straight from a's vertices). An
  // edge with the ring strictly outside is a separating axis; one with the ring outside or on it
  // means touching; one with the ring's bounding box inside is skipped.
  Ring r0, r1;
  Ring* cur = &r0;
  Ring* next = &r1;
  bool collinear = false;
  unsigned seen = 0;
  // After clipping *cur by l into *next (seen: what the clip saw): false when the result is final
  // (apart, touching or bad input), else the ring to go on with is *cur. When nothing was cut,
  // *next is *cur with its edges on the line marked as shared.
  const auto settle = [&](const Line& l) {
    collinear = collinear || (seen & seen_on_line) != 0;
    if (apart_or_touching(seen)) [[unlikely]] {
      Vec2 mean;
      if (!common_points(*cur, l, mean)) return false;  // all strictly outside: a separating axis
      r.centroid = mean + o;  // touching: report the common points' mean
      r.flags |= bit(OverlapFlag::touching);
      if (collinear) r.flags |= bit(OverlapFlag::collinear);
      return false;
    }
    if (next->n > ring_cap) [[unlikely]] {  // more than convex input can make
      r.flags = bit(OverlapFlag::bad_input);
      return false;
    }
    std::swap(cur, next);
    return true;
  };
  seen = clip(PolygonSource{a, o}, lines[first], *next);
  if (apart_or_touching(seen)) [[unlikely]] {  // settle() looks for a's common points in r0
    for (std::size_t i = 0; i < n; ++i) r0.p[i] = a[i] - o;
    r0.n = static_cast<int>(n);
  }
  if (!settle(lines[first])) return r;
  // the other edges in turn, from the one after the facing edge round to the one before it
  const auto cut = [&](std::size_t j) {
    const Line& l = lines[j];
    if (box_inside(l, *cur)) return true;
    seen = clip(*cur, l, *next);
    return settle(l);
  };
  for (std::size_t j = first + 1; j < m; ++j) {
    if (!cut(j)) return r;
  }
  for (std::size_t j = 0; j < first; ++j) {
    if (!cut(j)) return r;
  }
  if (collinear) r.flags |= bit(OverlapFlag::collinear);

  // Crossings, S, area and centroid, about the ring's first vertex p0 so that round-off scales with
  // the overlap's own size (an overlap far smaller than the pair stays accurate). S and the
  // crossings come first, in a pass of their own (the two passes fused into one measured no
  // faster: the square root of |S| and the divisions at the end are off the critical path).
  const int k_n = cur->n;
  const Vec2 p0 = cur->p[0];
  static constexpr std::array<double, 3> weight{0.0, 0.5, 1.0};  // by owner code
  Vec2 s = Vec2::Zero();
  unsigned char before = cur->on_a[static_cast<std::size_t>(k_n - 1)];
  // bit k set: some edge has owner k (an owner either owns every edge or begins a run after a
  // change of owner, so the last edge's owner and each change's new owner are all of them)
  unsigned owners = 1U << before;
  std::size_t crossings = 0;  // (a local count: r's would be reloaded after each crossing's store)
  for (std::size_t k = 0; k < static_cast<std::size_t>(k_n); ++k) {
    // S = Σ over a's edges of the edge vector (+ half of each shared edge) = Σ_k (w_{k−1} − w_k) p_k
    // with weights w = 0, 1, ½ for b, a, shared: the chains' Σ (P_out − P_in), antisymmetric even
    // when edges are shared (shared edges are half a's and half b's from either side).
    const unsigned char now = cur->on_a[k];
    if (now != before) {
      owners |= 1U << now;
      const Vec2 p = cur->p[k] - p0;
      const double dw = weight[before] - weight[now];
      s += dw * p;
      // at most one crossing per vertex, and the ring has at most ring_cap = max_crossings vertices
      r.crossings[crossings++] = {p + p0 + o, (before > now) != swapped};
    }
    before = now;
  }
  r.n_crossings = static_cast<int>(crossings);
  const double length = s.norm();
  double a2 = 0;
  Vec2 mom = Vec2::Zero();
  // Shoelace sums from vertex 1 (the ring has at least three vertices here): the two edges at p0,
  // the origin, add only exact zeros, which leave the sums' bits as they are.
  Vec2 p = cur->p[1] - p0;
  for (int k = 1; k + 1 < k_n; ++k) {
    const Vec2 q = cur->p[static_cast<std::size_t>(k) + 1] - p0;
    // cross(p, q), the same bits, from the packed (p_x q_y, p_y q_x): calling cross() here measured
    // 2 % slower a face/6 pair (session 8's A/B driver, docs/performance.md)
    const Vec2 pq = p.cwiseProduct(q.reverse());
    const double c = pq.x() - pq.y();
    a2 += c;
    mom += c * (p + q);
    p = q;
  }
  if constexpr (WithRegion) {  // (each vertex rounded as (p − p0) + p0 + o, as before)
    for (std::size_t k = 0; k < static_cast<std::size_t>(k_n); ++k) {
      region->push_back(cur->p[k] - p0 + p0 + o);
    }
  }
  if (r.n_crossings > 2) r.flags |= bit(OverlapFlag::multiple_crossings);
  r.line = swapped ? Vec2(-s) : s;
  r.length = length;
  if (!(0.5 * a2 > tol * size)) [[unlikely]] {
    Vec2 mean = Vec2::Zero();
    for (std::size_t k = 0; k < static_cast<std::size_t>(k_n); ++k) mean += cur->p[k] - p0;
    r.centroid = mean / static_cast<double>(k_n) + p0 + o;
    r.flags |= bit(OverlapFlag::touching);
    return r;
  }
  r.area = 0.5 * a2;
  r.centroid = mom / (3 * a2) + p0 + o;
  if (r.area <= sliver_area * size * size) r.flags |= bit(OverlapFlag::sliver);
  if ((owners & 1U << owner_b) == 0) r.flags |= bit(swapped ? OverlapFlag::b_in_a : OverlapFlag::a_in_b);
  if ((owners & 1U << owner_a) == 0) r.flags |= bit(swapped ? OverlapFlag::a_in_b : OverlapFlag::b_in_a);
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

Overlap overlap(std::span<const Vec2> a, const Box& box_a, std::span<const Vec2> b, const Box& box_b) noexcept {
  return compute<false>(a, b, nullptr, &box_a, &box_b);
}

}  // namespace gouge::geometry
