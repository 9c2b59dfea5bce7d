// custom_contact_law: the gouge-shear experiment with a user's own contact law (cohesion).
//
// The law keeps the library's tangential part (spring, dashpot, Coulomb limit) and replaces the
// normal part by a cohesive one: besides the spring-dashpot repulsion, an overlapping pair
// attracts with a force c |S| proportional to the length |S| of the contact line; c is the key
// `cohesion` of the [law] table. The program takes gouge-shear's whole command line and writes
// its outputs (DESIGN.md §2; docs/custom-law.md):
//
//   custom_contact_law [CONFIG.toml] [--set law.cohesion=2]... [--steps N | --strain G] --out DIR
//   custom_contact_law --resume DIR [--steps N | --strain G]
#include <gouge/contact/default_law.hpp>
#include <gouge/experiment/program.hpp>

#include <string>
#include <utility>
#include <vector>

/// Normal part: f_n = min(0, −k_n δ − m_eff ν_n v_n) + c |S| (N/m; > 0 is attraction).
struct CohesiveNormal {
  double kn = 400.0;      ///< k_n (N/m per m of δ)
  double nu_n = 0.0;      ///< ν_n (1/s)
  double cohesion = 0.0;  ///< c (N/m per m of contact line)

  [[nodiscard]] double force(const gouge::ContactInput& in) const noexcept {
    const double repulsion = -kn * in.delta - in.m_eff * nu_n * in.vn;
    return (repulsion < 0.0 ? repulsion : 0.0) + cohesion * in.length;
  }
  /// Elastic energy ½ k_n δ² (the work of the attraction is not stored elastically).
  [[nodiscard]] double energy(const gouge::ContactInput& in) const noexcept { return 0.5 * kn * in.delta * in.delta; }
  /// c |S| grows with δ through |S|: at a corner of opening θ, |S| = 4δ tan(θ/2), so 8c covers
  /// corners up to 127°; flatter contacts change |S| slowly.
  [[nodiscard]] gouge::StiffnessBound stiffness_bound() const noexcept { return {kn + 8.0 * cohesion, nu_n, true}; }
};

using CohesiveLaw = gouge::ComposedLaw<CohesiveNormal, gouge::CoulombSpringDashpotTangential>;

/// The law of an experiment: [material] as for gouge-shear, plus [law] cohesion.
struct CohesiveSpec {
  using Law = CohesiveLaw;
  [[nodiscard]] std::vector<gouge::experiment::LawKey> keys() const {
    return {{"cohesion", "N/m^2", "attraction c per unit length of the contact line", 1.0, 0.0, 1e4}};
  }
  [[nodiscard]] Law make(const gouge::experiment::ExperimentConfig& c, const gouge::experiment::LawContext& x) const {
    const gouge::DefaultLaw base = gouge::make_default_law(c.material, x.reference_mass);
    return {{base.normal.kn, base.normal.nu_n, c.law.get("cohesion")}, base.tangential};
  }
  /// Numbers of the resolved law, in summary.json.
  [[nodiscard]] std::vector<std::pair<std::string, double>> summary(const Law& law) const {
    return {{"nu_n", law.normal.nu_n}, {"nu_t", law.tangential.nu_t}, {"cohesion", law.normal.cohesion}};
  }
};

int main(int argc, char** argv) {
  return gouge::experiment::main(argc, argv, CohesiveSpec{},
                                 {"custom_contact_law", "one shear experiment with a cohesive contact law"});
}
