#pragma once
/// @file
/// A progress line on stderr for long runs, only when stderr is a terminal. The per-step cost is
/// one integer comparison; the clock is read only every few hundred steps and the line is redrawn
/// at most twice a second.

#include <chrono>
#include <cstdint>
#include <cstdio>
#include <functional>

namespace gouge::io {

/// True when stderr is a terminal.
[[nodiscard]] bool stderr_is_terminal() noexcept;

/// Reports strain, events so far, steps per second and the time left.
class Progress {
 public:
  /// Seconds since an arbitrary origin (injectable for tests).
  using Clock = std::function<double()>;

  /// Reports on stderr when it is a terminal, for a run going from `first_step` to `last_step`.
  Progress(std::uint64_t first_step, std::uint64_t last_step);

  /// Reports on `out` (nullptr: silent) with `clock`; for tests and for forcing output.
  Progress(std::uint64_t first_step, std::uint64_t last_step, std::FILE* out, Clock clock);

  /// Call once per step; cheap unless a report is due.
  void update(std::uint64_t step, double strain, std::uint64_t events) {
    if (step >= next_check_) [[unlikely]]
      check(step, strain, events);
  }

  /// Ends the line (if anything was drawn).
  void finish();

  /// Lines drawn so far.
  [[nodiscard]] std::uint64_t reports() const noexcept { return reports_; }

  /// Minimum time between two redraws (s).
  static constexpr double min_interval = 0.5;

 private:
  void check(std::uint64_t step, double strain, std::uint64_t events);

  std::uint64_t first_;
  std::uint64_t last_;
  std::FILE* out_;
  Clock clock_;
  double start_time_ = 0.0;
  double last_report_time_ = 0.0;
  std::uint64_t stride_ = 64;  ///< steps between clock reads, adapted
  std::uint64_t last_check_step_ = 0;
  double last_check_time_ = 0.0;
  std::uint64_t next_check_ = UINT64_MAX;
  std::uint64_t reports_ = 0;
};

}  // namespace gouge::io
