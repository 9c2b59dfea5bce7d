#pragma once
/// @file
/// The exception a simulation throws when a step produces an unusable state.

#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

namespace gouge {

/// Thrown by Simulation::step() when the step it was computing produced a non-finite value, a
/// position too far away for the neighbour grid, or a polygon inside another one. The
/// simulation's state is then the predicted state of that step (positions moved, not corrected);
/// the driver should keep its last checkpoint and may save this state for a post-mortem.
class SimulationError : public std::runtime_error {
 public:
  /// What went wrong.
  enum class Kind : std::uint8_t {
    non_finite,    ///< NaN or infinity in a position, velocity or force
    containment,   ///< one polygon holds another (Δt or k_n wrong)
    out_of_range,  ///< a finite position the neighbour grid cannot index: x more than 10^9 periods
                   ///< from 0, or the particles spread over 2^24 interaction ranges in y
  };

  SimulationError(Kind kind, std::uint64_t step, std::vector<std::uint32_t> particles, const std::string& what)
      : std::runtime_error(what), kind_(kind), step_(step), particles_(std::move(particles)) {}

  [[nodiscard]] Kind kind() const noexcept { return kind_; }
  /// The step being computed (1 for the first step()).
  [[nodiscard]] std::uint64_t step() const noexcept { return step_; }
  /// Indices (sample order) of the particles involved.
  [[nodiscard]] const std::vector<std::uint32_t>& particles() const noexcept { return particles_; }

 private:
  Kind kind_;
  std::uint64_t step_;
  std::vector<std::uint32_t> particles_;
};

}  // namespace gouge
