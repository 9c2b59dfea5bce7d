// Must not compile: the normal part of a gouge::ComposedLaw provides energy(in).
#include "common.hpp"

struct NoEnergyNormal {
  [[nodiscard]] double force(const gouge::ContactInput& in) const { return -400.0 * in.delta; }
  [[nodiscard]] gouge::StiffnessBound stiffness_bound() const { return {400.0, 0.0, true}; }
};

using Law = gouge::ComposedLaw<NoEnergyNormal, gouge::CoulombSpringDashpotTangential>;
Law law;
