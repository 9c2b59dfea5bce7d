// The shared module of the figure programs (examples/figures/figure.hpp): CSV tables, outputs,
// the event selection of --only-steady.
#include "figure.hpp"

#include <gouge/io/files.hpp>

#include "support/run_program.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <filesystem>
#include <limits>
#include <stdexcept>

using namespace gouge::figures;
using Catch::Matchers::Contains;
namespace fs = std::filesystem;

TEST_CASE("figures: CSV tables with units, empty cells for NaN, quoted text", "[figures]") {
  CsvTable t({{"run", "-"}, {"label", ""}, {"x", "J/m"}});
  t.add({std::int64_t{0}, std::string("λ = 2.3 H, μ = 0.5"), 0.1});
  t.add({std::int64_t{12}, std::string("say \"hi\""), missing});
  t.add({std::int64_t{-3}, std::string("plain"), 1e300});
  CHECK(t.rows() == 3);
  CHECK(t.text() ==
        "run,label,x\n"
        "# -,,J/m\n"
        "0,\"λ = 2.3 H, μ = 0.5\",0.10000000000000001\n"
        "12,\"say \"\"hi\"\"\",\n"
        "-3,plain,1.0000000000000001e+300\n");
  CHECK_THROWS_AS(t.add({1.0}), std::logic_error);
}

TEST_CASE("figures: outputs are written together into a new directory", "[figures]") {
  const fs::path dir = gouge::testing::scratch_dir("figures") / "a" / "b";
  Outputs out(dir);
  CsvTable t(std::vector<CsvTable::Column>{{"x", "-"}});
  t.add({2.5});
  out.add("one.csv", t);
  out.add("two.csv", t);
  CHECK_FALSE(fs::exists(dir));  // nothing before write()
  out.write();
  CHECK(gouge::io::read_file(dir / "one.csv") == "x\n# -\n2.5\n");
  CHECK(fs::is_regular_file(dir / "two.csv"));
}

TEST_CASE("figures: --only-steady keeps the events whose steady column is 1", "[figures]") {
  const fs::path dir = gouge::testing::scratch_dir("figures") / "run";
  fs::create_directories(dir);
  gouge::io::write_file_atomic(dir / "events.csv", "start_time,steady\n# s,-\n1,0\n2,1\n3,1\n4,0\n");
  const Run run{0, gouge::experiment::RunReader(dir), "a", "a"};
  CHECK(selected_events(run, false) == std::vector<std::size_t>{0, 1, 2, 3});
  CHECK(selected_events(run, true) == std::vector<std::size_t>{1, 2});
  gouge::io::write_file_atomic(dir / "events.csv", "start_time\n# s\n1\n2\n");
  const Run plain{0, gouge::experiment::RunReader(dir), "a", "a"};
  CHECK(selected_events(plain, true) == std::vector<std::size_t>{0, 1});  // no column: all, with a warning
  CHECK(pick({5.0, 6.0, 7.0}, std::vector<std::size_t>{2, 0}) == std::vector<double>{7.0, 5.0});
  CHECK_THROWS_WITH(column(run.reader.events(), "energy"), Contains("events.csv") && Contains("'energy'"));
}
