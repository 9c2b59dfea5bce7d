// The default simulations, compiled once into gouge::core.
#include <gouge/sim/simulation.hpp>

namespace gouge {

template class Simulation<DefaultLaw, Gear5>;
template class Simulation<DefaultLaw, VelocityVerlet>;

}  // namespace gouge
