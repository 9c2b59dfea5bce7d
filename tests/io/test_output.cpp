// Output side: directories, atomic writes, CSV, archives, summary.json, VTK documents, progress.
#include <gouge/io/archive.hpp>
#include <gouge/io/csv.hpp>
#include <gouge/io/files.hpp>
#include <gouge/io/progress.hpp>
#include <gouge/io/vtk.hpp>

#include "support/run_program.hpp"
#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include <bit>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <limits>
#include <random>
#include <sstream>

#include <unistd.h>

using namespace gouge::io;
using Catch::Matchers::Contains;
namespace fs = std::filesystem;

namespace {

/// A fresh, empty directory for one test.
fs::path scratch(const std::string& name) { return gouge::testing::fresh_dir("io_test", name); }

std::size_t file_count(const fs::path& dir) {
  return static_cast<std::size_t>(std::distance(fs::directory_iterator(dir), fs::directory_iterator{}));
}

std::vector<std::string> lines_of(const fs::path& path) {
  std::istringstream in(read_file(path));
  std::vector<std::string> lines;
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

}  // namespace

TEST_CASE("write_file_atomic replaces whole files and leaves nothing on failure", "[io][files]") {
  const fs::path dir = scratch("atomic");
  write_file_atomic(dir / "a.txt", "first version, long");
  write_file_atomic(dir / "a.txt", "second");
  CHECK(read_file(dir / "a.txt") == "second");
  CHECK(file_count(dir) == 1);
  // Renaming over a non-empty directory fails after the temporary file was written: it must go.
  fs::create_directories(dir / "sub" / "x");
  CHECK_THROWS_WITH(write_file_atomic(dir / "sub", "data"), Contains(": cannot replace the file"));
  CHECK(file_count(dir) == 2);
  CHECK(fs::is_directory(dir / "sub"));
  CHECK_THROWS_WITH(write_file_atomic(dir / "missing" / "f", "data"),
                    Contains("missing/f: cannot create a temporary file"));
  CHECK_THROWS_WITH(read_file(dir / "none"), Contains("none: cannot open for reading"));
}

TEST_CASE("CSV: header with units, exact numbers, checks", "[io][csv]") {
  const fs::path dir = scratch("csv");
  const std::vector<Column> cols{{"time", "s", ""}, {"k", "J", ""}, {"n", "-", ""}};
  {
    CsvWriter w = CsvWriter::create(dir / "t.csv", cols);
    const std::vector<std::array<double, 3>> rows{
        {0.1, 1.0 / 3.0, 7}, {1e-300, -2.5e17, 0}, {std::nextafter(1.0, 2.0), 5e-324, -0.0}};
    for (const auto& r : rows) w.write_row(r);
    CHECK(w.position().rows == 3);
    CHECK(w.position().bytes == fs::file_size(dir / "t.csv"));
    const auto lines = lines_of(dir / "t.csv");
    REQUIRE(lines.size() == 5);
    CHECK(lines[0] == "time,k,n");
    CHECK(lines[1] == "# s,J,-");
    for (std::size_t i = 0; i < rows.size(); ++i) {
      std::istringstream row(lines[i + 2]);
      for (double expected : rows[i]) {
        std::string cell;
        std::getline(row, cell, ',');
        CHECK(std::bit_cast<std::uint64_t>(std::strtod(cell.c_str(), nullptr)) ==
              std::bit_cast<std::uint64_t>(expected));
      }
    }
    CHECK(lines[2] == "0.10000000000000001,0.33333333333333331,7");
    const std::array<double, 3> bad{1.0, std::numeric_limits<double>::quiet_NaN(), 2.0};
    CHECK_THROWS_WITH(w.write_row(bad), Contains("t.csv: row 4: column k is nan (expected a finite number)"));
    const std::array<double, 2> short_row{1.0, 2.0};
    CHECK_THROWS_AS(w.write_row(short_row), std::invalid_argument);
  }
  CHECK_THROWS_AS(CsvWriter::create(dir / "u.csv", {{"a,b", "-", ""}}), std::invalid_argument);
  CHECK_THROWS_WITH(CsvWriter::create(dir / "no" / "t.csv", cols), Contains("no/t.csv: cannot create"));
}

TEST_CASE("CSV: resume truncates to the checkpointed position", "[io][csv]") {
  const fs::path dir = scratch("csv_resume");
  const std::vector<Column> cols{{"time", "s", "t"}, {"kinetic_energy", "J/m", "K"}, {"strain", "-", "gamma"}};
  const std::vector<Column> other{{"start_time", "s", "t_a"}, {"end_time", "s", "t_e"}, {"duration", "s", "d"}};
  std::vector<double> row(cols.size());
  auto fill = [&](double x) {
    for (std::size_t i = 0; i < row.size(); ++i) row[i] = x + static_cast<double>(i);
  };
  CsvPosition at;
  std::string expected;
  {
    CsvWriter w = CsvWriter::create(dir / "ts.csv", cols);
    for (int i = 0; i < 3; ++i) {
      fill(i);
      w.write_row(row);
    }
    at = w.position();
    expected = read_file(dir / "ts.csv");
    for (int i = 0; i < 4; ++i) {  // written after the checkpoint, lost in a crash
      fill(100 + i);
      w.write_row(row);
    }
  }
  {
    CsvWriter w = CsvWriter::resume(dir / "ts.csv", cols, at);
    for (int i = 3; i < 5; ++i) {
      fill(i);
      w.write_row(row);
    }
    CHECK(w.position().rows == 5);
  }
  {
    CsvWriter w = CsvWriter::create(dir / "ref.csv", cols);
    for (int i = 0; i < 5; ++i) {
      fill(i);
      w.write_row(row);
    }
  }
  CHECK(read_file(dir / "ts.csv") == read_file(dir / "ref.csv"));
  CHECK(read_file(dir / "ts.csv").starts_with(expected));

  CHECK_THROWS_WITH(CsvWriter::resume(dir / "ts.csv", other, at),
                    Contains("ts.csv: the header differs from the columns this program writes"));
  CHECK_THROWS_WITH(CsvWriter::resume(dir / "ts.csv", cols, CsvPosition{1u << 30, 9}),
                    Contains("the checkpoint expects at least 1073741824"));
  CHECK_THROWS_WITH(CsvWriter::resume(dir / "gone.csv", cols, at), Contains("gone.csv: cannot reopen to resume"));
}

namespace {
enum class Color : std::uint8_t { red = 3, green = 7 };

struct Inner {
  std::vector<gouge::Vec2> points;
  std::array<std::int32_t, 3> ids{};
  template <class Archive>
  void serialize(Archive& ar) {
    ar(points, ids);
  }
  friend bool operator==(const Inner&, const Inner&) = default;
};

struct State {
  double t = 0;
  std::uint64_t step = 0;
  Color color = Color::red;
  std::string name;
  std::vector<double> x;
  std::vector<bool> flags;
  std::pair<int, double> pair{};
  std::vector<Inner> inner;
  std::vector<std::string> words;
  gouge::Vec2 v = gouge::Vec2::Zero();
  std::mt19937_64 rng;
  template <class Archive>
  void serialize(Archive& ar) {
    ar(t, step, color, name, x, flags, pair, inner, words, v, rng);
  }
};

State sample_state() {
  State s;
  s.t = 0.1 + 0.2;
  s.step = 1234567890123ULL;
  s.color = Color::green;
  s.name = std::string("name with\0nul", 13);
  s.x = {-0.0, 5e-324, std::numeric_limits<double>::infinity(), 1.0 / 3.0};
  s.flags = {true, false, true};
  s.pair = {-4, 2.5};
  s.inner = {{{gouge::Vec2(1, 2), gouge::Vec2(3, 4)}, {1, 2, 3}}, {{}, {4, 5, 6}}};
  s.words = {"a", "", "ccc"};
  s.v = gouge::Vec2(-1.5, 1e-17);
  s.rng.seed(99);
  for (int i = 0; i < 1000; ++i) (void)s.rng();
  return s;
}

void check_equal(State& a, State& b) {
  CHECK(std::bit_cast<std::uint64_t>(a.t) == std::bit_cast<std::uint64_t>(b.t));
  CHECK(a.step == b.step);
  CHECK(a.color == b.color);
  CHECK(a.name == b.name);
  REQUIRE(a.x.size() == b.x.size());
  for (std::size_t i = 0; i < a.x.size(); ++i) {
    CHECK(std::bit_cast<std::uint64_t>(a.x[i]) == std::bit_cast<std::uint64_t>(b.x[i]));
  }
  CHECK(a.flags == b.flags);
  CHECK(a.pair == b.pair);
  CHECK(a.inner == b.inner);
  CHECK(a.words == b.words);
  CHECK(a.v == b.v);
  for (int i = 0; i < 10; ++i) CHECK(a.rng() == b.rng());  // same random stream from here on
}
}  // namespace

TEST_CASE("archive: every supported type round-trips bit for bit", "[io][archive]") {
  const fs::path dir = scratch("archive");
  State in = sample_state();
  BinaryWriter w("test state", 3);
  w(in);
  w.commit(dir / "s.bin");
  CHECK(file_count(dir) == 1);
  State out;
  BinaryReader r(dir / "s.bin", "test state", 3);
  r(out);
  r.finish();
  check_equal(in, out);
}

TEST_CASE("archive: corrupt, truncated and mismatched files give clear errors", "[io][archive]") {
  const fs::path dir = scratch("archive_bad");
  BinaryWriter w("test state", 3);
  w(sample_state());
  const std::vector<std::byte> good = w.bytes();
  auto reader_error = [&](std::vector<std::byte> bytes, std::string_view kind = "test state", std::uint32_t v = 3) {
    try {
      BinaryReader r(std::move(bytes), "ck.bin", kind, v);
      State s;
      r(s);
      r.finish();
    } catch (const ArchiveError& e) {
      return std::string(e.what());
    }
    FAIL("no ArchiveError");
    return std::string();
  };
  auto cut = good;
  cut.pop_back();
  CHECK_THAT(reader_error(cut), Contains("ck.bin: truncated or padded: the header announces"));
  CHECK_THAT(reader_error({good.begin(), good.begin() + 10}),
             Contains("ck.bin: truncated: the file ends inside the header"));
  CHECK_THAT(reader_error({}), Contains("ck.bin: truncated"));
  auto flipped = good;
  flipped[flipped.size() / 2 + 20] ^= std::byte{0x10};
  CHECK_THAT(reader_error(flipped), Contains("ck.bin: checksum mismatch: the file is corrupt"));
  auto magic = good;
  magic[0] = std::byte{'X'};
  CHECK_THAT(reader_error(magic), Contains("ck.bin: not a gouge archive (bad magic)"));
  CHECK_THAT(reader_error(good, "other"), Contains("ck.bin: is a \"test state\" archive, expected \"other\""));
  CHECK_THAT(reader_error(good, "test state", 4),
             Contains("ck.bin: \"test state\" version 3, this program reads version 4"));

  BinaryWriter small("test state", 3);
  small(1.0, std::string("abc"));
  CHECK_THAT(reader_error(small.bytes()), Contains("the payload ends early"));
  BinaryWriter huge_count("test state", 3);
  huge_count(0.0, std::uint64_t{0}, Color::red, std::uint64_t{1} << 60);  // a string "of 2^60 bytes"
  CHECK_THAT(reader_error(huge_count.bytes()), Contains("a stored count of 1152921504606846976 exceeds"));
  BinaryWriter extra("test state", 3);
  extra(sample_state(), 1);
  CHECK_THAT(reader_error(extra.bytes()), Contains("4 payload bytes left unread"));

  CHECK_THROWS_WITH(BinaryReader(dir / "none.bin", "test state", 3), Contains("none.bin: cannot open the checkpoint"));
  std::ofstream(dir / "text.bin") << "hello";
  CHECK_THROWS_WITH(BinaryReader(dir / "text.bin", "test state", 3), Contains("text.bin: truncated"));
}

namespace {
/// The simulation's protocol: named entries.
struct Named {
  std::uint64_t step = 0;
  std::vector<double> x;
  template <class Archive>
  void serialize(Archive& ar) {
    ar("named.step", step);
    ar("named.x", x);
  }
};
}  // namespace

TEST_CASE("archive: named entries round-trip and are checked by name", "[io][archive]") {
  Named in{42, {1.0, 2.0, 3.0}};
  BinaryWriter w("named", 1);
  w(in);
  std::string_view label = "tail";
  w(label, 7.5);
  Named out;
  double tail = 0.0;
  BinaryReader r(w.bytes(), "n.bin", "named", 1);
  r(out);
  r(std::string_view("tail"), tail);
  r.finish();
  CHECK(out.step == 42);
  CHECK(out.x == in.x);
  CHECK(tail == 7.5);

  BinaryReader wrong(w.bytes(), "n.bin", "named", 1);
  std::uint64_t step = 0;
  CHECK_THROWS_WITH(wrong("named.time", step),
                    Contains("n.bin: entry \"named.step\" found where \"named.time\" was expected"));
  BinaryWriter cut("named", 1);
  cut("named.step", std::uint64_t{1});
  cut("named.x", std::uint64_t{5});  // claims 5 doubles, holds none
  BinaryReader short_reader(cut.bytes(), "n.bin", "named", 1);
  CHECK_THROWS_WITH(short_reader(out), Contains("n.bin: entry \"named.x\": a stored count of 5 exceeds"));
}

TEST_CASE("archive: a stored count is checked against the bytes left before allocating", "[io][archive]") {
  // a payload crafted by hand: [u32 name size][name][u64 count][elements]
  const auto payload = [](std::uint64_t count, std::size_t element_bytes) {
    BinaryWriter w("counts", 1);
    const std::string_view name = "v";
    const auto n = static_cast<std::uint32_t>(name.size());
    w.raw(&n, sizeof n);
    w.raw(name.data(), name.size());
    w.raw(&count, sizeof count);
    const std::vector<std::byte> data(element_bytes, std::byte{0});
    w.raw(data.data(), data.size());
    return w.bytes();
  };
  SECTION("2^62 elements") {
    BinaryReader r(payload(std::uint64_t{1} << 62, 16), "c.bin", "counts", 1);
    std::vector<double> v;
    CHECK_THROWS_WITH(r("v", v), Contains("c.bin: entry \"v\": a stored count of 4611686018427387904 exceeds the 16"));
    CHECK(v.empty());
    CHECK(v.capacity() == 0);  // nothing was allocated
  }
  SECTION("as many elements as bytes left, but each element is 8 bytes") {
    BinaryReader r(payload(16, 16), "c.bin", "counts", 1);
    std::vector<double> v;
    CHECK_THROWS_WITH(r("v", v), Contains("a stored count of 16 exceeds the 16 bytes left"));
    CHECK(v.capacity() == 0);
    BinaryReader bytes_ok(payload(16, 16), "c.bin", "counts", 1);
    std::vector<std::uint8_t> u;  // 16 one-byte elements fit
    bytes_ok("v", u);
    bytes_ok.finish();
    CHECK(u.size() == 16);
  }
  SECTION("exactly the elements left") {
    BinaryReader r(payload(2, 16), "c.bin", "counts", 1);
    std::vector<double> v{7.0};
    r("v", v);
    r.finish();
    CHECK(v == std::vector<double>{0.0, 0.0});
  }
  SECTION("a string and a vector of strings") {
    BinaryReader r(payload(17, 16), "c.bin", "counts", 1);
    std::string text;
    CHECK_THROWS_WITH(r("v", text), Contains("a stored count of 17 exceeds the 16 bytes left"));
    CHECK(text.empty());
    BinaryReader rs(payload(std::uint64_t{1} << 40, 16), "c.bin", "counts", 1);
    std::vector<std::string> words;
    CHECK_THROWS_WITH(rs("v", words), Contains("a stored count of 1099511627776 exceeds"));
    CHECK(words.capacity() == 0);
    BinaryReader three(payload(3, 16), "c.bin", "counts", 1);  // each string takes at least its 8-byte count
    CHECK_THROWS_WITH(three("v", words), Contains("a stored count of 3 exceeds the 16 bytes left"));
    CHECK(words.capacity() == 0);
  }
}

TEST_CASE("fnv1a64 matches the published test vectors", "[io][archive]") {
  auto h = [](std::string_view s) { return fnv1a64(std::as_bytes(std::span(s.data(), s.size()))); };
  CHECK(h("") == 0xcbf29ce484222325ULL);
  CHECK(h("a") == 0xaf63dc4c8601ec8cULL);
  CHECK(h("foobar") == 0x85944171f73967e8ULL);
}

TEST_CASE("VTK documents check their inputs; .pvd round-trips", "[io][vtk]") {
  const std::vector<gouge::Vec2> tri{{0, 0}, {1, 0}, {0, 1}};
  const std::vector<std::uint32_t> offsets{0, 3};
  const std::vector<double> one{1.0};
  const std::vector<double> two{1.0, 2.0};
  ParticleFrame f{.vertices = tri, .offsets = offsets, .rotation = one};
  const std::string ascii = vtp_particles(f, VtkEncoding::ascii);
  CHECK_THAT(ascii, Contains("NumberOfPoints=\"3\""));
  CHECK_THAT(ascii, Contains("NumberOfPolys=\"1\""));
  CHECK_THAT(ascii, Contains("Name=\"rotation\""));
  CHECK_THAT(vtp_particles(f, VtkEncoding::binary), Contains("<AppendedData encoding=\"raw\">"));
  f.rotation = two;
  CHECK_THROWS_WITH(vtp_particles(f, VtkEncoding::ascii), Contains("\"rotation\" has 2 entries for 1 cells"));
  const std::vector<std::uint32_t> bad_offsets{0, 2};
  CHECK_THROWS_AS(vtp_particles(ParticleFrame{.vertices = tri, .offsets = bad_offsets}, VtkEncoding::ascii),
                  std::invalid_argument);
  const std::vector<gouge::Vec2> ends{{0, 0}};
  CHECK_THROWS_WITH(vtp_contacts(ContactFrame{.from = tri, .to = ends}, VtkEncoding::ascii),
                    Contains("3 line starts but 1 ends"));
  CHECK_THAT(vtp_contacts(ContactFrame{}, VtkEncoding::binary), Contains("NumberOfLines=\"0\""));

  const fs::path dir = scratch("pvd");
  PvdIndex index(dir / "snapshots.pvd");
  index.add({0.0, 0, "p_0.vtp"});
  index.add({0.5, 1, "c_0&1.vtp"});
  index.add({1.25, 0, "p_1.vtp"});
  PvdIndex loaded = PvdIndex::load(dir / "snapshots.pvd");
  CHECK(loaded.entries() == index.entries());
  loaded.drop_after(0.5);
  CHECK(loaded.entries().size() == 2);
  CHECK(PvdIndex::load(dir / "snapshots.pvd").entries().size() == 2);
  PvdIndex::restore(dir / "snapshots.pvd", index.entries());
  CHECK(PvdIndex::load(dir / "snapshots.pvd").entries() == index.entries());
  write_file_atomic(dir / "junk.pvd", "<VTKFile type=\"Collection\">\n<DataSet timestep=\"x\" file=\"a\"/>\n");
  CHECK_THROWS_WITH(PvdIndex::load(dir / "junk.pvd"), Contains("junk.pvd:2: unexpected DataSet line"));
  write_file_atomic(dir / "junk2.pvd", "hello\n");
  CHECK_THROWS_WITH(PvdIndex::load(dir / "junk2.pvd"), Contains("junk2.pvd: not a VTK collection"));
}

TEST_CASE("progress is throttled and silent when not asked for", "[io][progress]") {
  double now = 0.0;
  int clock_reads = 0;
  auto clock = [&] {
    ++clock_reads;
    return now;
  };
  std::FILE* out = std::tmpfile();
  REQUIRE(out);
  Progress p(0, 100000, out, clock);
  for (std::uint64_t step = 0; step < 100000; ++step) {
    now += 1e-4;  // 10,000 steps per second
    p.update(step, 1e-7 * static_cast<double>(step), 3);
  }
  p.finish();
  // 10 s of run: at most 2 lines a second, and the clock is read only every few hundred steps.
  CHECK(p.reports() >= 15);
  CHECK(p.reports() <= 21);
  CHECK(clock_reads < 1000);
  std::rewind(out);
  std::string text(4096, '\0');
  text.resize(std::fread(text.data(), 1, text.size(), out));
  std::fclose(out);
  CHECK_THAT(text, Contains("events 3"));
  CHECK_THAT(text, Contains("10000 steps/s"));
  CHECK_THAT(text, Contains("left 0:0"));
  CHECK(text.back() == '\n');

  clock_reads = 0;
  Progress silent(0, 100, nullptr, clock);
  for (std::uint64_t step = 0; step < 100; ++step) silent.update(step, 0.0, 0);
  silent.finish();
  CHECK(silent.reports() == 0);
  CHECK(clock_reads == 0);
}
