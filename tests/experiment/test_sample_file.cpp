// sample.file: the keys, relative paths, the hash, and make_sample() against the generator.
#include <gouge/experiment/config.hpp>
#include <gouge/io/archive.hpp>
#include <gouge/io/files.hpp>
#include <gouge/sample/sample.hpp>

#include "support/run_program.hpp"
#include <catch2/catch.hpp>
#include <fmt/format.h>

#include "support/config_error.hpp"

#include <cstddef>
#include <filesystem>
#include <fstream>
#include <span>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

using namespace gouge::experiment;
using Catch::Matchers::Contains;
namespace fs = std::filesystem;

namespace {

/// A fresh, empty directory for one test.
fs::path scratch(const std::string& name) { return gouge::testing::fresh_dir("experiment_test", name); }

/// A small sample as gouge-sample writes it.
gouge::sample::SampleOptions small_options() {
  gouge::sample::SampleOptions o;
  o.nx = 6;
  o.ny = 5;
  o.seed = 77;
  o.lambda = 1.5;
  return o;
}

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

/// Same cells (bit for bit), kinds and box.
bool same(const gouge::sample::Sample& a, const gouge::sample::Sample& b) {
  if (a.width != b.width || a.height != b.height || a.kinds != b.kinds || a.cells.size() != b.cells.size())
    return false;
  for (std::size_t k = 0; k < a.cells.size(); ++k) {
    if (a.cells[k].size() != b.cells[k].size()) return false;
    for (int v = 0; v < a.cells[k].size(); ++v)
      if (a.cells[k][v] != b.cells[k][v]) return false;
  }
  return true;
}

std::string io_error(const ExperimentConfig& c, bool resolve) {
  try {
    if (resolve) {
      ExperimentConfig copy = c;
      resolve_sample_file(copy);
    } else {
      (void)make_sample(c);
    }
  } catch (const gouge::io::IoError& e) {
    return e.what();
  }
  FAIL("no IoError");
  return {};
}

}  // namespace

TEST_CASE("sample.file and sample.file_hash: keys, defaults and checks", "[experiment][config][sample_file]") {
  const ExperimentConfig d;
  CHECK(d.sample.file.empty());
  CHECK(d.sample.file_hash.empty());
  bool listed = false;
  for (const KeyInfo& k : config_keys()) listed = listed || k.name == "sample.file";
  CHECK(listed);  // in --help
  const ExperimentConfig c = parse_config("[sample]\nfile = \"s.txt\"\nfile_hash = \"00000000deadbeef\"\n", "a.toml");
  CHECK(c.sample.file == "s.txt");  // parse_config keeps the text as given
  CHECK(c.sample.file_hash == "00000000deadbeef");
  using gouge::testing::parse_error;
  CHECK_THAT(parse_error("[sample]\nfile = 3\n"), Contains("exp.toml:2: sample.file: expected a string"));
  CHECK_THAT(parse_error("[sample]\nfile = \"a\\u0007b\"\n"), Contains("control character 0x07"));
  CHECK_THAT(parse_error("[sample]\nfile = \"s.txt\"\nfile_hash = \"DEADBEEF00000000\"\n"),
             Contains("exp.toml:3: sample.file_hash: expected \"\" or 16 lowercase hexadecimal digits"));
  CHECK_THAT(parse_error("[sample]\nfile_hash = \"00000000deadbeef\"\n"),
             Contains("sample.file_hash: given without sample.file"));
  // with a file the generator keys are not used, so their cross-key rules do not apply
  CHECK_THAT(parse_error("[sample]\nnx = 4\n"), Contains("sample.nx"));
  CHECK(parse_config("[sample]\nnx = 4\nfile = \"s.txt\"\n", "a.toml").sample.nx == 4);
  // a new file on --set forgets the hash of the old one; "" goes back to generating
  ExperimentConfig o = c;
  apply_override(o, "sample.file=/elsewhere/t.txt");
  CHECK(o.sample.file == "/elsewhere/t.txt");
  CHECK(o.sample.file_hash.empty());
  CHECK_THROWS_WITH(apply_override(o, "sample.file_hash=xyz"), Contains("--set: sample.file_hash: expected"));
  apply_overrides(o, std::vector<std::string>{"sample.file=", "sample.file_hash="});
  CHECK(o.sample.file.empty());
  CHECK(o == ExperimentConfig{});
}

TEST_CASE("a relative sample.file is relative to the TOML file, or to the current directory on --set",
          "[experiment][config][sample_file]") {
  const fs::path dir = scratch("sample_file_relative");
  fs::create_directories(dir / "conf");
  std::ofstream(dir / "conf" / "exp.toml") << "[sample]\nfile = \"../samples/s.txt\"\n";
  const ExperimentConfig c = load_config(dir / "conf" / "exp.toml");
  CHECK(c.sample.file == (fs::absolute(dir) / "samples" / "s.txt").lexically_normal().string());
  std::ofstream(dir / "conf" / "abs.toml") << "[sample]\nfile = \"/abs/s.txt\"\n";
  CHECK(load_config(dir / "conf" / "abs.toml").sample.file == "/abs/s.txt");
  ExperimentConfig o = c;
  apply_override(o, "sample.file=sub/../t.txt");
  CHECK(o.sample.file == (fs::current_path() / "t.txt").string());
  apply_override(o, "material.friction=0");  // another --set leaves the resolved path alone
  CHECK(o.sample.file == (fs::current_path() / "t.txt").string());
  // the resolved configuration round-trips with the absolute path
  CHECK(parse_config(to_toml(c), "resolved.toml") == c);
}

TEST_CASE("make_sample reads a gouge-sample file: the same sample as generating it", "[experiment][sample_file]") {
  const fs::path dir = scratch("sample_file_make");
  const gouge::sample::Sample generated = gouge::sample::generate(small_options());
  gouge::sample::write_sample(generated, dir / "s.txt");
  ExperimentConfig gen;
  static_cast<gouge::sample::SampleOptions&>(gen.sample) = small_options();
  CHECK(same(make_sample(gen), generated));
  ExperimentConfig c;
  c.sample.file = (dir / "s.txt").string();
  c.sample.nx = 40;  // ignored
  CHECK(same(make_sample(c), generated));
  resolve_sample_file(c);
  const std::string bytes = slurp(dir / "s.txt");
  CHECK(c.sample.file_hash ==
        fmt::format("{:016x}", gouge::io::fnv1a64(std::as_bytes(std::span(bytes.data(), bytes.size())))));
  CHECK(c.sample.file_hash == sample_file_hash(bytes));
  CHECK(sample_file_hash("") == "cbf29ce484222325");  // FNV-1a 64 offset basis
  const std::string recorded = c.sample.file_hash;
  resolve_sample_file(c);  // the same file: accepted, the same hash
  CHECK(c.sample.file_hash == recorded);
  CHECK(same(make_sample(c), generated));
}

TEST_CASE("a missing, unreadable, changed or malformed sample file is refused with its name",
          "[experiment][sample_file]") {
  const fs::path dir = scratch("sample_file_bad");
  ExperimentConfig c;
  c.sample.file = (dir / "none.txt").string();
  CHECK_THAT(io_error(c, true), Contains("sample.file: " + c.sample.file + ": no such file"));
  CHECK_THAT(io_error(c, false), Contains(c.sample.file + ": no such file"));
  c.sample.file = dir.string();
  CHECK_THAT(io_error(c, true), Contains(dir.string() + ": not a regular file"));

  gouge::sample::write_sample(gouge::sample::generate(small_options()), dir / "s.txt");
  c.sample.file = (dir / "s.txt").string();
  resolve_sample_file(c);
  // one byte changed after the hash was recorded (the 17th significant digit of a coordinate)
  std::string bytes = slurp(dir / "s.txt");
  const std::size_t at = bytes.rfind(' ') - 1;
  bytes[at] = bytes[at] == '1' ? '2' : '1';
  std::ofstream(dir / "s.txt", std::ios::binary) << bytes;
  for (const bool resolve : {true, false}) {
    const std::string e = io_error(c, resolve);
    CHECK_THAT(e, Contains(c.sample.file + " has changed") && Contains("sample.file_hash = \"" + c.sample.file_hash));
  }
  ExperimentConfig fresh = c;
  fresh.sample.file_hash.clear();
  CHECK_NOTHROW(resolve_sample_file(fresh));  // on a fresh run without a hash the file is taken as it is
  CHECK(fresh.sample.file_hash != c.sample.file_hash);

  std::ofstream(dir / "bad.txt") << "gouge-sample-format 1\nwidth 4\nheight -1\n";
  c.sample.file = (dir / "bad.txt").string();
  c.sample.file_hash.clear();
  CHECK_THROWS_AS(make_sample(c), std::runtime_error);
  CHECK_THROWS_WITH(make_sample(c), Contains("sample.file: " + c.sample.file + ":3: expected 'height"));
}

TEST_CASE("the memory rule applies to a sample file's particles", "[experiment][sample_file]") {
  const fs::path dir = scratch("sample_file_memory");
  gouge::sample::write_sample(gouge::sample::generate(small_options()), dir / "s.txt");  // 30 particles
  ExperimentConfig c;
  c.sample.file = (dir / "s.txt").string();
  c.run.memory_limit_gb = 0.005;  // 5.3 MB + 30 x 4.5 kB = 5.4 MB
  CHECK_THROWS_AS(make_sample(c), std::invalid_argument);
  CHECK_THROWS_WITH(make_sample(c),
                    Contains("sample.file: " + c.sample.file + ": 30 particles would need about 0.0054") &&
                        Contains("more than run.memory_limit_gb = 0.005 GB"));
  c.run.memory_limit_gb = 0.006;
  CHECK(make_sample(c).cells.size() == 30);
}
