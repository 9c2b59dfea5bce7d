// Throttled progress line on a terminal.
#include <gouge/io/progress.hpp>

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include <unistd.h>

namespace gouge::io {

namespace {
double steady_seconds() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

std::string clock_text(double seconds) {
  if (!std::isfinite(seconds) || seconds < 0) return "?";
  const auto s = static_cast<std::uint64_t>(seconds + 0.5);
  return s >= 3600 ? fmt::format("{}:{:02}:{:02}", s / 3600, s / 60 % 60, s % 60)
                   : fmt::format("{}:{:02}", s / 60, s % 60);
}
}  // namespace

bool stderr_is_terminal() noexcept { return ::isatty(STDERR_FILENO) == 1; }

Progress::Progress(std::uint64_t first_step, std::uint64_t last_step)
    : Progress(first_step, last_step, stderr_is_terminal() ? stderr : nullptr, steady_seconds) {}

Progress::Progress(std::uint64_t first_step, std::uint64_t last_step, std::FILE* out, Clock clock)
    : first_(first_step), last_(last_step), out_(out), clock_(std::move(clock)) {
  if (out_) {
    start_time_ = last_report_time_ = last_check_time_ = clock_();
    last_check_step_ = first_;
    next_check_ = first_ + stride_;
  }
}

void Progress::check(std::uint64_t step, double strain, std::uint64_t events) {
  const double now = clock_();
  // Aim at about 20 clock reads per second.
  const double dt = now - last_check_time_;
  const auto done = static_cast<double>(step - last_check_step_);
  if (dt > 0 && done > 0) {
    stride_ = std::clamp<std::uint64_t>(static_cast<std::uint64_t>(done / dt * 0.05), 1, 1U << 20);
  }
  last_check_time_ = now;
  last_check_step_ = step;
  next_check_ = step + stride_;
  if (now - last_report_time_ < min_interval) return;
  last_report_time_ = now;
  const double elapsed = now - start_time_;
  const double rate = elapsed > 0 ? static_cast<double>(step - first_) / elapsed : 0.0;
  const double left =
      rate > 0 ? static_cast<double>(last_ > step ? last_ - step : 0) / rate : std::numeric_limits<double>::quiet_NaN();
  const double percent = last_ > 0 ? 100.0 * static_cast<double>(step) / static_cast<double>(last_) : 100.0;
  fmt::print(out_, "\rstrain {:.5f}  step {}/{} ({:.1f}%)  events {}  {:.0f} steps/s  left {}   ", strain, step, last_,
             percent, events, rate, clock_text(left));
  std::fflush(out_);
  ++reports_;
}

void Progress::finish() {
  if (out_ && reports_ > 0) {
    std::fputc('\n', out_);
    std::fflush(out_);
  }
  next_check_ = UINT64_MAX;
}

}  // namespace gouge::io
