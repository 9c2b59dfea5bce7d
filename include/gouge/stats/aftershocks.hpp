#pragma once
/// \file
/// Mainshock-aftershock sequences of an avalanche catalogue by the rule of Peña et al.: an event
/// is a new mainshock when its released energy exceeds `ratio` (1/10) of the last mainshock's;
/// the events until then are that mainshock's aftershocks. Stacked waiting times, the paper's
/// n(t) = d/(1 + t)^p least-squares fit, Båth's law and productivity.

#include <cstddef>
#include <limits>
#include <span>
#include <vector>

#include "gouge/stats/omori.hpp"

namespace gouge::stats {

/// One mainshock and its aftershocks (indices into the catalogue).
struct Sequence {
  std::size_t mainshock = 0;             ///< index of the mainshock
  std::vector<std::size_t> aftershocks;  ///< indices of its aftershocks, in time order
  double duration = 0.0;                 ///< time from the mainshock to the next mainshock (or to the end)
};

/// Splits a time-ordered catalogue (times non-decreasing, energies > 0) into sequences. The first
/// event is a mainshock; the last sequence ends at `end` (the last event time when end is NaN or
/// earlier). Throws std::invalid_argument on size mismatch, unsorted times or energies ≤ 0.
[[nodiscard]] std::vector<Sequence> mainshock_sequences(std::span<const double> times,
                                                        std::span<const double> energies, double ratio = 0.1,
                                                        double end = std::numeric_limits<double>::quiet_NaN());

/// Stacked aftershock data: elapsed times since their mainshock and one window [start, duration] per sequence.
struct StackedSequences {
  std::vector<double> elapsed;  ///< t − t_main of every aftershock with t − t_main ≥ start
  std::vector<Window> windows;  ///< [start, duration] of every sequence longer than start
};

/// Stacks the sequences (superposed epochs); aftershocks earlier than `start` after their mainshock are dropped.
[[nodiscard]] StackedSequences stack_sequences(std::span<const double> times, std::span<const Sequence> sequences,
                                               double start = 0.0);

/// The paper's waiting-time histogram and its least-squares fit n(t) = d/(1 + t)^p.
struct WaitingTimeFit {
  std::vector<double> t;      ///< geometric bin centres
  std::vector<double> n;      ///< aftershocks per unit time per sequence in each (non-empty) bin
  std::vector<std::size_t> counts; ///< aftershocks in each bin
  double d = 0.0;             ///< amplitude
  double p = 0.0;             ///< exponent
  double p_std = 0.0;         ///< least-squares standard error of p
};

/// Log-binned (bins_per_decade, edges from the smallest elapsed time) rate n(t) = count/(width·n_sequences),
/// and the straight-line fit of ln n on ln(1 + t) over the non-empty bins. Times are in the catalogue's
/// unit (the "1 +" makes the fit depend on it). Throws std::invalid_argument with fewer than 2 non-empty bins.
[[nodiscard]] WaitingTimeFit fit_waiting_times(std::span<const double> elapsed, std::size_t n_sequences,
                                               double bins_per_decade = 5.0);

/// Båth's law and productivity of the sequences, magnitudes M = (2/3) log10 E.
struct SequenceLaws {
  double bath_mean = 0.0;         ///< mean of M_main − max M_aftershock over sequences with aftershocks (Båth: ≈ 1.2)
  double bath_std = 0.0;          ///< its sample standard deviation
  std::size_t bath_n = 0;         ///< sequences with at least one aftershock
  double productivity = 0.0;      ///< slope of log10 N_aftershocks on M_main (sequences with N ≥ 1)
  double productivity_intercept = 0.0; ///< its intercept
};

/// Båth's law and productivity; NaN entries when fewer than 1 (Båth) / 2 (productivity) sequences qualify.
[[nodiscard]] SequenceLaws sequence_laws(std::span<const double> energies, std::span<const Sequence> sequences);

}  // namespace gouge::stats
