// Tests of include/gouge/stats/table.hpp and random.hpp.
#include <gouge/stats/random.hpp>
#include <gouge/stats/table.hpp>

#include "support/run_program.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>

namespace {
namespace fs = std::filesystem;
using gouge::stats::InputError;

// in this process's own scratch folder, so that concurrent runs of the suite do not collide
fs::path write_temp(const std::string& name, const std::string& text) {
  const fs::path path = gouge::testing::scratch_dir("table") / name;
  std::ofstream(path) << text;
  return path;
}

/// The message of the InputError that `f` throws ("" if none).
template <class F>
std::string error_of(F&& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return {};
}
}  // namespace

TEST_CASE("read_table: one number a line, comments and blanks skipped") {
  const auto path = write_temp("plain.txt", "# sizes\n1.5\n\n  2e3 \r\n+3\n");
  const auto t = gouge::stats::read_table(path);
  REQUIRE(t.names == std::vector<std::string>{"value"});
  REQUIRE(t.column("value") == std::vector<double>{1.5, 2000.0, 3.0});
  REQUIRE(t.lines == std::vector<std::size_t>{2, 4, 5});
  REQUIRE(gouge::stats::read_column(path) == std::vector<double>{1.5, 2000.0, 3.0});
}

TEST_CASE("read_table: CSV header, quoted names, a non-numeric column is refused only on request") {
  const auto path = write_temp("cat.csv", "\"time\",date,\"magnitude\"\n0.5,2023-01-01,2.5\n1.5,2023-01-02,3.0\n");
  const auto t = gouge::stats::read_table(path);
  REQUIRE(t.names == std::vector<std::string>{"time", "date", "magnitude"});
  REQUIRE(t.column("magnitude") == std::vector<double>{2.5, 3.0});
  REQUIRE(gouge::stats::read_column(path) == std::vector<double>{0.5, 1.5});
  const auto message = error_of([&] { (void)t.column("date"); });
  REQUIRE_THAT(message, Catch::Contains("cat.csv:2") && Catch::Contains("'date'") && Catch::Contains("2023-01-01"));
  const auto missing = error_of([&] { (void)t.column("depth"); });
  REQUIRE_THAT(missing, Catch::Contains("no column named 'depth'") && Catch::Contains("'magnitude'"));
}

TEST_CASE("read_table: bad input names the file and line") {
  REQUIRE_THAT(error_of([] { (void)gouge::stats::read_table(write_temp("empty.txt", "# nothing\n\n")); }),
               Catch::Contains("empty.txt") && Catch::Contains("no data"));
  REQUIRE_THAT(error_of([] { (void)gouge::stats::read_column(write_temp("word.txt", "1\n2\nthree\n4\n")); }),
               Catch::Contains("word.txt:3") && Catch::Contains("'three'"));
  REQUIRE_THAT(error_of([] { (void)gouge::stats::read_column(write_temp("nan.txt", "1\nnan\n")); }),
               Catch::Contains("nan.txt:2"));
  REQUIRE_THAT(error_of([] { (void)gouge::stats::read_table(write_temp("ragged.csv", "a,b\n1,2\n3\n")); }),
               Catch::Contains("ragged.csv:3") && Catch::Contains("expected 2"));
  REQUIRE_THAT(error_of([] { (void)gouge::stats::read_table("/nonexistent/x.txt"); }),
               Catch::Contains("/nonexistent/x.txt") && Catch::Contains("cannot open"));
  const auto t = gouge::stats::read_table(write_temp("neg.txt", "#c\n1\n2\n-3\n"));
  REQUIRE_THAT(error_of([&] { gouge::stats::require_positive(t, "value", "sizes"); }),
               Catch::Contains("neg.txt:4") && Catch::Contains("sizes must be positive"));
  REQUIRE_THAT(error_of([&] { gouge::stats::require_positive(t.column("value"), "neg.txt", "sizes"); }),
               Catch::Contains("data line 3"));
}

TEST_CASE("read_table: allow_empty keeps the names of a file with a header and no rows") {
  const auto path = write_temp("events.csv", "start_time,released_energy\n# s,J/m\n");
  REQUIRE_THAT(error_of([&] { (void)gouge::stats::read_table(path); }), Catch::Contains("no data"));
  const auto t = gouge::stats::read_table(path, {.allow_empty = true});
  REQUIRE(t.names == std::vector<std::string>{"start_time", "released_energy"});
  REQUIRE(t.rows() == 0);
  REQUIRE(t.column("released_energy").empty());
  // A file with nothing at all has no header either: still refused.
  REQUIRE_THAT(error_of([] { (void)gouge::stats::read_table(write_temp("blank.csv", "# units\n"), {.allow_empty = true}); }),
               Catch::Contains("no data"));
}

TEST_CASE("random: reproducible variates with the right moments") {
  gouge::stats::Rng a = gouge::stats::stream_rng(42, 7);
  gouge::stats::Rng b = gouge::stats::stream_rng(42, 7);
  gouge::stats::Rng c = gouge::stats::stream_rng(42, 8);
  REQUIRE(a() == b());
  REQUIRE(a() != c());
  constexpr int n = 200000;
  double su = 0, se = 0, sn = 0, sn2 = 0;
  std::uint64_t counts[3] = {0, 0, 0};
  for (int i = 0; i < n; ++i) {
    su += gouge::stats::uniform01(a);
    se += gouge::stats::exponential(a, 2.0);
    const double z = gouge::stats::normal(a);
    sn += z;
    sn2 += z * z;
    ++counts[gouge::stats::uniform_index(a, 3)];
  }
  // Five standard errors.
  REQUIRE(std::abs(su / n - 0.5) < 5 * std::sqrt(1.0 / 12 / n));
  REQUIRE(std::abs(se / n - 0.5) < 5 * 0.5 / std::sqrt(n));
  REQUIRE(std::abs(sn / n) < 5 / std::sqrt(n));
  REQUIRE(std::abs(sn2 / n - 1.0) < 5 * std::sqrt(2.0 / n));
  for (const auto k : counts) REQUIRE(std::abs(static_cast<double>(k) / n - 1.0 / 3) < 5 * std::sqrt(2.0 / 9 / n));
}

TEST_CASE("read_table: complete_lines_only leaves out a last row cut short") {
  const auto path = write_temp("cut.csv", "a,b\n1,2\n3,4\n5");
  REQUIRE_THAT(error_of([&] { (void)gouge::stats::read_table(path); }), Catch::Contains("cut.csv:4: expected 2 comma-separated values"));
  const auto t = gouge::stats::read_table(path, {.complete_lines_only = true});
  CHECK(t.rows() == 2);
  CHECK(t.column("b") == std::vector<double>{2, 4});
  // a file that ends with its newline loses nothing
  CHECK(gouge::stats::read_table(write_temp("whole.csv", "a,b\n1,2\n3,4\n"), {.complete_lines_only = true}).rows() == 2);
}
