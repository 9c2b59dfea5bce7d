#include <gouge/stats/running.hpp>

#include <algorithm>
#include <cmath>

namespace gouge::stats {
namespace {

/// Advances a slot clock past `at` by `step` (restarting it after `at` when the caller sampled
/// more sparsely than the cadence).
double next_slot(bool started, double next, double at, double step) noexcept {
  const double n = started ? next + step : at + step;
  return n > at ? n : at + step;
}

}  // namespace

bool RunningQuantile::push(double t, double x) noexcept {
  if (started && t < next_time) return false;
  next_time = next_slot(started, next_time, t, window / static_cast<double>(capacity));
  started = true;
  ring[head] = x;
  head = (head + 1) % capacity;
  count = std::min(count + 1, capacity);
  std::array<double, capacity> sorted;
  std::copy_n(ring.begin(), count, sorted.begin());
  const auto rank = static_cast<std::ptrdiff_t>(std::floor(quantile * static_cast<double>(count - 1)));
  std::nth_element(sorted.begin(), sorted.begin() + rank, sorted.begin() + static_cast<std::ptrdiff_t>(count));
  current = sorted[static_cast<std::size_t>(rank)];
  return true;
}

void TrailingSlope::push(double x, double y) noexcept {
  if (!started || x >= next_x) {
    next_x = next_slot(started, next_x, x, span / static_cast<double>(capacity - 2));
    started = true;
    xs[head] = x;
    ys[head] = y;
    head = (head + 1) % capacity;
    count = std::min(count + 1, capacity);
  }
  last_x = x;
  last_y = y;
}

namespace {

/// Ring index of the k-th newest sample (k = 0 the newest).
std::size_t newest(std::size_t head, std::size_t k, std::size_t capacity) noexcept {
  return (head + capacity - 1 - k) % capacity;
}

}  // namespace

double TrailingSlope::slope() const noexcept {
  if (count == 0) return 0.0;
  std::size_t use = newest(head, count - 1, capacity);  // the oldest, unless a newer one is far enough
  for (std::size_t k = 0; k < count; ++k) {
    const std::size_t i = newest(head, k, capacity);
    if (xs[i] <= last_x - span) {
      use = i;
      break;
    }
  }
  const double dx = last_x - xs[use];
  return dx > 0.0 ? (last_y - ys[use]) / dx : 0.0;
}

bool TrailingSlope::ready() const noexcept {
  return count > 0 && xs[newest(head, count - 1, capacity)] <= last_x - span;
}

}  // namespace gouge::stats
