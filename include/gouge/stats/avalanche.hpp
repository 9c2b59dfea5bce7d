#pragma once
/// \file
/// Avalanches in a sampled signal K(t) (kinetic energy of the gouge): runs above a threshold,
/// optionally merged across short quiet gaps. The threshold is either fixed or f·K0(t), where the
/// baseline K0(t) is the running q-quantile of K over the trailing window W (RunningQuantile,
/// stats/running.hpp): the quiet level of the run itself, which follows its slow drifts. One definition, two implementations: a batch
/// detector over a whole series and a streaming detector with constant, trivially copyable state
/// (for checkpoints) that a simulation feeds one sample at a time. They give identical events.
///
/// Definition. Samples j = 0, 1, ... at times t_j with weights w_j = t_{j+1} − t_j (the left
/// rectangle rule; the last sample of a series has no weight). Sample j is active when K_j > T_j,
/// the threshold at j: the fixed `threshold`, or f·K0_j with K0_j the baseline of the samples
/// before j (no sample is active until the baseline spans a whole window: the warm-up).
/// A run is a maximal sequence of active samples a..b; it ends at e = b + 1, the first inactive
/// sample. Consecutive runs whose quiet gap t_{a'} − t_e is shorter than min_gap are merged. An
/// event covers the samples a..e−1:
///   duration T = t_e − t_a, released energy E_r = γ̇ Σ K_j w_j (the paper's definition),
///   size S = Σ (K_j − T_j)⁺ w_j = ∫ (K − T)⁺ dt, peak = max K_j, K0 and T at the start,
/// and for each extra channel c (stress ratio F_s/F_n, stored energy, sliding fraction, ...) the
/// value before the event (at sample a − 1, or a if the series starts active) and the drop
/// before − value at sample e. An event still active at the end of the series is closed at the
/// last sample and flagged truncated.

#include <array>
#include <cstddef>
#include <span>
#include <type_traits>
#include <vector>

#include <gouge/stats/powerlaw.hpp>
#include <gouge/stats/running.hpp>

namespace gouge::stats {

/// Number of pass-through channels an avalanche can carry.
inline constexpr std::size_t max_extra_channels = 6;

/// One sample of the monitored signal.
struct AvalancheSample {
  double time = 0.0;                                ///< t (s)
  double strain = 0.0;                              ///< shear strain γ at t
  double k = 0.0;                                   ///< the signal K(t), e.g. kinetic energy
  std::array<double, max_extra_channels> extra{};   ///< caller-defined channels sampled at t
};

/// Detection parameters.
struct AvalancheOptions {
  double threshold = 0.0;   ///< fixed threshold T (baseline_window = 0): a sample is active when K > T
  double min_gap = 0.0;     ///< runs separated by a quiet time shorter than this are merged (0: never)
  double shear_rate = 1.0;  ///< γ̇ in E_r = Σ K_j γ̇ w_j
  double baseline_window = 0.0;    ///< W (s): > 0 makes the threshold f·K0(t) of the running baseline
  double baseline_quantile = 0.5;  ///< q of the running baseline
  /// f: T = f·K0(t) with the baseline; with a fixed threshold, K0 = T/f is what events report.
  double threshold_factor = 1.0;
};

/// One detected avalanche (see the file comment for the definitions).
struct Avalanche {
  double start_time = 0.0;       ///< t_a, first active sample
  double end_time = 0.0;         ///< t_e, first inactive sample after the last merged run
  double start_strain = 0.0;     ///< γ at t_a
  double end_strain = 0.0;       ///< γ at t_e
  double duration = 0.0;         ///< t_e − t_a
  double released_energy = 0.0;  ///< γ̇ Σ K_j w_j over a..e−1
  double size = 0.0;             ///< Σ (K_j − K0)⁺ w_j over a..e−1
  double peak = 0.0;             ///< max K_j
  double k0 = 0.0;               ///< K0 at the start (the baseline, or threshold/f when fixed)
  double threshold = 0.0;        ///< T at the start
  std::size_t n_samples = 0;     ///< e − a
  std::size_t n_runs = 0;        ///< runs above threshold merged into this event
  bool truncated = false;        ///< still active when the series ended
  std::array<double, max_extra_channels> extra_before{};  ///< extra channels before the event
  std::array<double, max_extra_channels> extra_drop{};    ///< before − value at the end sample
};

/// Batch detection over a whole series (times increasing).
[[nodiscard]] std::vector<Avalanche> detect_avalanches(std::span<const AvalancheSample> series,
                                                       const AvalancheOptions& options);

/// Streaming detection: constant memory, no allocation, trivially copyable (checkpoint it by
/// copying the object's bytes, or its public fields). Feed samples in time order with push();
/// call finish() once at the end of the series.
///
/// ```
/// gouge::stats::AvalancheDetector detector({.threshold = k0, .min_gap = 0.5, .shear_rate = rate});
/// gouge::stats::Avalanche event;
/// for (each step) if (detector.push({t, gamma, kinetic, {fs_over_fn, stored, sliding}}, event)) write(event);
/// if (detector.finish(event)) write(event);
/// ```
struct AvalancheDetector {
  /// Phase of the detector.
  enum class Phase : unsigned char {
    idle,     ///< no event in progress
    active,   ///< inside a run above threshold
    pending,  ///< a run ended; waiting min_gap for a continuation
  };

  AvalancheOptions options;         ///< detection parameters
  RunningQuantile baseline;         ///< K0(t) when options.baseline_window > 0
  Phase phase = Phase::idle;        ///< current phase
  double previous_threshold = 0.0;  ///< T at the last sample pushed
  bool have_previous = false;       ///< a sample has been pushed
  AvalancheSample previous;         ///< the last sample pushed (its weight is not known yet)
  Avalanche event;                  ///< the event in progress (sums over the samples so far)
  double gap_energy = 0.0;          ///< Σ K_j w_j over the quiet samples of the pending gap
  std::size_t gap_samples = 0;      ///< quiet samples in the pending gap
  std::array<double, max_extra_channels> extra_end{};  ///< extra channels at the pending end sample

  AvalancheDetector() = default;
  /// A detector with these parameters.
  explicit AvalancheDetector(const AvalancheOptions& o) noexcept
      : options(o), baseline(o.baseline_window, o.baseline_quantile) {}

  /// K0 now: the baseline (0 during the warm-up), or the fixed threshold over f.
  [[nodiscard]] double k0() const noexcept;
  /// The threshold the next sample is compared with (+∞ during the baseline's warm-up).
  [[nodiscard]] double threshold() const noexcept;
  /// Detection has started: a fixed threshold, or a baseline that spans a whole window.
  [[nodiscard]] bool warmed_up() const noexcept { return !(options.baseline_window > 0.0) || baseline.ready(); }

  /// Feeds the next sample; returns true and fills `out` when an event has completed.
  bool push(const AvalancheSample& sample, Avalanche& out) noexcept;
  /// Ends the series: returns true and fills `out` if an event was pending or still active
  /// (then flagged truncated). The detector is idle afterwards.
  bool finish(Avalanche& out) noexcept;
};
static_assert(std::is_trivially_copyable_v<AvalancheDetector>);

/// Counts and exponents of the detected events for one (threshold, min_gap) pair.
struct ThresholdSweepPoint {
  double threshold = 0.0;        ///< K0
  double min_gap = 0.0;          ///< quiet gap for merging
  std::size_t n_events = 0;      ///< events detected (truncated ones excluded)
  bool fitted = false;           ///< the power-law fits below exist (enough distinct events)
  PowerLawFit energy;            ///< continuous power-law fit of the released energies
  PowerLawFit duration;          ///< continuous power-law fit of the durations
};

/// Detects events for every pair of threshold and gap, and fits power laws (xmin by KS scan) to
/// the released energy and the duration whenever at least `min_events` events exist.
[[nodiscard]] std::vector<ThresholdSweepPoint> sweep_thresholds(std::span<const AvalancheSample> series,
                                                                std::span<const double> thresholds,
                                                                std::span<const double> min_gaps, double shear_rate,
                                                                std::size_t min_events = 10);

}  // namespace gouge::stats
