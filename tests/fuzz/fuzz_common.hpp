#pragma once
// Helpers shared by the parser fuzzers: the input as text, or written to a per-process file for
// readers that take a path.
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>
#include <string_view>

#include <unistd.h>

namespace gouge_fuzz {

/// A file in the temporary directory, unique to this process, rewritten with each input.
inline const std::filesystem::path& scratch_file(std::string_view stem) {
  static const std::filesystem::path path =
      std::filesystem::temp_directory_path() / (std::string(stem) + "." + std::to_string(getpid()) + ".fuzz");
  return path;
}

inline const std::filesystem::path& write_input(std::string_view stem, const std::uint8_t* data, std::size_t size) {
  const std::filesystem::path& path = scratch_file(stem);
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  return path;
}

}  // namespace gouge_fuzz
