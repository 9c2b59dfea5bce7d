#pragma once
// Test helper: the message of the ConfigError that parsing a configuration text throws.
#include <gouge/experiment/config.hpp>

#include <catch2/catch.hpp>

#include <string>

namespace gouge::testing {

/// The message of the ConfigError that parse_config(text, "exp.toml") throws (fails the test if none).
inline std::string parse_error(const std::string& text) {
  try {
    (void)gouge::experiment::parse_config(text, "exp.toml");
  } catch (const gouge::experiment::ConfigError& e) {
    return e.what();
  }
  FAIL("no ConfigError for:\n" << text);
  return {};
}

}  // namespace gouge::testing
