#pragma once
/// \file
/// Streaming statistics over a trailing window, with constant, trivially copyable state (a
/// checkpoint copies their bytes) and no allocation: the quiet baseline of a signal (a running
/// quantile) and the slope of a signal over a trailing interval of another (the stiffness
/// Δτ/Δγ before an event). Both keep a ring of point samples taken at a fixed cadence (the
/// first sample offered at or after each slot), so their memory is fixed and their values hardly
/// depend on how densely the caller samples: denser sampling moves each slot's sample by less
/// than the caller's own spacing.

#include <array>
#include <cstddef>
#include <type_traits>

namespace gouge::stats {

/// The q-quantile of a signal over the trailing time window W (the avalanche baseline K0(t)).
///
/// The ring holds `capacity` point samples spaced W/capacity apart in time: push() takes the
/// sample it is given when its time has reached the next slot (t ≥ t_next, then t_next advances
/// by W/capacity past t), so the ring always spans the last W of the signal. value() is the
/// order statistic of rank ⌊q (n − 1)⌋ of the n samples held, recomputed at each new slot;
/// ready() says the ring is full (a whole window seen). No sample is left out for being large:
/// a quantile ignores a minority of outliers by itself, and the baseline stays a pure function
/// of the signal (no feedback from what a detector makes of it).
struct RunningQuantile {
  static constexpr std::size_t capacity = 256;  ///< samples in the ring

  double window = 0.0;    ///< W (s), > 0
  double quantile = 0.5;  ///< q in [0, 1]
  std::array<double, capacity> ring{};  ///< the samples, oldest at `head` once full
  std::size_t count = 0;  ///< samples held (≤ capacity)
  std::size_t head = 0;   ///< next slot to overwrite
  double next_time = 0.0; ///< time of the next slot (s)
  bool started = false;   ///< a sample has been taken
  double current = 0.0;   ///< the quantile of the samples held (0 before any)

  RunningQuantile() = default;
  /// A running q-quantile over the trailing `window` seconds.
  RunningQuantile(double window_seconds, double q) noexcept : window(window_seconds), quantile(q) {}

  /// Offers the signal's value x at time t (times must not decrease). Returns true when it was
  /// taken into the ring (then value() may have changed).
  bool push(double t, double x) noexcept;
  /// The quantile of the samples held.
  [[nodiscard]] double value() const noexcept { return current; }
  /// The ring spans a whole window.
  [[nodiscard]] bool ready() const noexcept { return count == capacity; }
};
static_assert(std::is_trivially_copyable_v<RunningQuantile>);

/// The slope Δy/Δx of y over the trailing interval Δx of a non-decreasing x, e.g. the stiffness
/// Δτ/Δγ of the shear stress over the last Δγ of strain.
///
/// Keeps `capacity` samples spaced Δx/(capacity − 2) apart in x (taken as push() reaches each
/// slot), so that the ring reaches back more than Δx; slope() uses the newest pushed sample and
/// the newest ring sample at least Δx behind it, (y − y_then)/(x − x_then): the interval is Δx
/// to Δx plus one slot spacing. Before x has advanced by Δx from the first sample, slope() uses
/// the oldest sample (ready() is false).
struct TrailingSlope {
  static constexpr std::size_t capacity = 66;  ///< samples in the ring (64 spacings cover Δx)

  double span = 0.0;  ///< Δx, > 0
  std::array<double, capacity> xs{}, ys{};  ///< ring samples
  std::size_t count = 0;    ///< samples held
  std::size_t head = 0;     ///< next slot to overwrite
  double next_x = 0.0;      ///< x of the next slot
  bool started = false;     ///< a sample has been taken
  double last_x = 0.0, last_y = 0.0;  ///< the newest pushed sample

  TrailingSlope() = default;
  /// The slope over the trailing `dx`.
  explicit TrailingSlope(double dx) noexcept : span(dx) {}

  /// Offers the sample (x, y); x must not decrease.
  void push(double x, double y) noexcept;
  /// Δy/Δx over the trailing span (0 before two distinct x have been seen).
  [[nodiscard]] double slope() const noexcept;
  /// The ring reaches back a whole span.
  [[nodiscard]] bool ready() const noexcept;
};
static_assert(std::is_trivially_copyable_v<TrailingSlope>);

}  // namespace gouge::stats
