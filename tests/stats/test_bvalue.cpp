// Tests of include/gouge/stats/bvalue.hpp and conditional.hpp.
// Reference numbers: /work/shared/data/stats/README.md (SeismoStats on its simulated_magnitudes.csv).
#include <gouge/stats/bvalue.hpp>
#include <gouge/stats/conditional.hpp>
#include <gouge/stats/random.hpp>
#include <gouge/stats/table.hpp>

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <numeric>
#include <stdexcept>
#include <string>
#include <vector>

namespace {
namespace gs = gouge::stats;
using Catch::Matchers::WithinAbs;
using Catch::Matchers::WithinRel;

std::vector<double> simulated(int column) {
  const auto t = gs::read_table(std::string(GOUGE_SOURCE_DIR) + "/tests/stats/data/simulated_magnitudes.csv");
  return t.columns.at(static_cast<std::size_t>(column));
}

// Continuous GR magnitudes above m0 with the given b (exponential with rate b ln 10).
std::vector<double> gr_sample(gs::Rng& rng, std::size_t n, double b, double m0) {
  std::vector<double> m(n);
  for (double& x : m) x = m0 + gs::exponential(rng, b * std::numbers::ln10);
  return m;
}
}  // namespace

TEST_CASE("b-values on SeismoStats' simulated magnitudes match the published reference") {
  const std::vector<double> m = simulated(0);  // column "b_value = 1"
  REQUIRE(m.size() == 10000);
  const auto b = [&](gs::BMethod method) {
    return gs::b_value(m, {.mc = 0.0, .dm = 0.1, .dmc = 0.3, .method = method}).b;
  };
  CHECK(std::abs(b(gs::BMethod::classic) - 0.9985052730956719) < 1e-7);
  CHECK(std::abs(b(gs::BMethod::utsu) - 0.9941299341459253) < 1e-7);
  CHECK(std::abs(b(gs::BMethod::positive) - 1.00768483769521) < 1e-7);
  CHECK(std::abs(b(gs::BMethod::more_positive) - 1.03259579513585) < 1e-7);
  CHECK(std::abs(gs::shi_bolt_std(std::span(m).first(100), 1.0) - 0.09776728958456313) < 1e-12);
}

TEST_CASE("binning rule and cut at Mc - dm/2") {
  CHECK(gs::bin_magnitude(0.25, 0.1) == Approx(0.3));   // halves round up, despite 0.25/0.1 = 2.4999...
  CHECK(gs::bin_magnitude(-0.05, 0.1) == Approx(0.0).margin(1e-15));
  CHECK(gs::bin_magnitude(1.234, 0.0) == 1.234);
  const std::vector<double> m{-0.06, -0.04, 0.0, 0.14, 0.16};
  CHECK(gs::magnitudes_above(m, 0.0, 0.1).size() == 4);
  const auto k = gs::magnitudes_above(m, 0.0, 0.1);
  CHECK(k[3] == Approx(0.2));
  CHECK(gs::parse_bmethod("more-positive") == gs::BMethod::more_positive);
  CHECK_THROWS_AS(gs::parse_bmethod("aki"), std::invalid_argument);
  CHECK_THROWS_AS(gs::b_value(std::vector<double>{1.0}, {}), std::invalid_argument);
  CHECK_THROWS_AS(gs::b_value(std::vector<double>{1.0, 1.0, 1.0}, {.mc = 1.0}), std::invalid_argument);
}

TEST_CASE("b-value estimators are unbiased and their 95% intervals cover the truth (synthetic GR)") {
  gs::Rng rng(20260101);
  const double b_true = 1.2;
  int cover_aki = 0, cover_binned = 0;
  double mean_aki = 0.0;
  const int fits = 400;
  for (int k = 0; k < fits; ++k) {
    const std::vector<double> m = gr_sample(rng, 400, b_true, 1.0);
    const auto aki = gs::b_value(m, {.mc = 1.0, .dm = 0.0});
    cover_aki += std::abs(aki.b - b_true) <= 1.96 * aki.std;
    mean_aki += aki.b / fits;
    // Binned: continuous above Mc − dm/2, then rounded to dm = 0.1: the classic estimator is the exact MLE.
    const std::vector<double> mb = gr_sample(rng, 400, b_true, 0.95);
    const auto binned = gs::b_value(mb, {.mc = 1.0, .dm = 0.1});
    cover_binned += std::abs(binned.b - b_true) <= 1.96 * binned.std;
  }
  CHECK(mean_aki == Approx(b_true * 400.0 / 399.0).epsilon(0.01));  // E[b̂] = b n/(n−1)
  CHECK(cover_aki >= 0.92 * fits);
  CHECK(cover_aki <= 0.98 * fits);
  CHECK(cover_binned >= 0.92 * fits);
  CHECK(cover_binned <= 0.98 * fits);
}

TEST_CASE("b-positive and b-more-positive recover b on an uncorrelated catalogue") {
  gs::Rng rng(7);
  const std::vector<double> m = gs::bin_magnitudes(gr_sample(rng, 20000, 0.8, 1.95), 0.1);
  for (const auto method : {gs::BMethod::positive, gs::BMethod::more_positive}) {
    const auto r = gs::b_value(m, {.mc = 2.0, .dm = 0.1, .dmc = 0.2, .method = method});
    INFO(gs::to_string(method));
    CHECK(std::abs(r.b - 0.8) < 4.0 * r.std);
    CHECK(r.n_used < r.n);
  }
  // The positive differences are those ≥ dmc − dm/2 between successive events.
  const std::vector<double> seq{1.0, 1.3, 1.2, 1.6, 1.7};
  CHECK(gs::positive_differences(seq, 0.2, 0.1).size() == 2);
  CHECK(gs::more_positive_differences(seq, 0.2, 0.1) == std::vector<double>{1.3 - 1.0, 1.6 - 1.3, 1.6 - 1.2});
}

TEST_CASE("completeness magnitude by maximum curvature and by b-stability") {
  gs::Rng rng(11);
  // GR from 0 with detection probability 10^{2(M − 1.5)} below 1.5: complete from 1.5.
  std::vector<double> m;
  for (double x : gr_sample(rng, 60000, 1.0, -0.05))
    if (x >= 1.45 || gs::uniform01(rng) < std::pow(10.0, 2.0 * (x - 1.5))) m.push_back(x);
  const double maxc = gs::mc_max_curvature(m, 0.1);
  CHECK(maxc >= 1.25);
  CHECK(maxc <= 1.55);
  CHECK(gs::mc_max_curvature(m, 0.1, 0.2) == Approx(maxc + 0.2));
  const double stab = gs::mc_b_stability(m, 0.1);
  CHECK(stab >= 1.35);
  CHECK(stab <= 1.85);
  const auto r = gs::b_value(m, {.mc = stab, .dm = 0.1});
  CHECK(std::abs(r.b - 1.0) < 4.0 * r.std);
}

TEST_CASE("Gutenberg-Richter table and the energy exponent c = 1 + 2b/3") {
  gs::Rng rng(3);
  const std::vector<double> m = gr_sample(rng, 5000, 1.0, 1.95);
  const auto g = gs::gutenberg_richter(m, 2.0, 0.1);
  CHECK(g.cumulative.front() == 5000);
  CHECK(std::accumulate(g.counts.begin(), g.counts.end(), std::size_t{0}) == 5000);
  CHECK(std::ranges::is_sorted(g.cumulative, std::greater<>()));
  CHECK(g.magnitudes.front() == Approx(2.0));
  CHECK(g.a == Approx(std::log10(5000.0) + g.b * 2.0));
  CHECK(std::abs(g.b - 1.0) < 4.0 * g.b_std);
  CHECK(std::abs(g.b_lsq - 1.0) < 0.2);
  // Energies E = 10^{1.5 M}: the continuous power-law MLE of their pdf exponent is 1 + 2b/3.
  const std::vector<double> mc = gr_sample(rng, 20000, 0.9, 0.0);
  double s = 0.0;
  for (double x : mc) s += std::log(std::pow(10.0, 1.5 * x));
  const double c_hat = 1.0 + static_cast<double>(mc.size()) / s;
  CHECK(c_hat == Approx(gs::energy_pdf_exponent(0.9)).epsilon(0.02));
  CHECK(gs::b_from_energy_pdf_exponent(gs::energy_pdf_exponent(0.9)) == Approx(0.9));
  CHECK(gs::magnitude_from_energy(1e3) == Approx(2.0));
}

TEST_CASE("Anderson-Darling normality: statistic as scipy, p-values calibrated, power on skewed data") {
  // scipy 1.10.1: scipy.stats.anderson(first 50 values of column "b_value = 1", 'norm').statistic
  const std::vector<double> m = simulated(0);
  const auto fit = gs::normal_fit(std::span(m).first(50));
  CHECK(fit.ad_statistic == Approx(3.2325452494570257).epsilon(1e-12));
  CHECK(fit.p_value < 1e-6);
  gs::Rng rng(5);
  int rejected_normal = 0, rejected_exp = 0;
  for (int k = 0; k < 400; ++k) {
    std::vector<double> x(60), y(60);
    for (double& v : x) v = 3.0 + 0.5 * gs::normal(rng);
    for (double& v : y) v = gs::exponential(rng, 1.0);
    rejected_normal += gs::normal_fit(x).p_value < 0.05;
    rejected_exp += gs::normal_fit(y).p_value < 0.05;
  }
  CHECK(rejected_normal >= 8);   // nominal 20 of 400
  CHECK(rejected_normal <= 34);
  CHECK(rejected_exp >= 390);
  CHECK(gs::anderson_darling_normal_p(0.1, 1000) > 0.9);
  CHECK(gs::anderson_darling_normal_p(500.0, 1000) == 0.0);  // no upturn of the fitted tail
  for (double a2 = 0.05; a2 < 200.0; a2 *= 1.1)
    CHECK(gs::anderson_darling_normal_p(a2 * 1.1, 100) <= gs::anderson_darling_normal_p(a2, 100));
  CHECK_THROWS_AS(gs::normal_fit(std::vector<double>(10, 1.0)), std::invalid_argument);
}

TEST_CASE("interval series: stiffness, friction and avalanche starts on a hand-made run") {
  std::vector<double> t, g, tau, fn, fs;
  for (int i = 0; i <= 1000; ++i) {
    const double ti = i;
    t.push_back(ti);
    g.push_back(1e-3 * ti);
    tau.push_back(ti < 500 ? 5.0 * 1e-3 * ti : 2.5 + 3.0 * 1e-3 * (ti - 500));
    fs.push_back(2.0 + std::sin(ti));
    fn.push_back(4.0);
  }
  const std::vector<double> starts{15.0, 15.5, 999.0, 1000.5, -3.0};
  gs::RunSeries run{t, g, tau, fn, starts};
  const auto s = gs::interval_series(run, 0.01, gs::ConditionVariable::stiffness);
  CHECK(s.dt == Approx(10.0));
  REQUIRE(s.x.size() == 100);
  CHECK(s.x[0] == Approx(5.0));
  CHECK(s.x[49] == Approx(5.0));
  CHECK(s.x[50] == Approx(3.0));
  CHECK(std::accumulate(s.starts.begin(), s.starts.end(), 0) == 2);
  CHECK(s.starts[1] == 1);
  CHECK(s.starts[99] == 1);
  run.shear = fs;
  const auto f = gs::interval_series(run, 0.01, gs::ConditionVariable::friction);
  CHECK(f.x[3] == Approx((2.0 + std::sin(40.0)) / 4.0));
  std::vector<double> bad_t = t;
  bad_t[7] = bad_t[6];
  run.time = bad_t;
  CHECK_THROWS_AS(gs::interval_series(run, 0.01, gs::ConditionVariable::friction), std::invalid_argument);
}

TEST_CASE("conditional probabilities: Bayes equals direct counting, planted log dependence is recovered") {
  gs::Rng rng(99);
  const std::size_t n = 200000;
  const double q_true = -0.3, r_true = 0.5;
  std::vector<double> x(n);
  std::vector<std::uint8_t> a(n, 0);
  for (std::size_t k = 0; k < n; ++k) {
    x[k] = 1.0 + 9.0 * gs::uniform01(rng);
    if (k > 0) a[k] = gs::uniform01(rng) < q_true * std::log10(x[k - 1]) + r_true;
  }
  const auto c = gs::conditional_probabilities(x, a, 20);
  REQUIRE(c.p_x.size() == 20);
  CHECK(c.n_pairs == n - 1);
  CHECK(c.p_a == Approx(static_cast<double>(std::accumulate(a.begin() + 1, a.end(), std::size_t{0})) / (n - 1.0)));
  for (std::size_t b = 0; b < 20; ++b) CHECK(c.p_a_given_x_bayes[b] == Approx(c.p_a_given_x_direct[b]).epsilon(1e-12));
  CHECK(std::accumulate(c.p_x.begin(), c.p_x.end(), 0.0) == Approx(1.0));
  CHECK(std::accumulate(c.p_x_given_a.begin(), c.p_x_given_a.end(), 0.0) == Approx(1.0));
  CHECK(c.q == Approx(q_true).margin(0.03));
  CHECK(c.r == Approx(r_true).margin(0.03));
  // x preceding avalanches is not normal here (uniform weighted by a decreasing line).
  REQUIRE(c.has_normal_fit);
  CHECK(c.x_given_a.p_value < 0.01);
  // Normal x: P(x|A) passes the normality test when avalanches do not depend on x.
  for (std::size_t k = 0; k < 2000; ++k) x[k] = 0.6 + 0.05 * gs::normal(rng), a[k] = gs::uniform01(rng) < 0.2;
  const auto flat = gs::conditional_probabilities(std::span(x).first(2000), std::span(a).first(2000), 10);
  CHECK(flat.x_given_a.p_value > 0.01);
  CHECK(flat.x_given_a.mean == Approx(0.6).margin(0.01));
  CHECK_THROWS_AS(gs::conditional_probabilities(x, std::vector<std::uint8_t>(n, 0), 20), std::invalid_argument);
}

TEST_CASE("conditional probabilities end to end: a planted dependence on F_s/F_n in a time series") {
  // Intervals of 10 time units (strain rate 1e-3, dgamma 0.01); F_s/F_n = v_k at the end of interval k,
  // and interval k + 1 starts an avalanche with probability q log10(v_k) + r.
  gs::Rng rng(31);
  const std::size_t n = 20000;
  const double q_true = 0.4, r_true = 0.1;
  std::vector<double> v(n), t, g, fs, fn, starts;
  for (double& x : v) x = 1.0 + 9.0 * gs::uniform01(rng);
  for (std::size_t i = 0; i <= 10 * n; ++i) {
    const auto k = i == 0 ? 0 : (i - 1) / 10;  // the sample at t = 10(k+1) closes interval k
    t.push_back(static_cast<double>(i)), g.push_back(1e-3 * static_cast<double>(i));
    fs.push_back(0.1 * v[k]), fn.push_back(0.1);
  }
  for (std::size_t k = 0; k + 1 < n; ++k)
    if (gs::uniform01(rng) < q_true * std::log10(v[k]) + r_true) starts.push_back(10.0 * static_cast<double>(k + 1) + 5.0);
  const gs::RunSeries run{t, g, fs, fn, starts};
  const auto s = gs::interval_series(run, 0.01, gs::ConditionVariable::friction);
  REQUIRE(s.x.size() == n);
  CHECK(s.x[7] == Approx(v[7]));
  CHECK(static_cast<std::size_t>(std::accumulate(s.starts.begin(), s.starts.end(), 0)) == starts.size());
  const auto c = gs::conditional_probabilities(s.x, s.starts, 10);
  CHECK(c.n_avalanche == starts.size());
  CHECK(c.q == Approx(q_true).margin(0.05));
  CHECK(c.r == Approx(r_true).margin(0.05));
}

TEST_CASE("conditional probabilities: range, log and quantile bins") {
  // A skewed x (log-normal): equal-width bins over the whole range put nearly everything in the
  // first bins, as in the paper's time series; quantile bins spread the pairs evenly.
  gs::Rng rng(77);
  const std::size_t n = 4000;
  std::vector<double> x(n);
  std::vector<std::uint8_t> a(n, 0);
  for (std::size_t k = 0; k < n; ++k) {
    x[k] = std::exp(1.2 * gs::normal(rng));
    if (k > 0) a[k] = gs::uniform01(rng) < std::clamp(0.2 + 0.1 * std::log10(x[k - 1]), 0.01, 0.99) ? 1 : 0;
  }
  const auto linear = gs::conditional_probabilities(x, a, 20);
  // The default layout is unchanged by the new overload.
  gs::ConditionalOptions o;
  const auto same = gs::conditional_probabilities(x, a, o);
  CHECK(same.edges == linear.edges);
  CHECK(same.count_x == linear.count_x);
  CHECK(same.n_outside == 0);
  CHECK(linear.count_x[0] + linear.count_x[1] > n / 2);

  o.binning = gs::Binning::quantile;
  const auto q = gs::conditional_probabilities(x, a, o);
  REQUIRE(q.count_x.size() == 20);
  for (const std::size_t count : q.count_x) CHECK(count >= (n - 1) / 20 - 1);
  for (const std::size_t count : q.count_x) CHECK(count <= (n - 1) / 20 + 2);
  for (std::size_t b = 0; b < q.count_x.size(); ++b)
    if (q.count_x[b] > 0) CHECK_THAT(q.p_a_given_x_bayes[b], WithinAbs(q.p_a_given_x_direct[b], 1e-12));
  // The planted P(A|x) = 0.2 + 0.1 log10 x is recovered from the evenly filled bins.
  CHECK_THAT(q.q, WithinAbs(0.1, 0.04));

  o.binning = gs::Binning::log;
  const auto l = gs::conditional_probabilities(x, a, o);
  REQUIRE(l.edges.size() == 21);
  for (std::size_t b = 1; b + 1 < l.edges.size(); ++b)
    CHECK_THAT(l.edges[b + 1] / l.edges[b], WithinRel(l.edges[1] / l.edges[0], 1e-9));
  for (std::size_t b = 0; b < l.centres.size(); ++b)
    CHECK_THAT(l.centres[b], WithinRel(std::sqrt(l.edges[b] * l.edges[b + 1]), 1e-12));

  // A range leaves the pairs outside it out of every probability, and counts them.
  o.binning = gs::Binning::linear;
  o.lo = 0.5;
  o.hi = 2.0;
  const auto r = gs::conditional_probabilities(x, a, o);
  std::size_t inside = 0, inside_a = 0;
  for (std::size_t k = 1; k < n; ++k)
    if (x[k - 1] >= 0.5 && x[k - 1] <= 2.0) ++inside, inside_a += a[k];
  CHECK(r.n_pairs == inside);
  CHECK(r.n_outside == n - 1 - inside);
  CHECK(r.n_avalanche == inside_a);
  CHECK(r.edges.front() == 0.5);
  CHECK(r.edges.back() == 2.0);
  std::size_t total = 0;
  for (const std::size_t count : r.count_x) total += count;
  CHECK(total == inside);
  REQUIRE(r.pair_bin.size() == n - 1);
  for (std::size_t k = 1; k < n; ++k) {
    const std::ptrdiff_t b = r.pair_bin[k - 1];
    if (x[k - 1] < 0.5 || x[k - 1] > 2.0) {
      CHECK(b == -1);
    } else {
      REQUIRE(b >= 0);
      CHECK(x[k - 1] >= r.edges[static_cast<std::size_t>(b)]);
      CHECK(x[k - 1] <= r.edges[static_cast<std::size_t>(b) + 1]);
    }
  }
  // Log bins need a positive range; an empty range is refused.
  o.binning = gs::Binning::log;
  o.lo = -1.0;
  CHECK_THROWS_AS(gs::conditional_probabilities(x, a, o), std::invalid_argument);
  o.lo = 3.0;
  o.hi = 2.0;
  CHECK_THROWS_AS(gs::conditional_probabilities(x, a, o), std::invalid_argument);
  CHECK(gs::parse_binning("quantile") == gs::Binning::quantile);
  CHECK_THROWS_AS(gs::parse_binning("equal"), std::invalid_argument);
}

TEST_CASE("energies to magnitudes: M = (2/3) log10 E + constant") {
  CHECK_THAT(gs::magnitude_from_energy(1e3, 0.0), WithinAbs(2.0, 1e-14));
  CHECK_THAT(gs::magnitude_from_energy(1e3, -3.2), WithinAbs(2.0 - 3.2, 1e-14));
  CHECK(gs::magnitude_from_energy(1e6) == gs::magnitude_from_energy(1e6, 0.0));
  const auto m = gs::magnitudes_from_energies(std::vector<double>{1.0, 1e3, 1e-3}, 1.0);
  REQUIRE(m.size() == 3);
  CHECK_THAT(m[0], WithinAbs(1.0, 1e-14));
  CHECK_THAT(m[1], WithinAbs(3.0, 1e-14));
  CHECK_THAT(m[2], WithinAbs(-1.0, 1e-14));
  CHECK_THROWS_AS(gs::magnitudes_from_energies(std::vector<double>{1.0, 0.0}), std::invalid_argument);
  // Energies of a GR catalogue (E = 10^{1.5 M}) give back its b, whatever the constant.
  gs::Rng rng(17);
  const auto mags = gr_sample(rng, 5000, 1.0, 2.0);
  std::vector<double> energy;
  for (const double x : mags) energy.push_back(std::pow(10.0, 1.5 * x));
  const auto back = gs::magnitudes_from_energies(energy, 0.0);
  const auto b0 = gs::b_value(back, {.mc = 2.0, .dm = 0.0});
  const auto b1 = gs::b_value(gs::magnitudes_from_energies(energy, -3.2), {.mc = 2.0 - 3.2, .dm = 0.0});
  CHECK_THAT(b0.b, WithinAbs(1.0, 4.0 * b0.std));
  CHECK_THAT(b1.b, WithinRel(b0.b, 1e-9));
}
