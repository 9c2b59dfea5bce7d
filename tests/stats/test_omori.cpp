// Tests of include/gouge/stats/omori.hpp, etas.hpp, aftershocks.hpp and optimize.hpp.
// ETAS reference: /work/shared/data/stats/README.md (SAPP's etasap on main2003JUL26).
#include <gouge/stats/aftershocks.hpp>
#include <gouge/stats/etas.hpp>
#include <gouge/stats/omori.hpp>
#include <gouge/stats/optimize.hpp>
#include <gouge/stats/random.hpp>
#include <gouge/stats/table.hpp>

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>
#include <vector>

namespace {
namespace gs = gouge::stats;

bool within(double estimate, double truth, double sd, double k = 3.0) { return std::abs(estimate - truth) <= k * sd; }

// An ETAS catalogue on [0, T] by branching: Poisson background μ, each event of magnitude M
// (GR with b, above Mz) triggers an Omori sequence of productivity K e^{α(M − Mz)}.
struct Catalogue {
  std::vector<double> t, m;
};
Catalogue simulate_etas(gs::Rng& rng, const gs::EtasParams& q, double b, double T) {
  std::vector<std::pair<double, double>> events;
  for (double t = gs::exponential(rng, q.mu); t < T; t += gs::exponential(rng, q.mu))
    events.emplace_back(t, gs::exponential(rng, b * std::numbers::ln10));
  for (std::size_t i = 0; i < events.size(); ++i) {  // grows while we walk it: every generation
    const auto [ti, mi] = events[i];
    for (double dt : gs::sample_omori(rng, q.K * std::exp(q.alpha * mi), q.c, q.p, 0.0, T - ti))
      events.emplace_back(ti + dt, gs::exponential(rng, b * std::numbers::ln10));
  }
  std::ranges::sort(events);
  Catalogue c;
  for (const auto& [t, m] : events) c.t.push_back(t), c.m.push_back(m);
  return c;
}
}  // namespace

TEST_CASE("Nelder-Mead finds the minimum of the Rosenbrock function; numeric Hessian of a quadratic") {
  const gs::Objective rosen = [](const Eigen::VectorXd& x) {
    return 100.0 * std::pow(x(1) - x(0) * x(0), 2) + std::pow(1.0 - x(0), 2);
  };
  const auto m = gs::nelder_mead(rosen, Eigen::Vector2d(-1.2, 1.0), {.initial_step = 0.5});
  CHECK(m.converged);
  CHECK(m.x(0) == Approx(1.0).margin(1e-6));
  CHECK(m.x(1) == Approx(1.0).margin(1e-6));
  const gs::Objective quad = [](const Eigen::VectorXd& x) { return 3.0 * x(0) * x(0) + x(0) * x(1) + 0.5 * x(1) * x(1); };
  const Eigen::MatrixXd H = gs::numeric_hessian(quad, Eigen::Vector2d(0.3, -2.0));
  CHECK(H(0, 0) == Approx(6.0).epsilon(1e-6));
  CHECK(H(0, 1) == Approx(1.0).epsilon(1e-6));
  CHECK(H(1, 1) == Approx(1.0).epsilon(1e-6));
}

TEST_CASE("Omori integral: closed forms at p = 1 and p = 2, smooth through p = 1") {
  CHECK(gs::omori_integral(0.1, 1.0, 0.0, 10.0) == Approx(std::log(10.1 / 0.1)).epsilon(1e-14));
  CHECK(gs::omori_integral(0.1, 2.0, 1.0, 10.0) == Approx(1.0 / 1.1 - 1.0 / 10.1).epsilon(1e-14));
  CHECK(gs::omori_integral(0.1, 1.3, 1.0, 10.0) == Approx((std::pow(10.1, -0.3) - std::pow(1.1, -0.3)) / -0.3).epsilon(1e-14));
  for (double dp : {1e-12, 1e-9, 1e-6, 1e-5, 3e-5, 1e-4}) {
    const double L = std::log(100.05 / 0.05);
    // Second-order expansion in q = 1 − p around p = 1: A ≈ L(1 + q(ln(S+c) + L/2)).
    const double q = -dp, expected = L * (1.0 + q * (std::log(0.05) + L / 2.0));
    CHECK(gs::omori_integral(0.05, 1.0 + dp, 0.0, 100.0) == Approx(expected).epsilon(1e-7));
  }
}

TEST_CASE("Omori MLE recovers (K, c, p) from exact synthetic sequences, 95% intervals cover") {
  gs::Rng rng(42);
  const double K = 60.0, c = 0.05, p = 1.15, T = 1000.0;
  int cover_p = 0, cover_K = 0, fits = 0;
  double mean_p = 0.0;
  for (int k = 0; k < 250; ++k) {
    const std::vector<double> t = gs::sample_omori(rng, K, c, p, 0.0, T);
    const auto f = gs::fit_omori(t, 0.0, T);
    REQUIRE(f.converged);
    ++fits;
    mean_p += f.p;
    cover_p += within(f.p, p, f.p_std, 1.96);
    cover_K += within(f.K, K, f.K_std, 1.96);
  }
  mean_p /= fits;
  CHECK(mean_p == Approx(p).margin(0.01));
  CHECK(cover_p >= 0.915 * fits);
  CHECK(cover_p <= 0.985 * fits);
  CHECK(cover_K >= 0.90 * fits);
  // The number of events is Poisson with mean K·A(c, p; 0, T).
  const double expected = K * gs::omori_integral(c, p, 0.0, T);
  const std::vector<double> one = gs::sample_omori(rng, K, c, p, 0.0, T);
  CHECK(within(static_cast<double>(one.size()), expected, std::sqrt(expected), 4.0));
  CHECK(std::ranges::is_sorted(one));
}

TEST_CASE("Omori MLE: the gradient vanishes, AIC, residual KS test accepts the model and rejects a wrong one") {
  gs::Rng rng(8);
  const std::vector<double> t = gs::sample_omori(rng, 100.0, 0.02, 1.0, 0.0, 50.0);
  const auto f = gs::fit_omori(t, 0.01, 50.0);
  std::vector<double> inside;
  for (double x : t)
    if (x >= 0.01) inside.push_back(x);
  const gs::Window w{0.01, 50.0};
  const gs::Objective ll = [&](const Eigen::VectorXd& x) {
    return gs::omori_loglikelihood(inside, std::span(&w, 1), x(0), x(1), x(2));
  };
  const Eigen::Vector3d at(f.K, f.c, f.p);
  const Eigen::VectorXd g = gs::numeric_gradient(ll, at, 1e-6);
  CHECK(std::abs(g(0)) * f.K_std < 1e-3);  // each gradient component over its parameter's scale
  CHECK(std::abs(g(1)) * f.c_std < 1e-3);
  CHECK(std::abs(g(2)) * f.p_std < 1e-3);
  CHECK(f.loglikelihood == Approx(ll(at)));
  CHECK(f.aic == Approx(-2.0 * f.loglikelihood + 6.0));
  CHECK(f.n == inside.size());
  CHECK(gs::omori_residual_test(t, 0.01, 50.0, f).p_value > 0.01);
  // Two superposed sequences (a second mainshock at t = 25) are not one Omori sequence.
  std::vector<double> two = t;
  for (double x : gs::sample_omori(rng, 100.0, 0.02, 1.0, 0.0, 25.0)) two.push_back(25.0 + x);
  std::ranges::sort(two);
  const auto f2 = gs::fit_omori(two, 0.01, 50.0);
  CHECK(gs::omori_residual_test(two, 0.01, 50.0, f2).p_value < 0.01);
  // KS against uniform: an exact grid passes, a bunched sample fails.
  std::vector<double> grid(100);
  for (std::size_t i = 0; i < grid.size(); ++i) grid[i] = (static_cast<double>(i) + 0.5) / 100.0;
  CHECK(gs::ks_uniform(grid).statistic == Approx(0.005));
  CHECK(gs::ks_uniform(grid).p_value > 0.99);
  for (double& x : grid) x *= x;
  CHECK(gs::ks_uniform(grid).p_value < 1e-3);
  CHECK_THROWS_AS(gs::fit_omori(std::vector<double>{1.0, 2.0}, 0.0, 3.0), std::invalid_argument);
}

TEST_CASE("ETAS MLE on the SAPP aftershocks of the 2003 northern Miyagi earthquake matches etasap") {
  const auto tab = gs::read_table(std::string(GOUGE_SOURCE_DIR) + "/tests/stats/data/main2003JUL26.csv");
  std::vector<double> t, m;
  for (std::size_t i = 0; i < tab.rows(); ++i)
    if (tab.column("magnitude")[i] >= 2.5) t.push_back(tab.column("time")[i]), m.push_back(tab.column("magnitude")[i]);
  const gs::EtasData data{t, m, 0.01, 18.68, 6.2};
  CHECK(gs::etas_loglikelihood(data, {0.0, 69.845, 0.040761, 2.8263, 1.0024}) == Approx(1806.1607).margin(2e-3));
  const auto f = gs::fit_etas(data, {.fit_mu = false});
  CHECK(f.converged);
  CHECK(f.params.K == Approx(69.845).epsilon(1e-3));
  CHECK(f.params.c == Approx(0.040761).epsilon(1e-3));
  CHECK(f.params.alpha == Approx(2.8263).epsilon(1e-3));
  CHECK(f.params.p == Approx(1.0024).epsilon(1e-3));
  CHECK(f.loglikelihood == Approx(1806.1607).margin(1e-3));
  CHECK(f.params.mu == 0.0);
  CHECK(f.n_history == 17);  // the mainshock and the M ≥ 2.5 events of the first 0.01 d
  CHECK(f.aic == Approx(-2.0 * f.loglikelihood + 8.0));
  CHECK(f.std.p > 0.0);
  CHECK(f.std.p < 0.2);
}

TEST_CASE("ETAS MLE recovers the parameters of a simulated branching catalogue") {
  gs::Rng rng(2024);
  const gs::EtasParams truth{3.0, 0.02, 0.01, 1.0, 1.2};  // branching ratio ≈ 0.44
  const Catalogue cat = simulate_etas(rng, truth, 1.0, 100.0);
  REQUIRE(cat.t.size() > 300);
  const auto f = gs::fit_etas({cat.t, cat.m, 1.0, 100.0, 0.0});
  CHECK(f.converged);
  CHECK(within(f.params.mu, truth.mu, f.std.mu));
  CHECK(within(f.params.K, truth.K, f.std.K));
  CHECK(within(f.params.c, truth.c, f.std.c));
  CHECK(within(f.params.alpha, truth.alpha, f.std.alpha));
  CHECK(within(f.params.p, truth.p, f.std.p));
  // The maximum is at least as likely as the truth.
  CHECK(f.loglikelihood >= gs::etas_loglikelihood({cat.t, cat.m, 1.0, 100.0, 0.0}, truth));
  CHECK(f.aic == Approx(-2.0 * f.loglikelihood + 10.0));
  const std::vector<double> unsorted{2.0, 1.0, 3.0, 4.0, 5.0, 6.0}, mags(6, 1.0);
  CHECK_THROWS_AS(gs::fit_etas({unsorted, mags, 0.0, 10.0, 1.0}), std::invalid_argument);
  const std::vector<double> sorted{1.0, 2.0, 3.0, 4.0, 5.0, 6.0};
  CHECK_THROWS_WITH(gs::fit_etas({sorted, mags, 0.0, 10.0, 1.0}, {.fit_mu = false}), Catch::Contains("earlier event"));
}

TEST_CASE("mainshock rule of Pena et al., stacking, Bath's law") {
  const std::vector<double> t{0, 1, 2, 3, 4, 5, 6, 7, 8};
  const std::vector<double> e{100, 5, 9, 20, 1.5, 1000, 50, 200, 3};
  const auto seq = gs::mainshock_sequences(t, e, 0.1, 10.0);
  REQUIRE(seq.size() == 4);
  CHECK(seq[0].mainshock == 0);
  CHECK(seq[0].aftershocks == std::vector<std::size_t>{1, 2});
  CHECK(seq[1].mainshock == 3);
  CHECK(seq[1].aftershocks == std::vector<std::size_t>{4});
  CHECK(seq[2].mainshock == 5);
  CHECK(seq[3].mainshock == 7);
  CHECK(seq[0].duration == 3.0);
  CHECK(seq[3].duration == 3.0);
  const auto st = gs::stack_sequences(t, seq);
  CHECK(st.elapsed == std::vector<double>{1, 1, 1, 1, 2});
  CHECK(st.windows.size() == 4);
  const auto laws = gs::sequence_laws(e, seq);
  const auto dm = [](double a, double b) { return 2.0 / 3.0 * std::log10(a / b); };
  CHECK(laws.bath_n == 4);
  CHECK(laws.bath_mean == Approx((dm(100, 9) + dm(20, 1.5) + dm(1000, 50) + dm(200, 3)) / 4.0));
  CHECK(std::isfinite(laws.productivity));
  CHECK_THROWS_AS(gs::mainshock_sequences(t, std::vector<double>(9, 0.0)), std::invalid_argument);
}

TEST_CASE("stacked sequences: the paper's n(t) fit and the stacked MLE recover a known Omori law") {
  gs::Rng rng(77);
  const double K = 40.0, c = 1.0, p = 1.3;  // c = 1: the paper's d/(1 + t)^p
  std::vector<double> times, energies;
  double t0 = 0.0;
  for (int s = 0; s < 60; ++s) {
    const double duration = 100.0 + 900.0 * gs::uniform01(rng);
    times.push_back(t0), energies.push_back(1e6);  // mainshock
    for (double dt : gs::sample_omori(rng, K, c, p, 0.0, duration)) {
      if (dt >= duration) continue;
      times.push_back(t0 + dt), energies.push_back(1.0 + gs::uniform01(rng));  // < 1e6/10: aftershocks
    }
    t0 += duration;
  }
  const auto seq = gs::mainshock_sequences(times, energies, 0.1, t0);
  REQUIRE(seq.size() == 60);
  const auto st = gs::stack_sequences(times, seq);
  const auto mle = gs::fit_omori(st.elapsed, st.windows);
  CHECK(within(mle.K, K, mle.K_std));
  CHECK(within(mle.c, c, mle.c_std));
  CHECK(within(mle.p, p, mle.p_std));
  const auto w = gs::fit_waiting_times(st.elapsed, seq.size(), 5.0);
  CHECK(w.p == Approx(p).margin(0.1));
  CHECK(w.d == Approx(K).epsilon(0.3));
  CHECK(w.t.size() == w.n.size());
}

TEST_CASE("ETAS: a fit that ends at a parameter bound is not converged and names the parameter") {
  // A pure Omori sequence of one mainshock (M = Mz = 1) whose aftershocks (M = 0.9) trigger
  // nothing: the likelihood keeps rising as their weight e^{α(0.9 − 1)} vanishes, so α runs to
  // its bound +20.
  gs::Rng rng(31);
  const std::vector<double> after = gs::sample_omori(rng, 20.0, 0.01, 1.1, 0.0, 100.0);
  std::vector<double> t{0.0}, m{1.0};
  for (const double x : after) t.push_back(x), m.push_back(0.9);
  REQUIRE(after.size() > 100);
  const gs::EtasFit f = gs::fit_etas({t, m, 1e-4, t.back(), 1.0}, {.fit_mu = false});
  CHECK(f.params.alpha > 19.99);
  CHECK_FALSE(f.converged);
  bool named = false;
  for (const auto& w : f.warnings) named = named || w.find("alpha = 20 at its bound 20") != std::string::npos;
  CHECK(named);
  // The Omori fit of the same events is fine (its own model).
  const gs::OmoriFit o = gs::fit_omori(after, 1e-4, after.back());
  CHECK(o.converged);
  CHECK(o.warnings.empty());
  // With mu = 0, a target event without an earlier event is refused at once.
  CHECK_THROWS_WITH(gs::fit_etas({t, m, 0.0, t.back(), 1.0}, {.fit_mu = false}), Catch::Contains("target event 1"));
}
