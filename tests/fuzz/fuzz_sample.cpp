// libFuzzer target: gouge::sample::read_sample on arbitrary bytes. Anything but a
// std::runtime_error escaping is a finding; an accepted sample must pass validation_problem().
#include <gouge/sample/sample.hpp>

#include "fuzz_common.hpp"

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <stdexcept>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto& path = gouge_fuzz::write_input("fuzz_sample", data, size);
  try {
    const gouge::sample::Sample s = gouge::sample::read_sample(path);
    if (const std::string problem = gouge::sample::validation_problem(s); !problem.empty()) {
      std::fprintf(stderr, "read_sample accepted a sample that validation_problem refuses: %s\n", problem.c_str());
      std::abort();
    }
  } catch (const std::runtime_error&) {
  }
  return 0;
}
