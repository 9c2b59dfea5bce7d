// libFuzzer target: gouge::stats::read_table / read_column on arbitrary bytes. Anything but an
// InputError escaping is a finding; an accepted table must be rectangular and hold finite numbers.
#include <gouge/stats/table.hpp>

#include "fuzz_common.hpp"

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto& path = gouge_fuzz::write_input("fuzz_table", data, size);
  try {
    const gouge::stats::Table t = gouge::stats::read_table(path);
    if (t.names.size() != t.columns.size() || t.problems.size() != t.columns.size() || t.rows() == 0) std::abort();
    for (std::size_t c = 0; c < t.columns.size(); ++c) {
      if (!t.problems[c].empty()) {
        if (!t.columns[c].empty()) std::abort();
        continue;
      }
      if (t.columns[c].size() != t.rows()) std::abort();
      for (const double v : t.columns[c])
        if (!std::isfinite(v)) std::abort();
    }
    (void)gouge::stats::read_column(path);
  } catch (const gouge::stats::InputError&) {
  }
  return 0;
}
