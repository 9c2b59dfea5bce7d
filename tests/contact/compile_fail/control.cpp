// Control: a correct law and a correct composed law, with the includes of the other sources.
// It must compile; if it does not (a wrong include path, a broken header), every compile-fail
// test would pass for the wrong reason, so this one fails instead.
#include "common.hpp"

struct GoodLaw {
  using History = cf::History;
  [[nodiscard]] cf::Result evaluate(const gouge::ContactInput& in, const History& h) const {
    return cf::base.evaluate(in, h);
  }
  [[nodiscard]] gouge::StiffnessBound stiffness_bound() const { return cf::base.stiffness_bound(); }
};

struct GoodNormal {
  [[nodiscard]] double force(const gouge::ContactInput& in) const { return -400.0 * in.delta; }
  [[nodiscard]] double energy(const gouge::ContactInput& in) const { return 200.0 * in.delta * in.delta; }
  [[nodiscard]] gouge::StiffnessBound stiffness_bound() const { return {400.0, 0.0, true}; }
};

gouge::Simulation<GoodLaw>* simulation = nullptr;
gouge::Simulation<gouge::ComposedLaw<GoodNormal, gouge::CoulombSpringDashpotTangential>>* composed = nullptr;
