// Must not compile: evaluate() must be const (evaluation is pure; the simulation keeps the history).
#include "common.hpp"

struct NonConstLaw {
  using History = cf::History;
  int calls = 0;
  [[nodiscard]] cf::Result evaluate(const gouge::ContactInput& in, const History& h) {
    ++calls;
    return cf::base.evaluate(in, h);
  }
  [[nodiscard]] gouge::StiffnessBound stiffness_bound() const { return cf::base.stiffness_bound(); }
};

gouge::Simulation<NonConstLaw>* simulation = nullptr;
