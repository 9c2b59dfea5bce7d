#pragma once
/// @file
/// The `gouge::ContactLaw` concept: what a force law between two polygons must provide.
///
/// A law declares
///   - its per-contact history type `L::History` (trivially copyable, so that checkpoints store it
///     as bytes; a default-constructed value is the history of a new contact);
///   - a pure, const evaluation `law.evaluate(in, history)` that maps the contact geometry, the
///     relative kinematics and the old history to the force and the NEW history. The simulation
///     stores the history; output can therefore never change a trajectory. On several threads
///     (Simulation::set_threads) the simulation calls it concurrently for different contacts;
///   - `law.stiffness_bound()`: the stiffest linear response it can give, from which the one
///     time-step rule (integrate/time_step.hpp) derives the largest stable Δt. A law that cannot
///     bound its response says so explicitly by returning `StiffnessBound::unstated()`; the check
///     is then off and the experiment driver warns. Nothing is inferred from member names.
///
/// `gouge::testing::check_law()` (testing/check_law.hpp) checks the physical contract of a law:
/// Newton's third law through the pair loads, energy ≥ 0, a pure evaluate, the Coulomb cone.

#include <gouge/geometry/vec.hpp>

#include <concepts>
#include <cstdint>
#include <type_traits>

namespace gouge {

/// What a contact partner is, so that a law can treat wall contacts apart (e.g. their own μ).
enum class BodyKind : std::uint8_t {
  bulk = 0,  ///< a free particle
  wall = 1,  ///< a particle of a driven wall layer
};

/// Geometry and relative kinematics of one contact between particles i and j, as a law sees it.
/// Relative quantities are those of i with respect to j at the contact point c. Units are SI,
/// per unit thickness in 2D.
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
  BodyKind kind_i = BodyKind::bulk;  ///< what particle i is
  BodyKind kind_j = BodyKind::bulk;  ///< what particle j is

  /// True when one of the two particles belongs to a wall layer.
  [[nodiscard]] bool touches_wall() const noexcept { return kind_i == BodyKind::wall || kind_j == BodyKind::wall; }
};

/// The force of a contact on particle i (particle j gets the opposite force, and −couple), and
/// the new history. Forces are per unit thickness (N/m), energies J/m.
template <class History>
struct ContactResult {
  double fn = 0;         ///< normal component along n (≤ 0 for a repulsive force) (N/m)
  double ft = 0;         ///< tangential component along t = ẑ × n (N/m)
  double couple = 0;     ///< extra torque on i not due to the force, e.g. rolling resistance (N)
  double xi = 0;         ///< tangential spring elongation (m), for output; 0 for a law without one
  double energy = 0;     ///< elastic energy stored in the contact (J/m), ≥ 0
  bool sliding = false;  ///< whether the Coulomb limit is active
  History history{};     ///< history to keep for the next step
};

/// The stiffest linear response of a law, for the time-step rule: per metre of relative
/// displacement of the contact point the force changes by at most `stiffness`, and per m/s of
/// relative velocity by at most m_eff × `damping_rate` (the dashpot −m_eff ν v).
struct StiffnessBound {
  double stiffness = 0;     ///< largest normal or tangential stiffness (N/m per m), ≥ 0
  double damping_rate = 0;  ///< largest viscous rate ν (1/s), ≥ 0
  bool stated = true;       ///< false: the law states no bound and Δt is not checked

  /// The explicit opt-out of a law that cannot bound its response.
  [[nodiscard]] static constexpr StiffnessBound unstated() noexcept { return {0, 0, false}; }
  /// The stiffer of two bounds (each part of a composed law states its own).
  [[nodiscard]] friend constexpr StiffnessBound stiffer(const StiffnessBound& a, const StiffnessBound& b) noexcept {
    if (!a.stated || !b.stated) return unstated();
    return {a.stiffness > b.stiffness ? a.stiffness : b.stiffness,
            a.damping_rate > b.damping_rate ? a.damping_rate : b.damping_rate, true};
  }
};

/// A contact law: `L::History`, `L::evaluate(const ContactInput&, const History&) const` and
/// `L::stiffness_bound() const` (see the file comment).
template <class L>
concept ContactLaw =
    std::is_trivially_copyable_v<typename L::History> &&
    std::default_initializable<typename L::History> &&
    requires(const L& law, const ContactInput& in, const typename L::History& h) {
      { law.evaluate(in, h) } -> std::same_as<ContactResult<typename L::History>>;
      { law.stiffness_bound() } -> std::same_as<StiffnessBound>;
    };

}  // namespace gouge
