#pragma once
/// @file
/// The shear cell's boundary conditions: periodic x and the driven wall layers.

#include <cmath>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <string_view>

namespace gouge {

/// How the two wall layers move. Both move horizontally only and never rotate.
enum class WallMode : std::uint8_t {
  symmetric,     ///< bottom at −γ̇h/2, top at +γ̇h/2 (default: the band's centre stays at rest)
  bottom_fixed,  ///< bottom at rest, top at +γ̇h
};

/// "symmetric" or "bottom_fixed".
[[nodiscard]] inline std::string_view to_string(WallMode m) noexcept {
  return m == WallMode::symmetric ? "symmetric" : "bottom_fixed";
}

/// Parses "symmetric" or "bottom_fixed"; throws std::invalid_argument naming the accepted words.
[[nodiscard]] inline WallMode wall_mode_from_string(std::string_view s) {
  if (s == "symmetric") return WallMode::symmetric;
  if (s == "bottom_fixed") return WallMode::bottom_fixed;
  throw std::invalid_argument("wall mode must be \"symmetric\" or \"bottom_fixed\", got \"" + std::string(s) + "\"");
}

/// Horizontal velocities of the two wall layers (m/s).
struct WallVelocities {
  double bottom = 0;  ///< bottom layer
  double top = 0;     ///< top layer
};

/// Wall velocities for shear rate γ̇ (1/s) across a gap h (m): their difference is γ̇h.
[[nodiscard]] inline WallVelocities wall_velocities(WallMode mode, double shear_rate, double gap) noexcept {
  const double v = shear_rate * gap;
  return mode == WallMode::symmetric ? WallVelocities{-0.5 * v, 0.5 * v} : WallVelocities{0.0, v};
}

/// Minimum image of a separation dx in a direction of period width: the representative in
/// [−width/2, width/2].
[[nodiscard]] inline double minimum_image(double dx, double width) noexcept {
  return dx - width * std::round(dx / width);
}

/// The multiple of width that takes dx to its minimum image (dx − image_shift is within half a
/// period), found without a division when |dx| ≤ width/2 already: the shift of a periodic image in
/// the contact loop.
[[nodiscard]] inline double image_shift(double dx, double width) noexcept {
  return std::abs(dx) > 0.5 * width ? width * std::round(dx / width) : 0.0;
}

}  // namespace gouge
