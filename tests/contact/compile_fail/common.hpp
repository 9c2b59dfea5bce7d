// Shared by the compile-fail sources: the includes of a user's law and a correct law to adapt.
#pragma once
#include <gouge/contact/composed_law.hpp>
#include <gouge/contact/default_law.hpp>
#include <gouge/contact/law.hpp>
#include <gouge/sim/simulation.hpp>

namespace cf {
using History = gouge::CoulombSpringDashpotTangential::History;
using Result = gouge::ContactResult<History>;
inline const gouge::DefaultLaw base{};
}  // namespace cf
