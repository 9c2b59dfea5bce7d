#pragma once
// Internal: write a whole file at once, through a temporary file renamed into place.
#include <filesystem>
#include <string_view>

namespace gouge::sample::detail {

/// Writes `content` to `path` atomically (temporary file in the same folder, then rename), so
/// that `path` is either untouched or complete. Throws std::runtime_error naming the file.
void write_atomically(const std::filesystem::path& path, std::string_view content);

}  // namespace gouge::sample::detail
