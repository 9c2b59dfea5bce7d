// Tests of include/gouge/stats/special.hpp, powerlaw.hpp and binning.hpp.
#include <gouge/stats/binning.hpp>
#include <gouge/stats/powerlaw.hpp>
#include <gouge/stats/random.hpp>
#include <gouge/stats/special.hpp>
#include <gouge/stats/table.hpp>

#include <catch2/catch.hpp>

#include <cmath>
#include <numbers>
#include <string>

namespace {
namespace gs = gouge::stats;
using Catch::Matchers::WithinAbs;
using Catch::Matchers::WithinRel;

std::vector<double> data_file(const std::string& name) {
  return gs::read_column(std::string(GOUGE_SOURCE_DIR) + "/tests/stats/data/" + name);
}

gs::PowerLawOptions options(bool discrete, std::optional<double> xmin = {}) {
  gs::PowerLawOptions o;
  o.discrete = discrete;
  o.xmin = xmin;
  return o;
}

std::vector<double> pareto_sample(std::uint64_t seed, std::size_t n, double xmin, double alpha) {
  gs::Rng rng = gs::stream_rng(seed, 0);
  std::vector<double> x(n);
  for (double& v : x) v = gs::pareto(rng, xmin, alpha);
  return x;
}
}  // namespace

TEST_CASE("special: Hurwitz zeta against closed forms and its recurrence") {
  const double pi = std::numbers::pi;
  CHECK_THAT(gs::hurwitz_zeta(2.0, 1.0), WithinRel(pi * pi / 6.0, 1e-14));
  CHECK_THAT(gs::hurwitz_zeta(4.0, 1.0), WithinRel(std::pow(pi, 4) / 90.0, 1e-14));
  // ζ(s, 1/2) = (2^s − 1) ζ(s); ζ(3) = 1.2020569031595942.
  CHECK_THAT(gs::hurwitz_zeta(3.0, 0.5), WithinRel(7.0 * 1.2020569031595942, 1e-14));
  // ζ(s, q) − ζ(s, q + 1) = q^−s across the switch from direct terms to Euler-Maclaurin.
  for (const double q : {0.3, 7.0, 13.2, 14.5, 400.0, 1e6})
    for (const double s : {1.05, 1.5, 2.5, 6.0})
      CHECK_THAT(gs::hurwitz_zeta(s, q) - gs::hurwitz_zeta(s, q + 1.0),
                 WithinAbs(std::pow(q, -s), 1e-14 * gs::hurwitz_zeta(s, q)));
  // ζ'(2) = −0.93754825431584375 (d/ds ζ(s) at s = 2).
  const auto z = gs::hurwitz_zeta_derivatives(2.0, 1.0);
  CHECK_THAT(z.d1, WithinRel(-0.93754825431584375, 1e-13));
  // Second derivative against a central difference of the first.
  const double h = 1e-5;
  const double d2 = (gs::hurwitz_zeta_derivatives(2.7 + h, 3.0).d1 - gs::hurwitz_zeta_derivatives(2.7 - h, 3.0).d1) / (2 * h);
  CHECK_THAT(gs::hurwitz_zeta_derivatives(2.7, 3.0).d2, WithinRel(d2, 1e-7));
  CHECK(std::isnan(gs::hurwitz_zeta(1.0, 1.0)));
  CHECK(std::isnan(gs::hurwitz_zeta(2.0, 0.0)));
}

TEST_CASE("special: upper incomplete gamma for positive, zero and negative s") {
  for (const double x : {0.05, 0.5, 1.2, 1.5, 3.0, 20.0}) {
    INFO("x = " << x);
    const double ex = std::exp(-x);
    CHECK_THAT(gs::upper_incomplete_gamma(1.0, x), WithinRel(ex, 1e-13));
    const double g_half = std::sqrt(std::numbers::pi) * std::erfc(std::sqrt(x));
    CHECK_THAT(gs::upper_incomplete_gamma(0.5, x), WithinRel(g_half, 1e-12));
    // Γ(−1/2, x) = (Γ(1/2, x) − x^−1/2 e^−x) / (−1/2), Γ(−3/2, x) likewise from it.
    const double g_mhalf = (g_half - std::pow(x, -0.5) * ex) / -0.5;
    CHECK_THAT(gs::upper_incomplete_gamma(-0.5, x), WithinRel(g_mhalf, 1e-11));
    CHECK_THAT(gs::upper_incomplete_gamma(-1.5, x), WithinRel((g_mhalf - std::pow(x, -1.5) * ex) / -1.5, 1e-11));
    CHECK_THAT(gs::log_upper_incomplete_gamma(-1.5, x), WithinRel(std::log(gs::upper_incomplete_gamma(-1.5, x)), 1e-12));
  }
  // E1(1) = Γ(0, 1) = 0.21938393439552027; E1(0.5) = 0.5597735947761608.
  CHECK_THAT(gs::upper_incomplete_gamma(0.0, 1.0), WithinRel(0.21938393439552027, 1e-13));
  CHECK_THAT(gs::upper_incomplete_gamma(0.0, 0.5), WithinRel(0.5597735947761608, 1e-13));
  // Γ(−1, x) = e^−x/x − E1(x).
  CHECK_THAT(gs::upper_incomplete_gamma(-1.0, 0.5), WithinRel(std::exp(-0.5) / 0.5 - 0.5597735947761608, 1e-12));
  CHECK(std::isnan(gs::upper_incomplete_gamma(2.0, 0.0)));
  // ln(1 − Φ(z)) in the far tail: 1 − Φ(10) = 7.619853024160527e-24.
  CHECK_THAT(gs::log_normal_sf(10.0), WithinRel(std::log(7.619853024160527e-24), 1e-12));
  CHECK_THAT(gs::log_normal_sf(1.0), WithinRel(std::log(0.15865525393145707), 1e-13));
}

TEST_CASE("powerlaw: reference fits of the plfit and Clauset data sets") {
  SECTION("continuous_data.txt") {
    const auto f = gs::fit_power_law(data_file("continuous_data.txt"));
    CHECK(f.xmin == 1.4362829);
    CHECK(f.n_tail == 5844);
    CHECK_THAT(f.alpha, WithinRel(2.53282, 1e-4));
    CHECK_THAT(f.ks_distance, WithinAbs(0.00712, 5e-6));
    CHECK_THAT(f.loglikelihood, WithinAbs(-9276.42, 5e-3));
    CHECK_THAT(f.sigma, WithinRel((f.alpha - 1) / std::sqrt(5844.0), 1e-12));
  }
  SECTION("discrete_data.txt") {
    const auto f = gs::fit_power_law(data_file("discrete_data.txt"), options(true));
    CHECK(f.xmin == 2.0);
    CHECK(f.n_tail == 5457);
    CHECK_THAT(f.alpha, WithinRel(2.5833, 1e-4));
    CHECK_THAT(f.ks_distance, WithinAbs(0.00433, 5e-6));
    CHECK_THAT(f.loglikelihood, WithinAbs(-9155.617, 5e-4));
  }
  SECTION("words.txt (Moby Dick)") {
    const auto f = gs::fit_power_law(data_file("words.txt"), options(true));
    CHECK(f.xmin == 7.0);
    CHECK(f.n_tail == 2958);
    CHECK_THAT(f.alpha, WithinRel(1.95273, 1e-4));
    CHECK_THAT(f.ks_distance, WithinAbs(0.00825, 5e-6));
    CHECK_THAT(f.loglikelihood, WithinAbs(-11753.82, 5e-3));
  }
  SECTION("blackouts.txt x 1e-3") {
    auto x = data_file("blackouts.txt");
    for (double& v : x) v *= 1e-3;
    const auto f = gs::fit_power_law(x);
    CHECK(f.xmin == 230.0);
    CHECK(f.n_tail == 59);
    CHECK_THAT(f.alpha, WithinRel(2.27264, 1e-4));
    CHECK_THAT(f.ks_distance, WithinAbs(0.0607, 5e-5));
    CHECK_THAT(f.loglikelihood, WithinAbs(-411.98, 5e-3));
  }
}

TEST_CASE("powerlaw: the pruned xmin search equals the full exponent-against-xmin curve") {
  for (const bool discrete : {false, true}) {
    const auto x = data_file(discrete ? "words.txt" : "continuous_data.txt");
    const auto curve = gs::scan_xmin(x, discrete);
    REQUIRE(curve.size() > 100);
    auto best = curve.front();
    for (const auto& p : curve)
      if (p.ks_distance < best.ks_distance) best = p;
    const auto f = gs::fit_power_law(x, options(discrete));
    CHECK(f.xmin == best.xmin);
    CHECK(f.alpha == best.alpha);
    CHECK(f.ks_distance == best.ks_distance);
    // A fixed xmin reproduces the same fit.
    const auto fixed = gs::fit_power_law(x, options(discrete, f.xmin));
    CHECK(fixed.alpha == f.alpha);
    CHECK(fixed.ks_distance == f.ks_distance);
  }
}

TEST_CASE("powerlaw: MLE bias (alpha-1)/(n-1) and 95% interval coverage on synthetic samples") {
  constexpr double alpha = 2.5;
  SECTION("bias with n = 50") {
    constexpr std::size_t n = 50, fits = 4000;
    double sum = 0.0, sum2 = 0.0;
    for (std::size_t k = 0; k < fits; ++k) {
      const double a = gs::fit_power_law(pareto_sample(k, n, 1.0, alpha), options(false, 1.0)).alpha;
      sum += a;
      sum2 += a * a;
    }
    const double mean = sum / fits;
    const double se = std::sqrt((sum2 / fits - mean * mean) / fits);
    const double bias = (alpha - 1.0) / (n - 1.0);
    CHECK(std::abs(mean - alpha - bias) < 4.0 * se);
    CHECK(mean - alpha > bias - 4.0 * se);
    CHECK(bias > 6.0 * se);  // the bias is resolved, not lost in the noise
  }
  SECTION("coverage, continuous and discrete") {
    for (const bool discrete : {false, true}) {
      INFO("discrete " << discrete);
      constexpr std::size_t n = 400, fits = 1000;
      gs::DiscretePowerLawSampler sampler(1.0, alpha);
      std::size_t covered = 0;
      for (std::size_t k = 0; k < fits; ++k) {
        gs::Rng rng = gs::stream_rng(99, k);
        std::vector<double> x(n);
        for (double& v : x) v = discrete ? sampler(rng) : gs::pareto(rng, 1.0, alpha);
        const auto f = gs::fit_power_law(x, options(discrete, 1.0));
        covered += std::abs(f.alpha - alpha) < 1.959964 * f.sigma ? 1U : 0U;
      }
      const double coverage = static_cast<double>(covered) / fits;
      CHECK(coverage >= 0.93);
      CHECK(coverage <= 0.97);
    }
  }
}

TEST_CASE("powerlaw: discrete sampler has the zeta probabilities") {
  gs::DiscretePowerLawSampler sampler(3.0, 2.2);
  gs::Rng rng = gs::stream_rng(5, 0);
  constexpr int n = 200000;
  int at3 = 0, at4 = 0, big = 0, invalid = 0;
  for (int i = 0; i < n; ++i) {
    const double x = sampler(rng);
    invalid += x < 3.0 || x != std::floor(x) ? 1 : 0;
    at3 += x == 3.0 ? 1 : 0;
    at4 += x == 4.0 ? 1 : 0;
    big += x >= 1000.0 ? 1 : 0;
  }
  CHECK(invalid == 0);
  const double z = gs::hurwitz_zeta(2.2, 3.0);
  const double p3 = std::pow(3.0, -2.2) / z, p4 = std::pow(4.0, -2.2) / z, pbig = gs::hurwitz_zeta(2.2, 1000.0) / z;
  CHECK(std::abs(at3 / double(n) - p3) < 5 * std::sqrt(p3 * (1 - p3) / n));
  CHECK(std::abs(at4 / double(n) - p4) < 5 * std::sqrt(p4 * (1 - p4) / n));
  CHECK(std::abs(big / double(n) - pbig) < 5 * std::sqrt(pbig * (1 - pbig) / n));
}

TEST_CASE("powerlaw: xmin scan finds the start of a power-law tail above a different body") {
  auto x = pareto_sample(3, 3000, 1.0, 2.5);
  gs::Rng rng = gs::stream_rng(3, 1);
  for (int i = 0; i < 1500; ++i) x.push_back(0.1 + 0.9 * gs::uniform01(rng));
  const auto f = gs::fit_power_law(x);
  CHECK(f.xmin >= 0.9);
  CHECK(f.xmin <= 1.5);
  CHECK(std::abs(f.alpha - 2.5) < 4.0 * f.sigma);
}

TEST_CASE("powerlaw: bootstrap is reproducible and independent of the thread count") {
  const auto x = pareto_sample(11, 300, 1.0, 2.2);
  const auto f = gs::fit_power_law(x);
  const auto one = gs::bootstrap_power_law(x, f, {}, {.sets = 60, .seed = 7, .threads = 1});
  const auto two = gs::bootstrap_power_law(x, f, {}, {.sets = 60, .seed = 7, .threads = 2});
  const auto other = gs::bootstrap_power_law(x, f, {}, {.sets = 60, .seed = 8, .threads = 2});
  CHECK(one.ks_distances == two.ks_distances);
  CHECK(one.p_value == two.p_value);
  CHECK(one.ks_distances != other.ks_distances);
  CHECK(one.p_value > 0.05);  // data drawn from a power law: not rejected
  CHECK(one.p_value < 1.0);
  // Exponential data above a fixed xmin is rejected.
  gs::Rng rng = gs::stream_rng(12, 0);
  std::vector<double> e(400);
  for (double& v : e) v = 1.0 + gs::exponential(rng, 1.0);
  const gs::PowerLawOptions fixed = options(false, 1.0);
  const auto fe = gs::fit_power_law(e, fixed);
  CHECK(gs::bootstrap_power_law(e, fe, fixed, {.sets = 40, .seed = 1, .threads = 2}).p_value < 0.05);
  // Discrete, on Moby Dick.
  const auto w = data_file("words.txt");
  const gs::PowerLawOptions discrete = options(true);
  const auto fw = gs::fit_power_law(w, discrete);
  const auto w1 = gs::bootstrap_power_law(w, fw, discrete, {.sets = 12, .seed = 3, .threads = 1});
  const auto w2 = gs::bootstrap_power_law(w, fw, discrete, {.sets = 12, .seed = 3, .threads = 2});
  CHECK(w1.ks_distances == w2.ks_distances);
}

TEST_CASE("powerlaw: bootstrap interval of alpha covers the truth and does not depend on the threads") {
  // Fixed xmin: the percentile interval has about the width of ±1.96σ and covers α ≈ 95% of the time.
  const double alpha = 2.5;
  const std::size_t n = 200, fits = 120;
  std::size_t covered = 0;
  double width = 0.0;
  for (std::size_t k = 0; k < fits; ++k) {
    const auto x = pareto_sample(500 + k, n, 1.0, alpha);
    const auto ci = gs::bootstrap_alpha_interval(x, options(false, 1.0), {.sets = 200, .seed = k, .threads = 1});
    REQUIRE(ci.failed == 0);
    REQUIRE(ci.lower < ci.median);
    REQUIRE(ci.median < ci.upper);
    covered += ci.lower <= alpha && alpha <= ci.upper ? 1U : 0U;
    width += (ci.upper - ci.lower) / static_cast<double>(fits);
  }
  const double sigma = (alpha - 1.0) / std::sqrt(static_cast<double>(n));
  CHECK(covered >= 104);  // ≥ 87% of 120 (95% expected; the percentile interval is slightly narrow at n = 200)
  CHECK(covered <= 119);
  CHECK_THAT(width, WithinRel(2 * 1.96 * sigma, 0.2));
  // With the xmin search (a log-normal-ish body below a tail from 3): thread count does not matter.
  auto x = pareto_sample(61, 400, 3.0, 2.2);
  gs::Rng rng = gs::stream_rng(61, 1);
  for (int i = 0; i < 200; ++i) x.push_back(1.0 + 2.0 * gs::uniform01(rng));
  const auto one = gs::bootstrap_alpha_interval(x, {}, {.sets = 50, .seed = 4, .threads = 1});
  const auto two = gs::bootstrap_alpha_interval(x, {}, {.sets = 50, .seed = 4, .threads = 2});
  REQUIRE(one.alphas == two.alphas);
  REQUIRE(one.xmins == two.xmins);
  CHECK(one.lower < 2.2);
  CHECK(one.upper > 2.2);
  REQUIRE_THROWS_AS(gs::bootstrap_alpha_interval(x, {}, {.sets = 5}, 1.0), std::invalid_argument);
}

TEST_CASE("powerlaw: likelihood-ratio tests") {
  SECTION("Moby Dick (Clauset et al. 2009, table 6.2)") {
    const auto w = data_file("words.txt");
    const auto f = gs::fit_power_law(w, options(true));
    const auto ex = gs::compare_power_law(w, f, gs::Alternative::exponential);
    // Quoted: normalised R 9.09, p 0.00 (discrete exponential here: 9.14, see docs/statistics.md).
    CHECK_THAT(ex.normalized_ratio, WithinAbs(9.09, 0.1));
    CHECK(ex.p_value < 1e-10);
    const auto ln = gs::compare_power_law(w, f, gs::Alternative::lognormal);
    // Quoted: 0.395, p 0.69: the two cannot be told apart (the log-normal fit degenerates
    // towards a power law, mu -> -infinity; the exact R depends on where it stops).
    CHECK(ln.normalized_ratio > 0.0);
    CHECK(ln.normalized_ratio < 1.0);
    CHECK(ln.p_value > 0.5);
    const auto cut = gs::compare_power_law(w, f, gs::Alternative::truncated_power_law);
    CHECK(cut.nested);
    CHECK(cut.ratio <= 1e-9);  // the cutoff model nests the power law: it cannot be worse
    CHECK_THAT(cut.p_value, WithinRel(std::erfc(std::sqrt(std::abs(cut.ratio))), 1e-12));
  }
  SECTION("alternatives recover their parameters and win on their own data") {
    gs::Rng rng = gs::stream_rng(21, 0);
    std::vector<double> expo(3000), weib(20000), logn(3000);
    for (double& v : expo) v = 2.0 + gs::exponential(rng, 1.5);
    for (double& v : weib) v = std::pow(1.0 + gs::exponential(rng, 2.0), 1.0 / 0.5);  // beta 0.5, lambda 2 above 1
    for (double& v : logn) v = std::exp(1.0 + 0.7 * gs::normal(rng));
    const auto fe = gs::fit_power_law(expo, options(false, 2.0));
    const auto re = gs::compare_power_law(expo, fe, gs::Alternative::exponential);
    CHECK_THAT(re.parameters[0], WithinRel(1.5, 0.05));
    CHECK(re.normalized_ratio < -5.0);
    const auto fw = gs::fit_power_law(weib, options(false, 1.0));
    const auto rw = gs::compare_power_law(weib, fw, gs::Alternative::stretched_exponential);
    CHECK_THAT(rw.parameters[0], WithinRel(0.5, 0.08));  // sd about 0.013 at n = 20000
    CHECK_THAT(rw.parameters[1], WithinRel(2.0, 0.12));
    CHECK(rw.normalized_ratio < -3.0);
    const double lo = std::exp(0.5);
    const auto fl = gs::fit_power_law(logn, options(false, lo));
    const auto rl = gs::compare_power_law(logn, fl, gs::Alternative::lognormal);
    CHECK_THAT(rl.parameters[0], WithinAbs(1.0, 0.1));
    CHECK_THAT(rl.parameters[1], WithinRel(0.7, 0.08));
    CHECK(rl.normalized_ratio < -3.0);
    // Power-law data with a cutoff model: lambda near 0, no significant improvement.
    const auto p = pareto_sample(22, 3000, 1.0, 2.5);
    const auto fp = gs::fit_power_law(p, options(false, 1.0));
    const auto rc = gs::compare_power_law(p, fp, gs::Alternative::truncated_power_law);
    CHECK(rc.ratio <= 1e-9);
    CHECK(rc.p_value > 0.01);
  }
}

TEST_CASE("powerlaw: doubly truncated power law") {
  gs::Rng rng = gs::stream_rng(31, 0);
  for (const double alpha : {1.0, 1.5, 2.7}) {
    INFO("alpha " << alpha);
    const double xmin = 1.0, xmax = 100.0, u = 1.0 - alpha;
    std::vector<double> x(4000);
    for (double& v : x) {
      const double r = gs::uniform01(rng);
      // Inverse CDF: ((x/xmin)^u − 1)/((xmax/xmin)^u − 1) = r (log-uniform at u = 0).
      v = u == 0.0 ? xmin * std::pow(xmax / xmin, r) : xmin * std::pow(1.0 + r * (std::pow(xmax / xmin, u) - 1.0), 1.0 / u);
    }
    const auto f = gs::fit_doubly_truncated_power_law(x, xmin, xmax);
    CHECK(f.n_tail == 4000);
    CHECK(std::abs(f.alpha - alpha) < 4.0 * f.sigma);
    CHECK(f.sigma < 0.05);
    CHECK(f.ks_distance < 0.03);
  }
  CHECK_THROWS_AS(gs::fit_doubly_truncated_power_law(std::vector<double>{1, 2, 3}, 5.0, 2.0), std::invalid_argument);
}

TEST_CASE("powerlaw: robustness on awkward data") {
  for (const char* name : {"underflow_regression_test_1.txt", "underflow_regression_test_2.txt", "karate.dat"}) {
    for (const bool discrete : {false, true}) {
      INFO(name << " discrete " << discrete);
      const auto x = data_file(name);
      const auto f = gs::fit_power_law(x, options(discrete));
      CHECK(std::isfinite(f.alpha));
      CHECK(f.alpha > 1.0);
      CHECK(std::isfinite(f.sigma));
      CHECK(std::isfinite(f.loglikelihood));
      CHECK(f.ks_distance > 0.0);
      CHECK(f.ks_distance < 0.5);
      CHECK(f.n_tail >= 2);
      for (const auto alt : {gs::Alternative::exponential, gs::Alternative::stretched_exponential,
                             gs::Alternative::lognormal, gs::Alternative::truncated_power_law}) {
        const auto r = gs::compare_power_law(x, f, alt);
        CHECK(std::isfinite(r.normalized_ratio));
        CHECK(r.p_value >= 0.0);
        CHECK(r.p_value <= 1.0);
      }
    }
  }
  CHECK_THROWS_AS(gs::fit_power_law(std::vector<double>{1, 2, -3}), std::invalid_argument);
  CHECK_THROWS_AS(gs::fit_power_law(std::vector<double>{1, 2.5}, options(true)), std::invalid_argument);
  CHECK_THROWS_AS(gs::fit_power_law(std::vector<double>{4, 4, 4}), std::invalid_argument);
}

TEST_CASE("binning: log bins, CCDF and the least-squares slope") {
  const auto x = pareto_sample(41, 200000, 1.0, 2.5);
  const auto bins = gs::log_binned_pdf(x, 5.0);
  REQUIRE(bins.size() > 10);
  double mass = 0.0;
  std::size_t total = 0;
  for (std::size_t i = 0; i < bins.size(); ++i) {
    CHECK(bins[i].count > 0);
    CHECK_THAT(bins[i].upper / bins[i].lower, WithinRel(std::pow(10.0, 0.2), 1e-12));
    CHECK_THAT(bins[i].centre, WithinRel(std::sqrt(bins[i].lower * bins[i].upper), 1e-14));
    mass += bins[i].density * (bins[i].upper - bins[i].lower);
    total += bins[i].count;
  }
  CHECK(total == x.size());
  CHECK_THAT(mass, WithinRel(1.0, 1e-12));
  CHECK_THAT(bins.front().lower, WithinRel(*std::min_element(x.begin(), x.end()), 1e-15));
  // The well-populated bins follow density (α−1) x^−α: least-squares slope close to −α.
  std::vector<gs::LogBin> populated;
  for (const auto& b : bins)
    if (b.count >= 100) populated.push_back(b);
  const auto line = gs::least_squares_loglog(populated);
  CHECK_THAT(line.slope, WithinAbs(-2.5, 0.05));
  CHECK(line.r_squared > 0.99);
  // Empty bins are dropped: two clusters a decade apart.
  const auto gap = gs::log_binned_pdf(std::vector<double>{1, 1.1, 100, 110}, 2.0);
  CHECK(gap.size() == 2);
  const auto c = gs::ccdf(std::vector<double>{3, 1, 2, 2});
  REQUIRE(c.size() == 3);
  CHECK(c[0].x == 1.0);
  CHECK(c[0].probability == 1.0);
  CHECK(c[1].probability == 0.75);
  CHECK(c[2].probability == 0.25);
  const auto exact = gs::least_squares(std::vector<double>{0, 1, 2}, std::vector<double>{1, 3, 5});
  CHECK_THAT(exact.slope, WithinRel(2.0, 1e-14));
  CHECK_THAT(exact.intercept, WithinRel(1.0, 1e-14));
  CHECK(exact.r_squared == 1.0);
  CHECK_THROWS_AS(gs::log_binned_pdf(std::vector<double>{1, -1}), std::invalid_argument);
}

TEST_CASE("binning: log-binned slopes per bin and per unit x against the MLE exponent") {
  // docs/statistics.md §4: for p(x) ∝ x^−α the per-unit-x slope estimates −α, the per-bin slope
  // 1 − α (the paper's "number of avalanches" on logarithmic bins), and they differ by exactly 1.
  for (const double alpha : {1.5, 1.87, 2.5}) {
    INFO("alpha " << alpha);
    const auto x = pareto_sample(43, 200000, 1.0, alpha);
    const auto s = gs::log_binned_slopes(x, 5.0);
    INFO("per bin " << s.per_bin.slope << " +- " << s.per_bin.std_error << ", per unit x " << s.per_unit_x.slope
                    << ", bins " << s.bins.size());
    CHECK(s.n == x.size());
    CHECK(s.x0 == *std::min_element(x.begin(), x.end()));
    CHECK_THAT(s.per_unit_x.slope, WithinAbs(-alpha, 0.1));
    CHECK_THAT(s.per_bin.slope, WithinAbs(1.0 - alpha, 0.1));
    CHECK_THAT(s.per_bin.slope - s.per_unit_x.slope, WithinAbs(1.0, 1e-9));
    CHECK_THAT(s.per_bin.std_error, WithinRel(s.per_unit_x.std_error, 1e-6));
    CHECK(s.per_bin.std_error > 0.0);
    CHECK(s.per_bin.std_error < 0.1);
    // The MLE on the same data is far sharper.
    const auto f = gs::fit_power_law(x, options(false, 1.0));
    CHECK_THAT(f.alpha, WithinAbs(alpha, 4.0 * f.sigma));
  }
  // x0 above the smallest value bins only the tail; two bins give a slope without an error.
  const auto two = gs::log_binned_slopes(std::vector<double>{1, 1, 1, 1, 2, 20}, 1.0, 1.0);
  CHECK(two.bins.size() == 2);
  CHECK_THAT(two.per_bin.slope, WithinAbs(std::log10(1.0 / 5.0), 1e-12));
  CHECK(std::isnan(two.per_bin.std_error));
  const auto tail = gs::log_binned_slopes(std::vector<double>{0.5, 1, 3, 10, 30}, 1.0, 1.0);
  CHECK(tail.n == 4);
  CHECK_THROWS_AS(gs::log_binned_slopes(std::vector<double>{1, 1.1}, 1.0), std::invalid_argument);
}

TEST_CASE("powerlaw: the nested xmin grid agrees with the exact scan on the reference data sets") {
  // docs/statistics.md §5: beyond options.exact_limit candidates the xmin search uses nested
  // grids. Forced here on the published data sets (exact_limit = 0) with coarse grids, the fit must
  // agree with the exact scan within the statistical uncertainty of α (σ, narrower than the
  // bootstrap interval that also varies xmin) and reach a KS distance close to the minimum.
  struct Set {
    const char* file;
    bool discrete;
    double scale;
  };
  for (const Set& set : {Set{"continuous_data.txt", false, 1.0}, Set{"blackouts.txt", false, 1e-3},
                         Set{"fires.txt", false, 1.0}, Set{"words.txt", true, 1.0}, Set{"discrete_data.txt", true, 1.0},
                         Set{"underflow_regression_test_2.txt", false, 1.0}}) {
    auto x = data_file(set.file);
    for (double& v : x) v *= set.scale;
    gs::PowerLawOptions exact = options(set.discrete);
    exact.exact = true;
    const auto fe = gs::fit_power_law(x, exact);
    CHECK(fe.exact_search);
    for (const std::size_t points : {std::size_t{16}, std::size_t{50}, std::size_t{200}}) {
      INFO(set.file << ", grid " << points);
      gs::PowerLawOptions grid = options(set.discrete);
      grid.exact_limit = 0;
      grid.grid_points = points;
      const auto fg = gs::fit_power_law(x, grid);
      INFO("exact xmin " << fe.xmin << " alpha " << fe.alpha << " D " << fe.ks_distance << "; grid xmin " << fg.xmin
                         << " alpha " << fg.alpha << " D " << fg.ks_distance << " candidates " << fg.candidates);
      CHECK_FALSE(fg.exact_search);
      CHECK(std::abs(fg.alpha - fe.alpha) <= 2.0 * fe.sigma);
      CHECK(fg.ks_distance >= fe.ks_distance);  // the exact scan has the minimum
      CHECK(fg.ks_distance <= 1.5 * fe.ks_distance);
    }
  }
  // The default is exact on these sets (fewer than 10^4 candidates each) ...
  CHECK(gs::fit_power_law(data_file("continuous_data.txt")).exact_search);
  // ... and a grid on large samples, with a bounded number of fits.
  const auto big = pareto_sample(47, 300000, 1.0, 2.2);
  const auto fb = gs::fit_power_law(big);
  CHECK_FALSE(fb.exact_search);
  CHECK(fb.candidates < 1500);
  CHECK_THAT(fb.alpha, WithinAbs(2.2, 4.0 * fb.sigma));
}
