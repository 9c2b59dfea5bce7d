#include <gouge/neighbor/verlet_list.hpp>

#include <fmt/format.h>

#include <cmath>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace gouge {

VerletList::VerletList(double width, double skin) : width_(width), skin_(skin) {
  if (!(width > 0.0 && std::isfinite(width)))
    throw std::invalid_argument("VerletList: period must be positive, got " + std::to_string(width));
  if (!(skin > 0.0 && std::isfinite(skin)))
    throw std::invalid_argument("VerletList: skin must be positive, got " + std::to_string(skin));
}

namespace {
/// x wrapped into [0, width).
double wrap(double x, double width) noexcept {
  double w = x - width * std::floor(x / width);
  return w >= width ? 0.0 : w;
}
}  // namespace

void VerletList::build(const NeighborInput& in) {
  const std::size_t n = in.x.size();
  double r_max = 0.0, y_lo = 0.0, y_hi = 0.0;
  for (std::size_t k = 0; k < n; ++k) {
    r_max = std::max(r_max, in.radius[k]);
    y_lo = k == 0 ? in.y[k] : std::min(y_lo, in.y[k]);
    y_hi = k == 0 ? in.y[k] : std::max(y_hi, in.y[k]);
  }
  const double range = 2.0 * r_max + skin_;
  // Input validation: the grid's integer casts below need finite coordinates, x within 10^9
  // periods (so that wrapping stays exact to a fraction of a cell) and fewer than 2^24 rows. A run
  // that blew up, or a crafted checkpoint's velocities, ends here with a message, not in a cast.
  bool bad = false;
  for (std::size_t k = 0; k < n; ++k) bad = bad || !(std::isfinite(in.y[k]) && std::abs(in.x[k]) <= 1e9 * width_);
  if (bad) {
    std::vector<std::uint32_t> out;
    bool non_finite = false;
    for (std::size_t k = 0; k < n; ++k) {
      if (std::isfinite(in.y[k]) && std::abs(in.x[k]) <= 1e9 * width_) continue;
      out.push_back(static_cast<std::uint32_t>(k));
      non_finite = non_finite || !std::isfinite(in.x[k]) || !std::isfinite(in.y[k]);
    }
    std::string list;
    for (std::size_t q = 0; q < out.size() && q < 10; ++q)
      list += fmt::format("{}{} at ({:g}, {:g}) m", q ? ", " : "", out[q], in.x[out[q]], in.y[out[q]]);
    if (out.size() > 10) list += fmt::format(", ... ({} in all)", out.size());
    throw NeighborInputError(non_finite, std::move(out),
                             fmt::format("VerletList: particle(s) {}: not finite, or more than 10^9 periods of "
                                         "{:g} m from the origin",
                                         list, width_));
  }
  if (!(range > 0.0 && std::isfinite(range) && (y_hi - y_lo) / range < 16777216.0 && width_ / range < 16777216.0)) {
    std::uint32_t lo = 0, hi = 0;
    for (std::size_t k = 0; k < n; ++k) {
      if (in.y[k] < in.y[lo]) lo = static_cast<std::uint32_t>(k);
      if (in.y[k] > in.y[hi]) hi = static_cast<std::uint32_t>(k);
    }
    throw NeighborInputError(false, lo == hi ? std::vector<std::uint32_t>{lo} : std::vector<std::uint32_t>{lo, hi},
                             fmt::format("VerletList: the particles spread over {:g} m in y (particle {} at y = "
                                         "{:g} m, particle {} at y = {:g} m), more than 2^24 interaction ranges "
                                         "of {:g} m",
                                         y_hi - y_lo, lo, y_lo, hi, y_hi, range));
  }
  if (width_ < 2.0 * range)
    throw std::invalid_argument("VerletList: period " + std::to_string(width_) +
                                " m is shorter than twice the interaction range " + std::to_string(range) +
                                " m (two particle diameters plus the skin), so a pair could touch through both "
                                "periodic images: use a wider sample (more cells across, sample.nx)");
  const auto nx = static_cast<std::uint32_t>(std::max(1.0, std::floor(width_ / range)));
  const auto ny = static_cast<std::uint32_t>(std::floor((y_hi - y_lo) / range)) + 1U;
  const double cx = width_ / nx;
  const double cy = range;

  cell_of_.resize(n);
  cell_start_.assign(static_cast<std::size_t>(nx) * ny + 1, 0U);
  cell_items_.resize(n);
  auto cell_x = [&](std::size_t k) {
    return std::min(static_cast<std::uint32_t>(wrap(in.x[k], width_) / cx), nx - 1);
  };
  auto cell_y = [&](std::size_t k) {
    return std::min(static_cast<std::uint32_t>((in.y[k] - y_lo) / cy), ny - 1);
  };
  for (std::size_t k = 0; k < n; ++k) {
    cell_of_[k] = cell_y(k) * nx + cell_x(k);
    ++cell_start_[cell_of_[k] + 1];
  }
  for (std::size_t c = 1; c < cell_start_.size(); ++c) cell_start_[c] += cell_start_[c - 1];
  // counting sort, stable: ascending particle index inside each cell
  for (std::size_t k = 0; k < n; ++k) cell_items_[cell_start_[cell_of_[k]]++] = static_cast<std::uint32_t>(k);
  for (std::size_t c = cell_start_.size() - 1; c > 0; --c) cell_start_[c] = cell_start_[c - 1];
  cell_start_[0] = 0;

  pairs_.clear();
  for (std::size_t i = 0; i < n; ++i) {
    const std::uint32_t ix = cell_x(i), iy = cell_y(i);
    const std::size_t first = pairs_.size();
    std::uint32_t seen_x[3];
    int n_seen = 0;
    for (int dx = -1; dx <= 1; ++dx) {
      const auto jx = static_cast<std::uint32_t>((static_cast<std::int64_t>(ix) + nx + dx) % nx);
      bool dup = false;
      for (int s = 0; s < n_seen; ++s) dup = dup || seen_x[s] == jx;
      if (dup) continue;
      seen_x[n_seen++] = jx;
      for (int dy = -1; dy <= 1; ++dy) {
        const auto jy = static_cast<std::int64_t>(iy) + dy;
        if (jy < 0 || jy >= static_cast<std::int64_t>(ny)) continue;
        const std::size_t c = static_cast<std::size_t>(jy) * nx + jx;
        for (std::uint32_t q = cell_start_[c]; q < cell_start_[c + 1]; ++q) {
          const std::uint32_t j = cell_items_[q];
          if (j <= i) continue;
          if (in.group[i] != 0 && in.group[i] == in.group[j]) continue;
          double ddx = in.x[j] - in.x[i];
          ddx -= width_ * std::round(ddx / width_);
          const double ddy = in.y[j] - in.y[i];
          const double reach = in.radius[i] + in.radius[j] + skin_;
          if (ddx * ddx + ddy * ddy < reach * reach) pairs_.push_back({static_cast<std::uint32_t>(i), j});
        }
      }
    }
    std::sort(pairs_.begin() + static_cast<std::ptrdiff_t>(first), pairs_.end());
  }
  x_ref_.assign(in.x.begin(), in.x.end());
  y_ref_.assign(in.y.begin(), in.y.end());
  theta_ref_.assign(in.theta.begin(), in.theta.end());
  ++builds_;
}

bool VerletList::needs_rebuild(const NeighborInput& in) const noexcept {
  const std::size_t n = in.x.size();
  if (builds_ == 0 || x_ref_.size() != n) return true;
  const double limit = 0.5 * skin_;
  // Usually no particle is near the limit: |Δx| + |Δy| ≥ |Δr| (also after the round-off of the
  // exact test below, with the margin) decides that without a square root.
  bool near = false;
  const double bound = limit * (1.0 - 1e-12);
  for (std::size_t k = 0; k < n; ++k) {
    const double d = std::abs(in.x[k] - x_ref_[k]) + std::abs(in.y[k] - y_ref_[k]) +
                     in.radius[k] * std::abs(in.theta[k] - theta_ref_[k]);
    near = near || !(d <= bound);
  }
  if (!near) return false;
  for (std::size_t k = 0; k < n; ++k) {
    const double dx = in.x[k] - x_ref_[k], dy = in.y[k] - y_ref_[k];
    const double d = std::sqrt(dx * dx + dy * dy) + in.radius[k] * std::abs(in.theta[k] - theta_ref_[k]);
    if (d > limit) return true;
  }
  return false;
}

}  // namespace gouge

namespace gouge {

void VerletList::validate(std::size_t n) const {
  const auto fail = [](const std::string& what) { throw std::runtime_error("checkpoint: " + what); };
  const std::size_t refs = builds_ == 0 ? 0 : n;
  const std::pair<const char*, const std::vector<double>*> arrays[] = {
      {"neighbor.x_ref", &x_ref_}, {"neighbor.y_ref", &y_ref_}, {"neighbor.theta_ref", &theta_ref_}};
  for (const auto& [name, v] : arrays) {
    if (v->size() != refs)
      fail(std::string(name) + " has " + std::to_string(v->size()) + " values, expected " + std::to_string(refs) +
           (builds_ == 0 ? " (no build yet)" : " (one per particle)"));
    for (std::size_t k = 0; k < v->size(); ++k)
      if (!std::isfinite((*v)[k])) fail(std::string(name) + "[" + std::to_string(k) + "] is not finite");
  }
  if (builds_ == 0 && !pairs_.empty()) fail("neighbor.pairs: " + std::to_string(pairs_.size()) + " pairs but no build");
  for (std::size_t p = 0; p < pairs_.size(); ++p) {
    const NeighborPair& q = pairs_[p];
    const std::string which = "neighbor.pairs[" + std::to_string(p) + "] = (" + std::to_string(q.i) + ", " +
                              std::to_string(q.j) + ")";
    if (q.j >= n || q.i >= n) fail(which + " refers to a particle beyond the " + std::to_string(n) + " particles");
    if (!(q.i < q.j)) fail(which + " does not have i < j");
    if (p > 0 && !(pairs_[p - 1] < q)) fail(which + " is not after the pair before it in (i, j) order");
  }
}

void VerletList::validate(const NeighborInput& in) const {
  const std::size_t n = in.x.size();
  validate(n);
  if (builds_ == 0) return;
  if (in.radius.size() != n || in.group.size() != n)
    throw std::invalid_argument("VerletList::validate: radius and group must have one value per particle");
  double r_max = 0.0, y_lo = 0.0, y_hi = 0.0;
  for (std::size_t k = 0; k < n; ++k) {
    r_max = std::max(r_max, in.radius[k]);
    y_lo = k == 0 ? y_ref_[k] : std::min(y_lo, y_ref_[k]);
    y_hi = k == 0 ? y_ref_[k] : std::max(y_hi, y_ref_[k]);
  }
  for (std::size_t k = 0; k < n; ++k)
    if (!(std::abs(x_ref_[k]) <= 1e9 * width_))
      throw std::runtime_error("checkpoint: neighbor.x_ref[" + std::to_string(k) + "] = " + std::to_string(x_ref_[k]) +
                               " m is more than 10^9 periods from the origin");
  const double range = 2.0 * r_max + skin_;
  // the grid of a rebuild has one row per range: bound it before building (memory, integer casts)
  if (!((y_hi - y_lo) / range < 1e6))
    throw std::runtime_error("checkpoint: neighbor.y_ref spans " + std::to_string(y_hi - y_lo) + " m, more than 10^6 "
                             "interaction ranges of " + std::to_string(range) + " m");
  VerletList check(width_, skin_);
  check.build({x_ref_, y_ref_, theta_ref_, in.radius, in.group});
  if (check.pairs_ != pairs_) {
    std::size_t p = 0;
    while (p < pairs_.size() && p < check.pairs_.size() && pairs_[p] == check.pairs_[p]) ++p;
    throw std::runtime_error("checkpoint: neighbor.pairs (" + std::to_string(pairs_.size()) +
                             " pairs) differs from the list its reference configuration gives (" +
                             std::to_string(check.pairs_.size()) + " pairs), first at pair " + std::to_string(p));
  }
}

}  // namespace gouge
