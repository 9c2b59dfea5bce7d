// Must not compile: a law without a History type is not a gouge::ContactLaw.
#include "common.hpp"

struct NoHistoryLaw {
  [[nodiscard]] cf::Result evaluate(const gouge::ContactInput& in, const cf::History& h) const {
    return cf::base.evaluate(in, h);
  }
  [[nodiscard]] gouge::StiffnessBound stiffness_bound() const { return cf::base.stiffness_bound(); }
};

gouge::Simulation<NoHistoryLaw>* simulation = nullptr;
