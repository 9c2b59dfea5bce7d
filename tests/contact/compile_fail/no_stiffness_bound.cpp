// Must not compile: a law states its stiffness bound (or StiffnessBound::unstated()); nothing is
// inferred from member names.
#include "common.hpp"

struct SilentLaw {
  using History = cf::History;
  double kn = 400.0;  // not read by the time-step rule
  [[nodiscard]] cf::Result evaluate(const gouge::ContactInput& in, const History& h) const {
    return cf::base.evaluate(in, h);
  }
};

gouge::Simulation<SilentLaw>* simulation = nullptr;
