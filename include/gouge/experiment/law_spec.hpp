#pragma once
/// @file
/// How an experiment gets its contact law: a law specification names the law type, declares the
/// law's own configuration keys (the [law] table) and builds the law from a configuration. The
/// default law's specification reads [material]; a user's law usually reads both.
///
/// ```
/// struct CohesiveSpec {
///   using Law = CohesiveLaw;                              // any gouge::ContactLaw
///   std::vector<gouge::experiment::LawKey> keys() const { // its [law] keys, with defaults
///     return {{"cohesion", "N/m^2", "attraction per unit contact length", 10.0, 0.0, 1e6}};
///   }
///   Law make(const gouge::experiment::ExperimentConfig& c, const gouge::experiment::LawContext& x) const {
///     return {{...c.material..., c.law.get("cohesion")}, ...};
///   }
/// };
/// int main(int argc, char** argv) { return gouge::experiment::main(argc, argv, CohesiveSpec{}, {"cohesive"}); }
/// ```
/// Optional hook: `std::vector<std::pair<std::string, double>> summary(const Law&) const`, numbers
/// of the resolved law written into summary.json.

#include <gouge/contact/default_law.hpp>
#include <gouge/contact/law.hpp>
#include <gouge/experiment/config.hpp>

#include <concepts>
#include <string>
#include <utility>
#include <vector>

namespace gouge::experiment {

/// What a law factory may need to know about the sample it is made for.
struct LawContext {
  double reference_mass = 0;  ///< effective mass m̄/2 of a pair of mean bulk particles (kg): the damping reference
};

/// A law specification (see the file comment).
template <class S>
concept LawSpec = ContactLaw<typename S::Law> &&
                  requires(const S& spec, const ExperimentConfig& c, const LawContext& x) {
                    { spec.keys() } -> std::convertible_to<std::vector<LawKey>>;
                    { spec.make(c, x) } -> std::same_as<typename S::Law>;
                  };

/// The paper's law from [material]; summary.json gets its resolved ν_n and ν_t.
struct DefaultLawSpec {
  using Law = DefaultLaw;  ///< gouge::DefaultLaw
  /// No [law] keys.
  [[nodiscard]] std::vector<LawKey> keys() const { return {}; }
  /// make_default_law() of the material, damping set for the reference pair.
  [[nodiscard]] Law make(const ExperimentConfig& c, const LawContext& x) const {
    return make_default_law(c.material, x.reference_mass);
  }
  /// ν_n and ν_t (1/s).
  [[nodiscard]] std::vector<std::pair<std::string, double>> summary(const Law& law) const {
    return {{"nu_n", law.normal.nu_n}, {"nu_t", law.tangential.nu_t}};
  }
};
static_assert(LawSpec<DefaultLawSpec>);

}  // namespace gouge::experiment
