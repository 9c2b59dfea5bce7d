#include <gouge/stats/avalanche.hpp>

#include <algorithm>
#include <limits>
#include <stdexcept>

namespace gouge::stats {
namespace {

/// Finalises the derived fields of an event that ends at sample `end`.
void close_event(Avalanche& e, const AvalancheSample& end, const std::array<double, max_extra_channels>& extra_end,
                 double shear_rate) {
  e.end_time = end.time;
  e.end_strain = end.strain;
  e.duration = e.end_time - e.start_time;
  e.released_energy *= shear_rate;
  for (std::size_t c = 0; c < max_extra_channels; ++c) e.extra_drop[c] = e.extra_before[c] - extra_end[c];
}

bool uses_baseline(const AvalancheOptions& o) noexcept { return o.baseline_window > 0.0; }

/// K0 reported for a fixed threshold.
double fixed_k0(const AvalancheOptions& o) noexcept {
  return o.threshold_factor > 0.0 ? o.threshold / o.threshold_factor : o.threshold;
}

void open_event(Avalanche& e, const AvalancheSample& first, const AvalancheSample& before, double k0, double threshold) {
  e = Avalanche{};
  e.k0 = k0;
  e.threshold = threshold;
  e.start_time = first.time;
  e.start_strain = first.strain;
  e.peak = first.k;
  e.n_runs = 1;
  e.extra_before = before.extra;
}

}  // namespace

double AvalancheDetector::k0() const noexcept {
  return uses_baseline(options) ? (baseline.ready() ? baseline.value() : 0.0) : fixed_k0(options);
}

double AvalancheDetector::threshold() const noexcept {
  if (!uses_baseline(options)) return options.threshold;
  return baseline.ready() ? options.threshold_factor * baseline.value() : std::numeric_limits<double>::infinity();
}

bool AvalancheDetector::push(const AvalancheSample& sample, Avalanche& out) noexcept {
  const double thr = threshold();
  // The previous sample's weight is known now.
  if (have_previous) {
    const double w = sample.time - previous.time;
    if (phase == Phase::active) {
      event.released_energy += previous.k * w;  // γ̇ is applied when the event closes
      event.size += (previous.k - previous_threshold) * w;
      ++event.n_samples;
    } else if (phase == Phase::pending) {
      gap_energy += previous.k * w;
      ++gap_samples;
    }
  }
  const bool active = sample.k > thr;
  bool emitted = false;
  switch (phase) {
    case Phase::idle:
      if (active) {
        open_event(event, sample, have_previous ? previous : sample, k0(), thr);
        phase = Phase::active;
      }
      break;
    case Phase::active:
      if (active) {
        event.peak = std::max(event.peak, sample.k);
      } else {
        // The run ends here: remember the end sample, wait for a continuation.
        extra_end = sample.extra;
        event.end_time = sample.time;
        event.end_strain = sample.strain;
        gap_energy = 0.0;
        gap_samples = 0;
        phase = Phase::pending;
        if (!(options.min_gap > 0.0)) {
          out = event;
          close_event(out, sample, extra_end, options.shear_rate);
          phase = Phase::idle;
          emitted = true;
        }
      }
      break;
    case Phase::pending:
      if (active && sample.time - event.end_time < options.min_gap) {
        event.released_energy += gap_energy;
        event.n_samples += gap_samples;
        ++event.n_runs;
        event.peak = std::max(event.peak, sample.k);
        phase = Phase::active;
      } else if (active || sample.time - event.end_time >= options.min_gap) {
        out = event;
        close_event(out, {event.end_time, event.end_strain, 0.0, extra_end}, extra_end, options.shear_rate);
        emitted = true;
        phase = Phase::idle;
        if (active) {
          open_event(event, sample, previous, k0(), thr);
          phase = Phase::active;
        }
      }
      break;
  }
  previous = sample;
  previous_threshold = thr;
  have_previous = true;
  if (uses_baseline(options)) baseline.push(sample.time, sample.k);
  return emitted;
}

bool AvalancheDetector::finish(Avalanche& out) noexcept {
  bool emitted = false;
  if (phase == Phase::active) {
    out = event;
    out.truncated = true;
    close_event(out, previous, previous.extra, options.shear_rate);
    emitted = true;
  } else if (phase == Phase::pending) {
    out = event;
    close_event(out, {event.end_time, event.end_strain, 0.0, extra_end}, extra_end, options.shear_rate);
    emitted = true;
  }
  phase = Phase::idle;
  return emitted;
}

std::vector<Avalanche> detect_avalanches(std::span<const AvalancheSample> series, const AvalancheOptions& options) {
  // Independent two-pass implementation: find runs, merge them by gap, then integrate with the
  // same grouping of sums as the streaming detector (run samples in order, each gap summed
  // separately and added when merged), so that both give bit-identical events.
  const std::size_t n = series.size();
  for (std::size_t j = 1; j < n; ++j)
    if (!(series[j].time >= series[j - 1].time)) throw std::invalid_argument("detect_avalanches: times must not decrease");
  struct Run {
    std::size_t a, e;  // first active sample, first inactive sample after (n if none)
  };
  // The thresholds T_j and K0_j: the baseline of the samples before j (same RunningQuantile as
  // the streaming detector), or the fixed threshold.
  std::vector<double> thr(n, options.threshold), k0(n, fixed_k0(options));
  if (uses_baseline(options)) {
    RunningQuantile baseline(options.baseline_window, options.baseline_quantile);
    for (std::size_t j = 0; j < n; ++j) {
      k0[j] = baseline.ready() ? baseline.value() : 0.0;
      thr[j] = baseline.ready() ? options.threshold_factor * baseline.value() : std::numeric_limits<double>::infinity();
      baseline.push(series[j].time, series[j].k);
    }
  }
  std::vector<Run> runs;
  for (std::size_t j = 0; j < n;) {
    if (!(series[j].k > thr[j])) {
      ++j;
      continue;
    }
    std::size_t e = j;
    while (e < n && series[e].k > thr[e]) ++e;
    runs.push_back({j, e});
    j = e;
  }
  std::vector<Avalanche> events;
  auto weight = [&](std::size_t j) { return series[j + 1].time - series[j].time; };
  for (std::size_t r = 0; r < runs.size();) {
    Avalanche ev;
    const std::size_t a = runs[r].a;
    open_event(ev, series[a], series[a == 0 ? 0 : a - 1], k0[a], thr[a]);
    ev.n_runs = 0;
    std::size_t e = a;
    for (;;) {
      const Run run = runs[r];
      ++ev.n_runs;
      const std::size_t stop = run.e == n ? n - 1 : run.e;  // a truncated run's last sample has no weight
      for (std::size_t j = run.a; j < stop; ++j) {
        ev.released_energy += series[j].k * weight(j);
        ev.size += (series[j].k - thr[j]) * weight(j);
        ++ev.n_samples;
      }
      for (std::size_t j = run.a; j < run.e; ++j) ev.peak = std::max(ev.peak, series[j].k);
      e = run.e;
      ++r;
      if (e == n || r == runs.size() || !(series[runs[r].a].time - series[e].time < options.min_gap)) break;
      double gap = 0.0;
      for (std::size_t j = e; j < runs[r].a; ++j) gap += series[j].k * weight(j);
      ev.released_energy += gap;
      ev.n_samples += runs[r].a - e;
    }
    if (e == n) {
      ev.truncated = true;
      close_event(ev, series[n - 1], series[n - 1].extra, options.shear_rate);
    } else {
      close_event(ev, series[e], series[e].extra, options.shear_rate);
    }
    events.push_back(ev);
  }
  return events;
}

std::vector<ThresholdSweepPoint> sweep_thresholds(std::span<const AvalancheSample> series,
                                                  std::span<const double> thresholds, std::span<const double> min_gaps,
                                                  double shear_rate, std::size_t min_events) {
  std::vector<ThresholdSweepPoint> sweep;
  std::vector<double> energy, duration;
  for (const double k0 : thresholds) {
    for (const double gap : min_gaps) {
      ThresholdSweepPoint p;
      p.threshold = k0;
      p.min_gap = gap;
      energy.clear();
      duration.clear();
      for (const auto& ev : detect_avalanches(series, {.threshold = k0, .min_gap = gap, .shear_rate = shear_rate})) {
        if (ev.truncated || !(ev.released_energy > 0.0) || !(ev.duration > 0.0)) continue;
        energy.push_back(ev.released_energy);
        duration.push_back(ev.duration);
      }
      p.n_events = energy.size();
      if (p.n_events >= std::max<std::size_t>(min_events, 3)) {
        try {
          p.energy = fit_power_law(energy);
          p.duration = fit_power_law(duration);
          p.fitted = true;
        } catch (const std::invalid_argument&) {
          p.fitted = false;  // e.g. all durations equal: no tail to fit
        }
      }
      sweep.push_back(p);
    }
  }
  return sweep;
}

}  // namespace gouge::stats
