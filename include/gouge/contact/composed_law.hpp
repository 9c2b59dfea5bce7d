#pragma once
/// @file
/// `gouge::ComposedLaw<N, T>`: a contact law assembled at compile time from a normal part and a
/// tangential part (aggregation of small policy types, as MercuryDPM composes its laws, without
/// inheritance). What each part must provide is stated once here, as the concepts `NormalPart`
/// and `TangentialPart`; a part that lacks something fails at the `ComposedLaw<N, T>` that names
/// it, with the concept's name in the message.

#include <gouge/contact/law.hpp>

#include <concepts>
#include <type_traits>

namespace gouge {

/// A normal part: the normal force on i along n (≤ 0 for repulsion; a cohesive part may return
/// more), the elastic energy of the normal deformation (J/m, ≥ 0) and its stiffness bound.
template <class N>
concept NormalPart = std::copyable<N> && requires(const N& part, const ContactInput& in) {
  { part.force(in) } -> std::convertible_to<double>;
  { part.energy(in) } -> std::convertible_to<double>;
  { part.stiffness_bound() } -> std::same_as<StiffnessBound>;
};

/// A tangential part: its per-contact `History` (trivially copyable, default = new contact), the
/// tangential force given the normal force fn, as a `T::Result {double ft; History history; bool
/// sliding;}`, the elastic energy of a history (J/m, ≥ 0), the spring elongation a history holds
/// (m, for output) and its stiffness bound.
template <class T>
concept TangentialPart =
    std::copyable<T> && std::is_trivially_copyable_v<typename T::History> &&
    std::default_initializable<typename T::History> &&
    requires(const T& part, const ContactInput& in, double fn, const typename T::History& h, const typename T::Result& r) {
      { part.force(in, fn, h) } -> std::same_as<typename T::Result>;
      { r.ft } -> std::convertible_to<double>;
      { r.history } -> std::convertible_to<typename T::History>;
      { r.sliding } -> std::convertible_to<bool>;
      { part.energy(h) } -> std::convertible_to<double>;
      { part.elongation(h) } -> std::convertible_to<double>;
      { part.stiffness_bound() } -> std::same_as<StiffnessBound>;
    };

/// A law made of a normal part N and a tangential part T: the normal force first, then the
/// tangential force limited by it. Its history is the tangential part's; its stiffness bound is
/// the stiffer of the two parts'.
template <NormalPart N, TangentialPart T>
struct ComposedLaw {
  using History = typename T::History;  ///< the tangential part's history
  N normal{};                           ///< normal part
  T tangential{};                       ///< tangential part

  /// ContactLaw evaluation.
  [[nodiscard]] ContactResult<History> evaluate(const ContactInput& in, const History& h) const noexcept {
    const double fn = normal.force(in);
    const auto t = tangential.force(in, fn, h);
    ContactResult<History> r;
    r.fn = fn;
    r.ft = t.ft;
    r.xi = tangential.elongation(t.history);
    r.energy = normal.energy(in) + tangential.energy(t.history);
    r.sliding = t.sliding;
    r.history = t.history;
    return r;
  }
  /// The stiffer of the parts' bounds.
  [[nodiscard]] StiffnessBound stiffness_bound() const noexcept {
    return stiffer(normal.stiffness_bound(), tangential.stiffness_bound());
  }
};

}  // namespace gouge
