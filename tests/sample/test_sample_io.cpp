// Tests of the sample file format: exact round trip, atomic writing, and refusal of every kind of
// malformed file with "file:line: what".
#include <gouge/sample/sample.hpp>
#include <gouge/sample/svg.hpp>

#include <catch2/catch.hpp>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>
#include <string>
#include <vector>

namespace fs = std::filesystem;
using gouge::Vec2;
using gouge::sample::Sample;
using gouge::sample::SampleOptions;

namespace {

fs::path scratch(const std::string& name) {
  const fs::path dir = fs::path(GOUGE_BINARY_DIR) / "tests" / "sample" / "scratch";
  fs::create_directories(dir);
  return dir / name;
}

fs::path write_text(const std::string& name, const std::string& text) {
  const fs::path p = scratch(name);
  std::ofstream(p, std::ios::binary) << text;
  return p;
}

const std::string header = "gouge-sample-format 1\nwidth 4\nheight 2\n";

/// Two unit squares side by side in a 4 × 2 box, then `extra` particle lines.
std::string squares(const std::string& extra = "", int count = 2) {
  return header + "particles " + std::to_string(count) + "\n" +
         "bulk 4 0 0 1 0 1 1 0 1\n"
         "bottom_wall 4 1 0 2 0 2 1 1 1\n" +
         extra;
}

}  // namespace

TEST_CASE("write then read gives the same sample bit for bit") {
  SampleOptions o;
  o.nx = 12, o.ny = 9, o.lambda = 2.3, o.orientation_deg = 63, o.spacing = 0.37, o.seed = 8;
  const Sample s = gouge::sample::generate(o);
  const fs::path p = scratch("roundtrip.txt");
  gouge::sample::write_sample(s, p);
  REQUIRE_FALSE(fs::exists(fs::path(p.string() + ".part")));
  const Sample back = gouge::sample::read_sample(p);
  REQUIRE(back.width == s.width);
  REQUIRE(back.height == s.height);
  REQUIRE(back.kinds == s.kinds);
  REQUIRE(back.cells.size() == s.cells.size());
  for (std::size_t k = 0; k < s.cells.size(); ++k) {
    REQUIRE(back.cells[k].size() == s.cells[k].size());
    for (int i = 0; i < s.cells[k].size(); ++i) REQUIRE(back.cells[k][i] == s.cells[k][i]);
  }
}

TEST_CASE("comments, blank lines, CRLF and an empty sample are accepted") {
  const Sample s = gouge::sample::read_sample(
      write_text("ok.txt", "# made by hand\r\n\r\n" + header + "particles 2\n  # the squares\n"
                           "bulk 4 0 0 1 0 1 1 0 1\r\nbottom_wall 4 1 0 2 0 2 1 1 1\n\n"));
  REQUIRE(s.cells.size() == 2);
  REQUIRE(s.kinds[1] == gouge::sample::Kind::bottom_wall);
  REQUIRE(s.cells[1][2] == Vec2(2, 1));
  REQUIRE(gouge::sample::read_sample(write_text("empty_sample.txt", header + "particles 0\n")).cells.empty());
}

TEST_CASE("a box far larger than its particles is checked (the overlap check's bin counts are clamped)") {
  using Catch::Matchers::Contains;
  // height / particle size = 1e17 does not fit in an int (undefined behaviour before the clamp)
  const std::string tall = "gouge-sample-format 1\nwidth 4\nheight 1e17\n";
  const Sample s = gouge::sample::read_sample(write_text("tall.txt", tall + "particles 1\nbulk 4 0 0 1 0 1 1 0 1\n"));
  REQUIRE(s.cells.size() == 1);
  REQUIRE_THROWS_WITH(gouge::sample::read_sample(write_text(
                          "tall_overlap.txt", tall + "particles 2\nbulk 4 0 0 1 0 1 1 0 1\nbulk 4 0.5 0.5 1.5 0.5 1.5 1.5 0.5 1.5\n")),
                      Contains("particle 1 overlaps particle 0"));
}

TEST_CASE("malformed sample files are refused with the file, the line and what was expected") {
  using Catch::Matchers::Contains;
  struct Bad {
    const char* name;
    std::string text;
    const char* what;  // expected part of the message (after "file:line: ")
    int line;
  };
  const std::vector<Bad> cases = {
      {"empty", "", "file ended before the format line", 0},
      {"tag", "gouge-sample 1\n", "expected 'gouge-sample-format 1'", 1},
      {"version", "gouge-sample-format 2\n", "format version 2 is not supported", 1},
      {"no_width", "gouge-sample-format 1\nheight 2\n", "expected 'width", 2},
      {"neg_width", "gouge-sample-format 1\nwidth -4\n", "expected 'width <positive", 2},
      {"nan_width", "gouge-sample-format 1\nwidth nan\n", "expected 'width", 2},
      {"text_height", "gouge-sample-format 1\nwidth 4\nheight two\n", "expected 'height", 3},
      {"truncated_header", "gouge-sample-format 1\nwidth 4\nheight 2\n", "file ended before 'particles'", 3},
      {"neg_count", header + "particles -1\n", "expected 'particles <count", 4},
      // a count the file cannot hold: refused without reserving room for it (18 GB here)
      {"huge_count", header + "particles 67108864\n", "file ended after 0 of 67108864 particles", 4},
      {"short", squares("", 3), "file ended after 2 of 3 particles", 6},
      {"extra", squares("bulk 4 2 0 3 0 3 1 2 1\n"), "expected the end of the file after 2 particles", 7},
      {"kind", header + "particles 1\nwall 4 0 0 1 0 1 1 0 1\n", "particle 0: unknown kind 'wall'", 5},
      {"two_vertices", header + "particles 1\nbulk 2 0 0 1 0\n", "vertex count of at least 3", 5},
      {"no_count", header + "particles 1\nbulk\n", "vertex count of at least 3", 5},
      {"capacity", header + "particles 1\nbulk 17" + std::string(34, ' ') + "\n", "more than the capacity 16", 5},
      {"few_coords", header + "particles 1\nbulk 4 0 0 1 0 1 1 0\n", "expected 8 coordinates for 4 vertices, got 7", 5},
      {"inf", header + "particles 1\nbulk 3 0 0 1e999 0 0 1\n", "vertex 1 x coordinate '1e999' is not a finite number", 5},
      {"nan", header + "particles 1\nbulk 3 0 0 1 0 nan 1\n", "vertex 2 x coordinate 'nan'", 5},
      {"junk", header + "particles 1\nbulk 3 0 0 1.0x 0 0 1\n", "'1.0x' is not a finite number", 5},
      {"clockwise", header + "particles 1\nbulk 4 0 0 0 1 1 1 1 0\n", "particle 0 is clockwise", 5},
      {"nonconvex", header + "particles 1\nbulk 5 0 0 2 0 2 2 1 0.5 0 2\n", "particle 0 is not convex", 5},
      {"repeated", header + "particles 1\nbulk 4 0 0 1 0 1 0 0 1\n", "particle 0 repeats vertex", 5},
      {"below", header + "particles 1\nbulk 3 0 -0.5 1 0 0 1\n", "particle 0 reaches y = -0.5 outside the box", 5},
      {"above", header + "particles 1\nbulk 3 0 0 1 0 0 2.5\n", "outside the box 0 ≤ y ≤ 2", 5},
      {"wide", header + "particles 1\nbulk 3 0 0 4 0 0 1\n", "not narrower than the period 4", 5},
      {"overlap", squares("bulk 4 0.5 0.5 1.5 0.5 1.5 1.5 0.5 1.5\n", 3), "particle 2 overlaps particle 0", 7},
      {"inside", squares("bulk 3 0.2 0.2 0.6 0.2 0.2 0.6\n", 3), "particle 2 overlaps particle 0", 7},
      {"periodic", squares("top_wall 4 3.5 0 4.5 0 4.5 1 3.5 1\n", 3),
       "particle 2 overlaps particle 0 by an area of 0.5 across the periodic boundary", 7},
  };
  for (const Bad& b : cases) {
    CAPTURE(b.name);
    const fs::path p = write_text(std::string("bad_") + b.name + ".txt", b.text);
    const std::string where = p.string() + ":" + std::to_string(b.line) + ": ";
    REQUIRE_THROWS_WITH(gouge::sample::read_sample(p), Contains(where) && Contains(b.what));
  }
  REQUIRE_THROWS_WITH(gouge::sample::read_sample(scratch("no_such_file.txt")), Contains("cannot open sample file"));
}

TEST_CASE("writing refuses an invalid sample and never leaves a partial file") {
  using Catch::Matchers::Contains;
  Sample s = gouge::sample::generate({});
  std::swap(s.cells[3][0], s.cells[3][1]);  // now clockwise or non-convex
  const fs::path p = scratch("invalid_out.txt");
  fs::remove(p);
  REQUIRE_THROWS_WITH(gouge::sample::write_sample(s, p), Contains("particle 3"));
  REQUIRE_FALSE(fs::exists(p));
  const fs::path nowhere = scratch("no_dir") / "deeper" / "out.txt";
  REQUIRE_THROWS_WITH(gouge::sample::write_sample(gouge::sample::generate({}), nowhere), Contains("cannot create a temporary file"));
  REQUIRE_FALSE(fs::exists(nowhere));
}

TEST_CASE("SVG drawing has one polygon per cell, walls in their own colours") {
  const Sample s = gouge::sample::generate({});
  const std::string svg = gouge::sample::to_svg(s);
  auto count = [&svg](const std::string& what) {
    std::size_t n = 0;
    for (std::size_t at = svg.find(what); at != std::string::npos; at = svg.find(what, at + 1)) ++n;
    return n;
  };
  REQUIRE(count("<polygon") == 256);
  REQUIRE(count("class=\"bottom_wall\"") == 16);
  REQUIRE(count("class=\"top_wall\"") == 16);
  REQUIRE(svg.rfind("</svg>") != std::string::npos);
}

TEST_CASE("orientation text: H, V or degrees") {
  using Catch::Matchers::Contains;
  REQUIRE(gouge::sample::parse_orientation("H") == 0.0);
  REQUIRE(gouge::sample::parse_orientation("V") == 90.0);
  REQUIRE(gouge::sample::parse_orientation("30") == 30.0);
  REQUIRE(gouge::sample::parse_orientation("-12.5") == -12.5);
  for (const char* bad : {"", "X", "45deg", "nan", "inf", " 3", "HV"}) {
    CAPTURE(bad);
    REQUIRE_THROWS_WITH(gouge::sample::parse_orientation(bad), Contains("orientation: expected H, V or an angle"));
  }
}

TEST_CASE("randomly damaged files are read or refused, never anything else") {
  SampleOptions o;
  o.nx = 4, o.ny = 3, o.lambda = 2.0, o.orientation_deg = 20;
  const fs::path good = scratch("mutate_base.txt");
  gouge::sample::write_sample(gouge::sample::generate(o), good);
  std::ostringstream buffer;
  buffer << std::ifstream(good, std::ios::binary).rdbuf();
  const std::string base = buffer.str();
  std::mt19937_64 rng(12345);
  const std::string alphabet = "0123456789 .-+eE\n#xn\t";
  int refused = 0, accepted = 0;
  for (int trial = 0; trial < 400; ++trial) {
    std::vector<char> bytes(base.begin(), base.end());
    const int edits = 1 + static_cast<int>(rng() % 4);
    for (int e = 0; e < edits && !bytes.empty(); ++e) {
      const auto at = static_cast<std::ptrdiff_t>(rng() % bytes.size());
      const char c = alphabet[rng() % alphabet.size()];
      switch (rng() % 3) {
        case 0: bytes[static_cast<std::size_t>(at)] = c; break;  // replace a byte
        case 1:                                                  // delete a few
          bytes.erase(bytes.begin() + at, bytes.begin() + std::min<std::ptrdiff_t>(std::ssize(bytes), at + 1 + static_cast<std::ptrdiff_t>(rng() % 8)));
          break;
        default: bytes.insert(bytes.begin() + at, c); break;  // insert one
      }
    }
    const std::string text(bytes.begin(), bytes.end());
    const fs::path p = write_text("mutated.txt", text);
    try {
      const Sample s = gouge::sample::read_sample(p);
      REQUIRE(gouge::sample::validation_problem(s).empty());
      ++accepted;
    } catch (const std::runtime_error& err) {
      REQUIRE(std::string(err.what()).rfind(p.string() + ":", 0) == 0);  // "file:line: ..."
      ++refused;
    }
  }
  REQUIRE(refused > 100);  // most damage is caught...
  REQUIRE(accepted > 0);   // ...and some is harmless (a changed digit, a comment)
}

TEST_CASE("a header claiming more particles than the file can hold allocates for what is there") {
  // found by fuzz_sample: 'particles 14486482' over a few bytes reserved 4 GB before reading a line
  const std::string text = "gouge-sample-format 1\nwidth 3\nheight 3\nparticles 67108864\nbulk 3 0 0 1 0 0 1\n";
  try {
    (void)gouge::sample::parse_sample(text, "claims.txt");
    FAIL("accepted");
  } catch (const std::runtime_error& e) {
    CHECK_THAT(e.what(), Catch::Matchers::Contains("claims.txt"));
    CHECK_THAT(e.what(), Catch::Matchers::Contains("of 67108864 particles"));
  }
}
