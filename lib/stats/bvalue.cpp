#include "gouge/stats/bvalue.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <numeric>
#include <stdexcept>
#include <string>

#include <fmt/format.h>

namespace gouge::stats {
namespace {

double mean(std::span<const double> x) {
  return std::accumulate(x.begin(), x.end(), 0.0) / static_cast<double>(x.size());
}

void require_sample(std::span<const double> m, std::size_t min_n, const char* what) {
  if (m.size() < min_n)
    throw std::invalid_argument(fmt::format("{}: needs at least {} magnitudes, got {}", what, min_n, m.size()));
}

// Index of a magnitude's bin on the grid of step dm, as a double (exact for |index| < 2^53 and
// never overflowing, whatever dm: an integer type overflowed for tiny dm).
double grid_key(double m, double dm) { return std::floor(m / dm + 0.5 + 1e-12); }

// Throws unless a grid from key lo to key hi has at most max_magnitude_bins bins.
void require_bins(double lo, double hi, double dm, const char* what) {
  const double bins = hi - lo + 1.0;
  if (!(bins <= static_cast<double>(max_magnitude_bins)))
    throw std::invalid_argument(fmt::format("{}: dm = {} makes {:.3g} magnitude bins, more than the limit of {}; "
                                            "choose a larger dm",
                                            what, dm, bins, max_magnitude_bins));
}

}  // namespace

BMethod parse_bmethod(std::string_view name) {
  if (name == "classic") return BMethod::classic;
  if (name == "utsu") return BMethod::utsu;
  if (name == "positive") return BMethod::positive;
  if (name == "more-positive") return BMethod::more_positive;
  throw std::invalid_argument(
      fmt::format("unknown b-value method '{}' (expected classic, utsu, positive or more-positive)", name));
}

std::string_view to_string(BMethod method) noexcept {
  switch (method) {
    case BMethod::classic: return "classic";
    case BMethod::utsu: return "utsu";
    case BMethod::positive: return "positive";
    case BMethod::more_positive: return "more-positive";
  }
  return "classic";
}

double bin_magnitude(double m, double dm) noexcept {
  return dm > 0.0 ? std::floor(m / dm + 0.5 + 1e-12) * dm : m;
}

std::vector<double> bin_magnitudes(std::span<const double> m, double dm) {
  std::vector<double> out(m.size());
  std::ranges::transform(m, out.begin(), [dm](double x) { return bin_magnitude(x, dm); });
  return out;
}

std::vector<double> magnitudes_above(std::span<const double> m, double mc, double dm) {
  std::vector<double> out;
  out.reserve(m.size());
  for (double x : m) {
    const double b = bin_magnitude(x, dm);
    if (b >= mc - dm / 2.0) out.push_back(b);
  }
  return out;
}

double beta_classic(std::span<const double> m, double mc, double dm) {
  require_sample(m, 1, "b-value");
  const double excess = mean(m) - mc;
  if (!(excess > 0.0)) throw std::invalid_argument("b-value: the magnitudes have no spread above Mc");
  return dm > 0.0 ? std::log1p(dm / excess) / dm : 1.0 / excess;
}

double beta_utsu(std::span<const double> m, double mc, double dm) {
  require_sample(m, 1, "b-value");
  const double excess = mean(m) - mc + dm / 2.0;
  if (!(excess > 0.0)) throw std::invalid_argument("b-value: the magnitudes have no spread above Mc");
  return 1.0 / excess;
}

std::vector<double> positive_differences(std::span<const double> m, double dmc, double dm) {
  std::vector<double> d;
  for (std::size_t i = 1; i < m.size(); ++i)
    if (const double x = m[i] - m[i - 1]; x >= dmc - dm / 2.0) d.push_back(x);
  return d;
}

std::vector<double> more_positive_differences(std::span<const double> m, double dmc, double dm) {
  std::vector<double> d;
  for (std::size_t i = 0; i < m.size(); ++i)
    for (std::size_t j = i + 1; j < m.size(); ++j)
      if (const double x = m[j] - m[i]; x >= dmc - dm / 2.0) {
        d.push_back(x);
        break;
      }
  return d;
}

double aki_std(double b, std::size_t n) noexcept { return b / std::sqrt(static_cast<double>(n)); }

double shi_bolt_std(std::span<const double> m, double b) {
  require_sample(m, 2, "Shi-Bolt error");
  const double mu = mean(m);
  double ss = 0.0;
  for (double x : m) ss += (x - mu) * (x - mu);
  const auto n = static_cast<double>(m.size());
  return std::numbers::ln10 * b * b * std::sqrt(ss / (n * (n - 1.0)));
}

BValue b_value(std::span<const double> magnitudes, const BValueOptions& o) {
  const std::vector<double> m = magnitudes_above(magnitudes, o.mc, o.dm);
  require_sample(m, 2, "b-value");
  const double dmc = o.dmc > 0.0 ? o.dmc : o.dm;
  std::vector<double> used;
  double beta = 0.0;
  switch (o.method) {
    case BMethod::classic: beta = beta_classic(m, o.mc, o.dm); used = m; break;
    case BMethod::utsu: beta = beta_utsu(m, o.mc, o.dm); used = m; break;
    case BMethod::positive:
    case BMethod::more_positive:
      if (!(dmc > 0.0)) throw std::invalid_argument("b-positive: dmc (or dm) must be > 0");
      used = o.method == BMethod::positive ? positive_differences(m, dmc, o.dm)
                                           : more_positive_differences(m, dmc, o.dm);
      require_sample(used, 2, "b-positive (differences)");
      beta = beta_classic(used, dmc, o.dm);
      break;
  }
  BValue r;
  r.beta = beta;
  r.b = beta / std::numbers::ln10;
  r.std = shi_bolt_std(used, r.b);
  r.aki_std = aki_std(r.b, used.size());
  r.mc = o.mc;
  r.n = m.size();
  r.n_used = used.size();
  r.a = std::log10(static_cast<double>(m.size())) + r.b * o.mc;
  return r;
}

double mc_max_curvature(std::span<const double> magnitudes, double dm, double correction) {
  if (!(dm > 0.0)) throw std::invalid_argument("Mc by maximum curvature: dm must be > 0");
  require_sample(magnitudes, 1, "Mc by maximum curvature");
  std::vector<double> idx(magnitudes.size());
  std::ranges::transform(magnitudes, idx.begin(), [dm](double x) { return grid_key(x, dm); });
  std::ranges::sort(idx);
  double best = idx.front();
  std::size_t best_count = 0;
  for (std::size_t i = 0; i < idx.size();) {
    std::size_t j = i;
    while (j < idx.size() && idx[j] == idx[i]) ++j;
    if (j - i > best_count) best_count = j - i, best = idx[i];  // first (smallest) mode wins ties
    i = j;
  }
  return best * dm + correction;
}

double mc_b_stability(std::span<const double> magnitudes, double dm, double width, std::size_t min_events) {
  if (!(dm > 0.0)) throw std::invalid_argument("Mc by b-stability: dm must be > 0");
  require_sample(magnitudes, 2, "Mc by b-stability");
  const std::vector<double> binned = bin_magnitudes(magnitudes, dm);
  const auto [lo, hi] = std::ranges::minmax(magnitudes);
  if (!(width > 0.0) || !(width / dm <= static_cast<double>(max_magnitude_bins)))
    throw std::invalid_argument(fmt::format("Mc by b-stability: width {} / dm {} must be in (0, {}]", width, dm,
                                            max_magnitude_bins));
  const long long steps = std::max(std::llround(width / dm), 1LL);
  const double first_key = grid_key(lo, dm), last_key = grid_key(hi, dm);
  require_bins(first_key, last_key, dm, "Mc by b-stability");
  if (!(std::abs(first_key) < 0x1p52) || !(std::abs(last_key) < 0x1p52))
    throw std::invalid_argument(fmt::format("Mc by b-stability: dm = {} is too small for magnitudes up to {}", dm,
                                            std::max(std::abs(lo), std::abs(hi))));
  const auto first = static_cast<long long>(first_key), last = static_cast<long long>(last_key);
  // b(Mc) and its Shi-Bolt error for every candidate; NaN where too few events.
  const auto b_at = [&](long long k, double* sigma) {
    const double mc = static_cast<double>(k) * dm;
    const std::vector<double> m = magnitudes_above(binned, mc, dm);
    if (m.size() < std::max<std::size_t>(min_events, 2) || !(mean(m) > mc)) return std::nan("");
    const double b = beta_classic(m, mc, dm) / std::numbers::ln10;
    if (sigma != nullptr) *sigma = shi_bolt_std(m, b);
    return b;
  };
  for (long long k = first; k + steps - 1 <= last; ++k) {
    double sigma = 0.0;
    const double b = b_at(k, &sigma);
    if (std::isnan(b)) break;  // fewer events at every larger Mc
    double sum = 0.0;
    bool complete = true;
    for (long long s = 0; s < steps && complete; ++s) {
      const double bs = b_at(k + s, nullptr);
      complete = !std::isnan(bs);
      sum += bs;
    }
    if (!complete) break;
    if (std::abs(sum / static_cast<double>(steps) - b) <= sigma) return static_cast<double>(k) * dm;
  }
  throw std::invalid_argument("Mc by b-stability: no stable completeness magnitude (too few events?)");
}

GutenbergRichter gutenberg_richter(std::span<const double> magnitudes, double mc, double dm) {
  if (!(dm > 0.0)) throw std::invalid_argument("Gutenberg-Richter table: dm must be > 0");
  const std::vector<double> m = magnitudes_above(magnitudes, mc, dm);
  require_sample(m, 2, "Gutenberg-Richter table");
  GutenbergRichter g;
  const double k0 = grid_key(std::ranges::min(m), dm);
  const double k1 = grid_key(std::ranges::max(m), dm);
  require_bins(k0, k1, dm, "Gutenberg-Richter table");
  const auto nbins = static_cast<std::size_t>(k1 - k0 + 1.0);
  g.magnitudes.resize(nbins);
  g.counts.assign(nbins, 0);
  g.cumulative.assign(nbins, 0);
  for (std::size_t i = 0; i < nbins; ++i) g.magnitudes[i] = (k0 + static_cast<double>(i)) * dm;
  for (double x : m) ++g.counts[std::min(static_cast<std::size_t>(std::max(grid_key(x, dm) - k0, 0.0)), nbins - 1)];
  std::size_t acc = 0;
  for (std::size_t i = nbins; i-- > 0;) g.cumulative[i] = acc += g.counts[i];
  const BValue mle = b_value(magnitudes, {.mc = mc, .dm = dm, .dmc = 0.0, .method = BMethod::classic});
  g.a = mle.a;
  g.b = mle.b;
  g.b_std = mle.std;
  // Least squares of log10 N(≥M) on M over the bins (all bins have N ≥ 1).
  double sx = 0, sy = 0, sxx = 0, sxy = 0;
  for (std::size_t i = 0; i < nbins; ++i) {
    const double x = g.magnitudes[i], y = std::log10(static_cast<double>(g.cumulative[i]));
    sx += x, sy += y, sxx += x * x, sxy += x * y;
  }
  const auto n = static_cast<double>(nbins);
  const double den = n * sxx - sx * sx;
  if (den > 0.0) {
    const double slope = (n * sxy - sx * sy) / den;
    g.b_lsq = -slope;
    g.a_lsq = (sy - slope * sx) / n;
  }
  return g;
}

double magnitude_from_energy(double energy) noexcept { return 2.0 / 3.0 * std::log10(energy); }
double magnitude_from_energy(double energy, double constant) noexcept {
  return 2.0 / 3.0 * std::log10(energy) + constant;
}

std::vector<double> magnitudes_from_energies(std::span<const double> energies, double constant) {
  std::vector<double> m(energies.size());
  for (std::size_t i = 0; i < energies.size(); ++i) {
    if (!(energies[i] > 0.0) || !std::isfinite(energies[i]))
      throw std::invalid_argument(fmt::format("magnitudes from energies: value {} ({}) is not a positive energy", i + 1,
                                              energies[i]));
    m[i] = magnitude_from_energy(energies[i], constant);
  }
  return m;
}
double energy_pdf_exponent(double b) noexcept { return 1.0 + 2.0 * b / 3.0; }
double b_from_energy_pdf_exponent(double c) noexcept { return 1.5 * (c - 1.0); }

}  // namespace gouge::stats
