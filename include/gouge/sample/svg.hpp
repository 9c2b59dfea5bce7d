#pragma once
/// @file
/// Drawing a sample as SVG (for figures and quick looks; the sample file is the data).

#include <gouge/sample/sample.hpp>

#include <filesystem>
#include <string>

namespace gouge::sample {

/// The sample as a standalone SVG document: the box outline, bulk cells in grey and the bottom
/// and top wall layers in two other colours, y pointing up, `pixels_per_metre` scale.
/// Cells that cross x = Lx are drawn where they are (partly outside the box).
[[nodiscard]] std::string to_svg(const Sample& sample, double pixels_per_metre = 40.0);

/// Writes to_svg(sample) to `path` atomically (temporary file, then rename); throws
/// std::runtime_error naming the file on failure.
void write_svg(const Sample& sample, const std::filesystem::path& path, double pixels_per_metre = 40.0);

}  // namespace gouge::sample
