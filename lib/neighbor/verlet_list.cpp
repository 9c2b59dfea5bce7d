#include <gouge/neighbor/verlet_list.hpp>

#include <cmath>
#include <stdexcept>
#include <string>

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
