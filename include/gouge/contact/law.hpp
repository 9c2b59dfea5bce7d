#pragma once
/// @file
/// The `gouge::ContactLaw` concept: what a force law between two polygons must provide.
///
/// A law declares its per-contact history type (trivially copyable, so that checkpoints can
/// store it as bytes; a default-constructed value is the history of a new contact) and a pure,
/// const evaluation that maps the contact geometry, the relative kinematics and the old history
/// to the force and the NEW history. The simulation stores the history; output can therefore
/// never change a trajectory.

#include <gouge/geometry/vec.hpp>

#include <concepts>
#include <type_traits>

namespace gouge {

/// Geometry and relative kinematics of one contact between particles i and j, as a law sees it.
/// Relative quantities are those of i with respect to j at the contact point c.
struct ContactInput {
  double delta = 0;      ///< deformation length δ = a/|S| (m)
  double area = 0;       ///< overlap area a (m²)
  double length = 0;     ///< length of the contact line |S| (m)
  Vec2 normal{1, 0};     ///< unit normal n, from i into j
  double vn = 0;         ///< (v_i − v_j)(c)·n: positive when the particles approach (m/s)
  double vt = 0;         ///< (v_i − v_j)(c)·t with t = ẑ × n (m/s)
  double omega_rel = 0;  ///< ω_i − ω_j (rad/s)
  double m_eff = 0;      ///< m_i m_j/(m_i + m_j); m_i when j is a driven wall particle (kg)
  double dt = 0;         ///< time step (s)
};

/// The force of a contact on particle i (particle j gets the opposite force, and −couple), and
/// the new history. Forces are per unit thickness (N/m).
template <class History>
struct ContactResult {
  double fn = 0;         ///< normal component along n (≤ 0 for a repulsive force)
  double ft = 0;         ///< tangential component along t = ẑ × n
  double couple = 0;     ///< extra torque on i not due to the force (e.g. rolling resistance)
  double xi = 0;         ///< tangential spring elongation ξ (m), for output
  double energy = 0;     ///< elastic energy stored in the contact (J/m)
  bool sliding = false;  ///< whether the Coulomb limit is active
  History history{};     ///< history to keep for the next step
};

/// A contact law: `L::History` and `L::evaluate(const ContactInput&, const History&) const`.
template <class L>
concept ContactLaw =
    std::is_trivially_copyable_v<typename L::History> &&
    std::default_initializable<typename L::History> &&
    requires(const L& law, const ContactInput& in, const typename L::History& h) {
      { law.evaluate(in, h) } -> std::same_as<ContactResult<typename L::History>>;
    };

}  // namespace gouge
