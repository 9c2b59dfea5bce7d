// gouge::testing::check_law: the default law conforms, each broken law is caught for its own
// reason, and the cohesive law of examples/custom_contact_law conforms with the cone remark.
#include <gouge/contact/default_law.hpp>
#include <gouge/testing/check_law.hpp>

#include <catch2/catch.hpp>

#include <cmath>
#include <limits>
#include <optional>

using Catch::Matchers::Contains;
using Catch::Matchers::StartsWith;
using gouge::ContactInput;
using gouge::ContactResult;
using gouge::DefaultLaw;
using gouge::StiffnessBound;
using gouge::testing::check_law;
using gouge::testing::CheckLawReport;

namespace {

const DefaultLaw base = gouge::make_default_law(gouge::MaterialParameters{}, 5.0);

/// Options with the Coulomb check (and a wall μ).
gouge::testing::CheckLawOptions cone(double mu, std::optional<double> mu_wall = {}) {
  gouge::testing::CheckLawOptions o;
  o.mu = mu;
  o.mu_wall = mu_wall;
  return o;
}

/// A law that is the default law but for one defect, named by `Defect`.
enum class Defect { counter, negative_energy, cone, understated, unstated, bad_bound, frame, couple, nan };

template <Defect D>
struct Broken {
  using History = DefaultLaw::History;
  DefaultLaw law = base;
  mutable int calls = 0;  // Defect::counter: hidden state

  [[nodiscard]] ContactResult<History> evaluate(const ContactInput& in, const History& h) const {
    ContactResult<History> r = law.evaluate(in, h);
    if constexpr (D == Defect::counter) r.fn *= 1.0 + 1e-9 * (++calls % 2);
    if constexpr (D == Defect::negative_energy) r.energy = -1e-3 - r.energy;
    if constexpr (D == Defect::cone) r.ft += std::copysign(std::abs(r.fn), r.ft);
    if constexpr (D == Defect::frame) r.fn *= 1.0 + 0.1 * in.normal.x();  // depends on which body is i
    if constexpr (D == Defect::couple) r.couple = 1e-3;                   // the same couple on i and on j
    if constexpr (D == Defect::nan) {
      if (in.delta > 0.09) r.fn = std::numeric_limits<double>::quiet_NaN();
    }
    return r;
  }
  [[nodiscard]] StiffnessBound stiffness_bound() const noexcept {
    if constexpr (D == Defect::understated) return {0.5 * law.normal.kn, law.normal.nu_n, true};
    if constexpr (D == Defect::unstated) return StiffnessBound::unstated();
    if constexpr (D == Defect::bad_bound) return {-1.0, law.normal.nu_n, true};
    return law.stiffness_bound();
  }
};

/// A copy of the law of examples/custom_contact_law/main.cpp.
struct CohesiveNormal {
  double kn = 400.0;
  double nu_n = 0.0;
  double cohesion = 0.0;
  [[nodiscard]] double force(const ContactInput& in) const noexcept {
    const double repulsion = -kn * in.delta - in.m_eff * nu_n * in.vn;
    return (repulsion < 0.0 ? repulsion : 0.0) + cohesion * in.length;
  }
  [[nodiscard]] double energy(const ContactInput& in) const noexcept { return 0.5 * kn * in.delta * in.delta; }
  [[nodiscard]] StiffnessBound stiffness_bound() const noexcept { return {kn + 8.0 * cohesion, nu_n, true}; }
};
using CohesiveLaw = gouge::ComposedLaw<CohesiveNormal, gouge::CoulombSpringDashpotTangential>;

}  // namespace

TEST_CASE("the default law conforms", "[contact][check_law]") {
  const CheckLawReport rep = check_law(base, cone(0.5));
  INFO(rep.summary());
  CHECK(rep.passed());
  CHECK(rep.cases == 2000);
  CHECK(rep.cone_checked);
  CHECK(rep.stiffness_stated);
  CHECK(rep.remarks.empty());
  CHECK(rep.first_failure.empty());
  CHECK(rep.attractive == 0);
  // the bound is tight: the spring itself reaches it
  CHECK(rep.max_stiffness_ratio <= 1.0 + 1e-6);
  CHECK(rep.max_stiffness_ratio > 0.99);
  // deterministic
  const CheckLawReport again = check_law(base, cone(0.5));
  CHECK(again.evaluations == rep.evaluations);
  CHECK(again.max_stiffness_ratio == rep.max_stiffness_ratio);
}

TEST_CASE("wall friction is checked per pair through the body kinds", "[contact][check_law]") {
  gouge::MaterialParameters m;
  m.wall_friction = 0.8;
  const DefaultLaw law = gouge::make_default_law(m, 5.0);
  CHECK(check_law(law, cone(0.5, 0.8)).passed());
  const CheckLawReport rep = check_law(law, cone(0.5));  // the wall contacts exceed μ = 0.5
  CHECK(rep.cone > 0);
  CHECK_THAT(rep.first_failure, StartsWith("Coulomb cone:") && Contains("wall"));
}

TEST_CASE("each broken law is caught for its own reason", "[contact][check_law]") {
  SECTION("hidden state: not pure") {
    const CheckLawReport rep = check_law(Broken<Defect::counter>{});
    CHECK(rep.purity > 0);
    CHECK_THAT(rep.first_failure, StartsWith("purity:"));
  }
  SECTION("negative energy") {
    const CheckLawReport rep = check_law(Broken<Defect::negative_energy>{});
    CHECK(rep.energy == rep.cases);
    CHECK(rep.failures() == rep.energy);
    CHECK_THAT(rep.first_failure, StartsWith("energy:"));
  }
  SECTION("outside the Coulomb cone") {
    const CheckLawReport rep = check_law(Broken<Defect::cone>{}, cone(0.5));
    CHECK(rep.cone > 0);
    CHECK(rep.failures() == rep.cone);
    CHECK_THAT(rep.first_failure, StartsWith("Coulomb cone:"));
    CHECK(check_law(Broken<Defect::cone>{}).failures() == 0);  // no mu: (d) skipped
  }
  SECTION("understated stiffness") {
    const CheckLawReport rep = check_law(Broken<Defect::understated>{});
    CHECK(rep.stiffness > 0);
    CHECK(rep.failures() == rep.stiffness);
    CHECK(rep.max_stiffness_ratio > 1.9);
    CHECK_THAT(rep.first_failure, StartsWith("stiffness:") && Contains("normal force for a step of delta"));
  }
  SECTION("unstated stiffness is reported, not a failure") {
    const CheckLawReport rep = check_law(Broken<Defect::unstated>{}, cone(0.5));
    CHECK(rep.passed());
    CHECK_FALSE(rep.stiffness_stated);
    REQUIRE(rep.remarks.size() == 1);
    CHECK_THAT(rep.remarks[0], Contains("unstated"));
    CHECK_THAT(rep.summary(), Contains("(unstated)"));
  }
  SECTION("a stated bound that is no bound") {
    const CheckLawReport rep = check_law(Broken<Defect::bad_bound>{});
    CHECK(rep.stiffness > 0);
    CHECK(rep.first_failure == "stiffness: the stated bound (k = -1, nu = " +
                                   gouge::testing::detail::number(base.normal.nu_n) + ") is not finite and >= 0");
  }
  SECTION("a force that depends on which body is i") {
    const CheckLawReport rep = check_law(Broken<Defect::frame>{});
    CHECK(rep.newton > 0);
    CHECK_THAT(rep.first_failure, StartsWith("Newton's third law:") && Contains("seen from j"));
  }
  SECTION("a couple that is not antisymmetric") {
    const CheckLawReport rep = check_law(Broken<Defect::couple>{});
    CHECK(rep.newton == rep.cases);
    CHECK_THAT(rep.first_failure, StartsWith("Newton's third law:") && Contains("angular momentum"));
  }
  SECTION("non-finite output") {
    const CheckLawReport rep = check_law(Broken<Defect::nan>{});
    CHECK(rep.finite > 0);
    CHECK(rep.failures() == rep.finite);
    CHECK_THAT(rep.first_failure, StartsWith("finite:") && Contains("nan"));
  }
}

TEST_CASE("the cohesive law of examples/custom_contact_law conforms, with the cone remark", "[contact][check_law]") {
  CohesiveLaw law;
  law.normal = {base.normal.kn, base.normal.nu_n, 1.0};
  law.tangential = base.tangential;
  const CheckLawReport rep = check_law(law, cone(0.5));
  INFO(rep.summary());
  CHECK(rep.passed());
  CHECK(rep.stiffness_stated);
  CHECK(rep.max_stiffness_ratio <= 1.0 + 1e-6);  // the dashpot ν_n reaches its bound
  // cohesion makes the net normal force attractive for shallow contacts: the tangential part
  // limits f_t by μ|f_n| of the total force, and the check holds it to that cone
  CHECK(rep.attractive > 0);
  REQUIRE(rep.remarks.size() == 1);
  CHECK_THAT(rep.remarks[0], StartsWith("cone:") && Contains("net attraction"));
}
