#pragma once
/// @file
/// `gouge::testing::check_law(law, options)`: a conformance check of the physical contract of a
/// contact law, for any test framework (it returns a report and never asserts). Over a
/// deterministic set of random contacts (δ, a = δ|S|, |S|, n, v_n, v_t, ω_i − ω_j, m_eff, Δt, the
/// body kinds) with random histories, obtained by evaluating the law along a random sequence of
/// contacts that ends at the one checked, it verifies
///
///   (a) purity: evaluating the same input and history twice gives bit-identical results;
///   (b) every output is finite and the stored energy is ≥ 0;
///   (c) Newton's third law through the pair loads (contact/pair.hpp): the law seen from j (the
///       same contact with i and j swapped: n → −n, ω_i − ω_j → its opposite, the kinds swapped,
///       the history of the swapped sequence) puts −F on j when it puts F on i, and the total
///       angular momentum is conserved, τ_i + τ_j + x_i × F_i + x_j × F_j = 0, up to round-off
///       scaled by the magnitudes;
///   (d) the Coulomb cone |f_t| ≤ μ|f_n| when options.mu is set (options.mu_wall for contacts that
///       touch a wall). f_n is the total normal force the law returns, of either sign: a cohesive
///       law whose net normal force is attractive (f_n > 0) is held to the cone of |f_n| as well,
///       which is what the library's tangential part does (report.attractive counts such
///       contacts, and a remark says so). A law whose friction limit is shifted by its cohesion,
///       μ(|f_n| + f_c), leaves mu unset and checks its own cone;
///   (e) the stiffness bound (law.hpp): it is stated, or explicitly StiffnessBound::unstated()
///       (then reported in report.remarks and skipped); when stated, finite differences of the
///       normal force in δ (the area moving with it) and in v_n, and of the tangential force in
///       v_t (a displacement v_t Δt of the contact point plus a relative velocity), do not exceed
///       k per metre and m_eff ν per m/s by more than options.stiffness_tolerance.
///
/// ```
/// gouge::testing::CheckLawOptions options;
/// options.mu = 0.5;
/// const gouge::testing::CheckLawReport report = gouge::testing::check_law(law, options);
/// REQUIRE(report.passed());   // or: if (!report.passed()) std::puts(report.summary().c_str());
/// ```
///
/// Header-only; needs only gouge::core's headers.

#include <gouge/contact/law.hpp>
#include <gouge/contact/pair.hpp>
#include <gouge/geometry/vec.hpp>

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <limits>
#include <numbers>
#include <optional>
#include <string>
#include <vector>

namespace gouge::testing {

/// What check_law() draws and checks. The scales should be those of the simulation the law is
/// for; the defaults are gouge's (1 m particles of 10 kg, Δt = 5 ms).
struct CheckLawOptions {
  std::size_t cases = 2000;           ///< random contacts checked
  std::uint64_t seed = 1;             ///< the set of contacts is a function of the seed only
  std::optional<double> mu;           ///< Coulomb coefficient of (d); unset: (d) is skipped
  std::optional<double> mu_wall;      ///< μ of contacts touching a wall particle; unset: mu
  double size = 1.0;                  ///< particle size ℓ (m): |S| in [0.02, 2] ℓ, δ in [0, 0.1] ℓ
  double speed = 0.1;                 ///< |v_n|, |v_t| up to this (m/s); |ω_i − ω_j| up to speed/ℓ
  double mass = 5.0;                  ///< m_eff in [0.1, 2] × this (kg)
  double dt = 0.005;                  ///< Δt in [0.1, 1] × this (s)
  int history_steps = 20;             ///< each history comes from up to this many evaluations
  double stiffness_tolerance = 1e-6;  ///< relative excess over the stated bound allowed in (e)
  double roundoff = 1e-12;            ///< relative tolerance of (c) and (d)
};

/// What check_law() found: failures counted per property, the first one described in words.
struct CheckLawReport {
  std::size_t cases = 0;             ///< contacts checked
  std::size_t evaluations = 0;       ///< calls of evaluate()
  std::size_t purity = 0;            ///< (a) failures
  std::size_t finite = 0;            ///< (b) non-finite outputs
  std::size_t energy = 0;            ///< (b) negative energies
  std::size_t newton = 0;            ///< (c) failures (force or angular momentum)
  std::size_t cone = 0;              ///< (d) failures
  std::size_t stiffness = 0;         ///< (e) failures (including a stated bound that is negative or not finite)
  std::size_t attractive = 0;        ///< contacts with f_n > 0 (net attraction), not a failure
  bool cone_checked = false;         ///< options.mu was set
  bool stiffness_stated = true;      ///< false: the law returned StiffnessBound::unstated(), (e) skipped
  double max_stiffness_ratio = 0;    ///< largest measured response / stated bound over (e)
  std::string first_failure;         ///< "PROPERTY: what, case K: the input", empty when passed
  std::vector<std::string> remarks;  ///< what was skipped or is worth knowing, not failures

  /// Total number of failures.
  [[nodiscard]] std::size_t failures() const noexcept { return purity + finite + energy + newton + cone + stiffness; }
  /// No failure (remarks allowed).
  [[nodiscard]] bool passed() const noexcept { return failures() == 0; }
  /// A few lines for a log: counts, the first failure, the remarks.
  [[nodiscard]] std::string summary() const {
    char line[400];
    std::snprintf(line, sizeof line,
                  "check_law: %zu cases, %zu evaluations, %zu failures (purity %zu, finite %zu, energy %zu, "
                  "Newton %zu, cone %zu%s, stiffness %zu%s); largest response/bound %.6g",
                  cases, evaluations, failures(), purity, finite, energy, newton, cone,
                  cone_checked ? "" : " (not checked)", stiffness, stiffness_stated ? "" : " (unstated)",
                  max_stiffness_ratio);
    std::string s = line;
    if (!first_failure.empty()) s += "\nfirst failure: " + first_failure;
    for (const std::string& r : remarks) s += "\nremark: " + r;
    return s;
  }
};

namespace detail {

/// splitmix64: the same numbers on every platform (std:: distributions are not specified).
class CheckRng {
 public:
  explicit CheckRng(std::uint64_t seed) noexcept : state_(seed) {}
  [[nodiscard]] std::uint64_t next() noexcept {
    std::uint64_t z = (state_ += 0x9e3779b97f4a7c15ULL);
    z = (z ^ (z >> 30U)) * 0xbf58476d1ce4e5b9ULL;
    z = (z ^ (z >> 27U)) * 0x94d049bb133111ebULL;
    return z ^ (z >> 31U);
  }
  /// Uniform in [0, 1).
  [[nodiscard]] double unit() noexcept { return static_cast<double>(next() >> 11U) * 0x1.0p-53; }
  /// Uniform in [a, b).
  [[nodiscard]] double uniform(double a, double b) noexcept { return a + (b - a) * unit(); }

 private:
  std::uint64_t state_;
};

[[nodiscard]] inline bool same_bits(double a, double b) noexcept {
  return std::bit_cast<std::uint64_t>(a) == std::bit_cast<std::uint64_t>(b);
}

template <class H>
[[nodiscard]] bool same_outputs(const ContactResult<H>& a, const ContactResult<H>& b) noexcept {
  return same_bits(a.fn, b.fn) && same_bits(a.ft, b.ft) && same_bits(a.couple, b.couple) && same_bits(a.xi, b.xi) &&
         same_bits(a.energy, b.energy) && a.sliding == b.sliding;
}

/// The contact seen from j: n → −n, ω_i − ω_j → ω_j − ω_i, kinds swapped (v_n and v_t keep their values).
[[nodiscard]] inline ContactInput swapped(ContactInput in) noexcept {
  in.normal = -in.normal;
  in.omega_rel = -in.omega_rel;
  std::swap(in.kind_i, in.kind_j);
  return in;
}

[[nodiscard]] inline const char* kind_name(BodyKind k) noexcept { return k == BodyKind::wall ? "wall" : "bulk"; }

[[nodiscard]] inline std::string describe(std::size_t k, const ContactInput& in, int steps) {
  char s[480];
  std::snprintf(s, sizeof s,
                "case %zu: delta = %.9g m, area = %.9g m^2, |S| = %.9g m, n = (%.6g, %.6g), v_n = %.9g m/s, "
                "v_t = %.9g m/s, omega_rel = %.6g rad/s, m_eff = %.6g kg, dt = %.6g s, %s-%s, history of %d steps",
                k, in.delta, in.area, in.length, in.normal.x(), in.normal.y(), in.vn, in.vt, in.omega_rel, in.m_eff,
                in.dt, kind_name(in.kind_i), kind_name(in.kind_j), steps);
  return s;
}

[[nodiscard]] inline std::string number(double x) {
  char s[40];
  std::snprintf(s, sizeof s, "%.9g", x);
  return s;
}

}  // namespace detail

/// Runs the checks (a)–(e) of the file comment on `law` and returns what it found.
template <ContactLaw L>
[[nodiscard]] CheckLawReport check_law(const L& law, const CheckLawOptions& options = {}) {
  using H = typename L::History;
  using R = ContactResult<H>;
  constexpr double eps = 0x1.0p-52;
  CheckLawReport rep;
  rep.cone_checked = options.mu.has_value();
  const StiffnessBound bound = law.stiffness_bound();
  rep.stiffness_stated = bound.stated;
  std::size_t k = 0;  // the case in progress, for the messages
  int steps = 0;
  ContactInput in;
  bool in_case = false;  // whether a failure concerns the case in progress
  const auto fail = [&](std::size_t& counter, const std::string& what) {
    if (rep.failures() == 0) rep.first_failure = in_case ? what + ", " + detail::describe(k, in, steps) : what;
    ++counter;
  };
  if (!bound.stated) {
    rep.remarks.emplace_back(
        "stiffness: the law states no bound (StiffnessBound::unstated()): (e) was skipped, and a simulation does not "
        "check its time step");
  } else if (!(std::isfinite(bound.stiffness) && bound.stiffness >= 0 && std::isfinite(bound.damping_rate) &&
               bound.damping_rate >= 0)) {
    fail(rep.stiffness, "stiffness: the stated bound (k = " + detail::number(bound.stiffness) +
                            ", nu = " + detail::number(bound.damping_rate) + ") is not finite and >= 0");
  }
  const double size = options.size, speed = options.speed;
  const auto evaluate = [&](const ContactInput& x, const H& h) {
    ++rep.evaluations;
    return law.evaluate(x, h);
  };
  // histories are compared through their bytes, or, when those differ (padding), through what
  // they give at the next evaluation
  const auto same_history = [&](const H& a, const H& b, const ContactInput& next) {
    return std::memcmp(&a, &b, sizeof(H)) == 0 || detail::same_outputs(evaluate(next, a), evaluate(next, b));
  };

  in_case = true;
  for (k = 0; k < options.cases; ++k) {
    detail::CheckRng rng(options.seed * 0x2545f4914f6cdd1dULL + k);
    // the contact checked
    in = ContactInput{};
    in.length = size * rng.uniform(0.02, 2.0);
    in.delta = rng.unit() < 0.05 ? 0.0 : size * rng.uniform(0.0, 0.1);
    in.area = in.delta * in.length;
    const double angle = rng.uniform(0.0, 2.0 * std::numbers::pi);
    in.normal = Vec2(std::cos(angle), std::sin(angle));
    in.vn = speed * rng.uniform(-1.0, 1.0);
    in.vt = rng.unit() < 0.05 ? 0.0 : speed * rng.uniform(-1.0, 1.0);
    in.omega_rel = speed / size * rng.uniform(-1.0, 1.0);
    in.m_eff = options.mass * rng.uniform(0.1, 2.0);
    in.dt = options.dt * rng.uniform(0.1, 1.0);
    const double kinds = rng.unit();
    in.kind_i = kinds < 0.8 ? BodyKind::bulk : BodyKind::wall;
    in.kind_j = kinds >= 0.6 && kinds < 0.8 ? BodyKind::wall : BodyKind::bulk;
    // its history: the contact grows to δ along a random path, evaluated from i and from j
    steps = static_cast<int>(rng.unit() * (options.history_steps + 1));
    steps = std::min(steps, options.history_steps);
    H h{}, hs{};
    for (int s = 0; s < steps; ++s) {
      ContactInput p = in;
      p.delta = in.delta * (s + 1) / (steps + 1) * rng.uniform(0.8, 1.2);
      p.area = p.delta * p.length;
      p.vn = speed * rng.uniform(-1.0, 1.0);
      p.vt = speed * rng.uniform(-1.0, 1.0);
      h = evaluate(p, h).history;
      hs = evaluate(detail::swapped(p), hs).history;
    }
    ++rep.cases;
    const std::size_t failed_before = rep.failures();

    // (a) purity
    const R r = evaluate(in, h);
    const R again = evaluate(in, h);
    ContactInput next = in;
    next.vt = 0.5 * speed;
    if (!detail::same_outputs(r, again) || !same_history(r.history, again.history, next)) {
      fail(rep.purity, "purity: evaluating the same input and history twice gave different results (f_n " +
                           detail::number(r.fn) + " then " + detail::number(again.fn) + ", f_t " +
                           detail::number(r.ft) + " then " + detail::number(again.ft) + ")");
    }
    // (b) finite outputs, energy >= 0
    if (!(std::isfinite(r.fn) && std::isfinite(r.ft) && std::isfinite(r.couple) && std::isfinite(r.xi) &&
          std::isfinite(r.energy))) {
      fail(rep.finite, "finite: a non-finite output (f_n = " + detail::number(r.fn) +
                           ", f_t = " + detail::number(r.ft) + ", couple = " + detail::number(r.couple) +
                           ", xi = " + detail::number(r.xi) + ", energy = " + detail::number(r.energy) + ")");
      continue;  // nothing else is meaningful
    }
    if (!(r.energy >= 0)) fail(rep.energy, "energy: negative stored energy " + detail::number(r.energy) + " J/m");
    if (r.fn > 0) ++rep.attractive;

    // (c) Newton's third law and angular momentum through the pair loads
    const R rs = evaluate(detail::swapped(in), hs);
    const Vec2 c(size * rng.uniform(-1.0, 1.0), size * rng.uniform(-1.0, 1.0));
    const Vec2 xi = c - size * rng.uniform(0.2, 1.0) * in.normal + size * rng.uniform(-0.5, 0.5) * perp(in.normal);
    const Vec2 xj = c + size * rng.uniform(0.2, 1.0) * in.normal + size * rng.uniform(-0.5, 0.5) * perp(in.normal);
    const ContactGeometry g{c, in.normal, in.length, in.area, false};
    const ContactGeometry gs{c, -in.normal, in.length, in.area, false};
    const PairLoads li = pair_loads(r, g, xi, xj);    // i's view: loads on i (and on j)
    const PairLoads lj = pair_loads(rs, gs, xj, xi);  // j's view: loads on j
    const double f_scale = li.force_i.norm() + lj.force_i.norm();
    if (!std::isfinite(rs.fn) || !std::isfinite(rs.ft) || !std::isfinite(rs.couple) ||
        (li.force_i + lj.force_i).norm() > options.roundoff * f_scale) {
      fail(rep.newton, "Newton's third law: the force on i is (" + detail::number(li.force_i.x()) + ", " +
                           detail::number(li.force_i.y()) + ") N/m but the law seen from j puts (" +
                           detail::number(lj.force_i.x()) + ", " + detail::number(lj.force_i.y()) + ") N/m on j (f_n " +
                           detail::number(r.fn) + " vs " + detail::number(rs.fn) + ", f_t " + detail::number(r.ft) +
                           " vs " + detail::number(rs.ft) + ")");
    } else {
      const double l_own = li.torque_i + li.torque_j + cross(xi, li.force_i) - cross(xj, li.force_i);
      const double l_both = li.torque_i + lj.torque_i + cross(xi, li.force_i) + cross(xj, lj.force_i);
      const double t_scale = std::abs(li.torque_i) + std::abs(lj.torque_i) + xi.norm() * li.force_i.norm() +
                             xj.norm() * lj.force_i.norm() + std::abs(r.couple) + std::abs(rs.couple);
      if (std::abs(l_own) > options.roundoff * t_scale + 4 * eps * t_scale ||
          std::abs(l_both) > options.roundoff * t_scale + 4 * eps * t_scale) {
        fail(rep.newton,
             "Newton's third law: angular momentum is not conserved: tau_i + tau_j + x_i x F_i + x_j x F_j = " +
                 detail::number(l_both) + " N (couple " + detail::number(r.couple) + " on i, " +
                 detail::number(rs.couple) + " seen from j)");
      }
    }

    // (d) the Coulomb cone
    if (options.mu) {
      const double mu = in.touches_wall() && options.mu_wall ? *options.mu_wall : *options.mu;
      const double limit = mu * std::abs(r.fn);
      if (std::abs(r.ft) > limit * (1 + options.roundoff) + eps * std::abs(r.fn)) {
        fail(rep.cone, "Coulomb cone: |f_t| = " + detail::number(std::abs(r.ft)) + " N/m exceeds mu |f_n| = " +
                           detail::number(limit) + " N/m (mu = " + detail::number(mu) + ")");
      }
    }

    // (e) the measured response against the stated bound
    if (bound.stated && rep.failures() == failed_before) {
      const auto check = [&](double change, double allowed, double noise, const char* what) {
        if (change <= noise) return;
        const double ratio = allowed > 0 ? change / allowed : std::numeric_limits<double>::infinity();
        rep.max_stiffness_ratio = std::max(rep.max_stiffness_ratio, ratio);
        if (change > allowed * (1 + options.stiffness_tolerance) + noise) {
          fail(rep.stiffness, std::string("stiffness: ") + what + " changes by " + detail::number(change) +
                                  " N/m, more than the stated bound allows (" + detail::number(allowed) +
                                  " N/m: k = " + detail::number(bound.stiffness) +
                                  " N/m per m, nu = " + detail::number(bound.damping_rate) + " 1/s)");
        }
      };
      const double hx = 1e-6 * size, hv = 1e-6 * speed;
      ContactInput p = in;
      p.delta += hx;
      p.area = p.delta * p.length;
      const R rd = evaluate(p, h);
      check(std::abs(rd.fn - r.fn), bound.stiffness * hx, 16 * eps * (std::abs(rd.fn) + std::abs(r.fn)),
            "the normal force for a step of delta");
      p = in;
      p.vn += hv;
      const R rv = evaluate(p, h);
      check(std::abs(rv.fn - r.fn), in.m_eff * bound.damping_rate * hv, 16 * eps * (std::abs(rv.fn) + std::abs(r.fn)),
            "the normal force for a step of v_n");
      p = in;
      p.vt += hv;
      const R rt = evaluate(p, h);
      check(std::abs(rt.ft - r.ft), bound.stiffness * hv * in.dt + in.m_eff * bound.damping_rate * hv,
            16 * eps * (std::abs(rt.ft) + std::abs(r.ft)),
            "the tangential force for a step of v_t (displacement v_t dt)");
    }
  }
  if (rep.cone_checked && rep.attractive > 0) {
    rep.remarks.emplace_back("cone: f_n > 0 (net attraction) in " + std::to_string(rep.attractive) +
                             " cases; the cone was checked as |f_t| <= mu |f_n| on the total normal force, as the "
                             "library's tangential part applies it");
  }
  return rep;
}

}  // namespace gouge::testing
