// libFuzzer target: gouge::experiment::parse_config on arbitrary text, with and without [law]
// keys. Anything but a ConfigError escaping is a finding; an accepted configuration must print
// (to_toml) as text that parses back to the same configuration.
#include <gouge/experiment/config.hpp>

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string_view>
#include <vector>

namespace {

std::vector<gouge::experiment::LawKey> law_keys() {
  return {{"cohesion", "N/m", "cohesive force per unit length", 0.0, 0.0, 1e6},
          {"rolling", "-", "rolling friction", 0.1, 0.0, 1.0},
          {"any", "-", "unbounded key", 1.0, -1e308, 1e308}};
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  // the first byte picks the schema: the default law's, or one with [law] keys
  const bool with_law = (data[0] & 1U) != 0;
  const std::string_view text(reinterpret_cast<const char*>(data + 1), size - 1);
  static const std::vector<gouge::experiment::LawKey> keys = law_keys();
  const std::span<const gouge::experiment::LawKey> schema =
      with_law ? std::span<const gouge::experiment::LawKey>(keys) : std::span<const gouge::experiment::LawKey>();
  gouge::experiment::ExperimentConfig c;
  try {
    c = gouge::experiment::parse_config(text, "fuzz.toml", schema);
  } catch (const gouge::experiment::ConfigError&) {
    return 0;
  }
  // accepted: it must round-trip through its own TOML
  const auto again = gouge::experiment::parse_config(gouge::experiment::to_toml(c), "again.toml", schema);
  if (!(again == c)) {
    std::fprintf(stderr, "configuration does not round-trip through to_toml:\n%s\n",
                 gouge::experiment::to_toml(c).c_str());
    std::abort();
  }
  return 0;
}
