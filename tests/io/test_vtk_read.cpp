// Reading .vtp files back (include/gouge/io/vtk.hpp: read_vtp): every value that vtp_particles and
// vtp_contacts write comes back exactly, in both encodings; damaged files are refused by name.
#include <gouge/io/files.hpp>
#include <gouge/io/vtk.hpp>

#include "support/run_program.hpp"
#include <catch2/catch.hpp>

#include <cmath>
#include <filesystem>
#include <numbers>
#include <string>
#include <vector>

using namespace gouge::io;
using Catch::Matchers::Contains;
namespace fs = std::filesystem;

namespace {

/// A fresh, empty directory for one test.
fs::path scratch(const std::string& name) { return gouge::testing::fresh_dir("io_test", name); }

/// Seven polygons with 3..7 vertices and values that are not round in binary.
struct Particles {
  std::vector<gouge::Vec2> vertices, velocity;
  std::vector<std::uint32_t> offsets{0};
  std::vector<double> theta;
  std::vector<std::int32_t> kind;
  std::vector<std::int64_t> id;
  Particles() {
    for (int i = 0; i < 7; ++i) {
      const int nv = 3 + i % 5;
      for (int k = 0; k < nv; ++k) {
        const double a = 2 * std::numbers::pi * k / nv + 0.1 * i;
        vertices.emplace_back(2.0 * i + 0.4 * std::cos(a), 0.5 * i + 0.4 * std::sin(a));
      }
      offsets.push_back(static_cast<std::uint32_t>(vertices.size()));
      velocity.emplace_back(0.1 * i, -std::sqrt(2.0) * i);
      theta.push_back(-std::numbers::pi / 3 * i);
      kind.push_back(i % 3);
      id.push_back(1'000'000'007LL * i);
    }
  }
  [[nodiscard]] ParticleFrame frame() const {
    return {.vertices = vertices, .offsets = offsets, .velocity = velocity, .accumulated_rotation = theta,
            .kind = kind, .id = id};
  }
};

}  // namespace

TEST_CASE("read_vtp: particles and contacts come back exactly, ascii and binary", "[io][vtk]") {
  const fs::path dir = scratch("vtk_read");
  const Particles p;
  const std::vector<gouge::Vec2> from{{0, 0}, {1, 0.5}}, to{{0.5, 1}, {2, 0.25}}, point{{0.25, 0.5}, {1.5, 0.375}};
  const std::vector<double> delta{1e-3 / 3, 2e-4}, strain{1e-3 / 3 / std::hypot(0.5, 1.0), 2e-4 / std::hypot(1.0, 0.25)};
  const std::vector<std::uint8_t> sliding{1, 0};
  const ContactFrame c{.from = from, .to = to, .point = point, .deformation = delta, .sliding = sliding,
                       .normal_strain = strain};
  for (const auto encoding : {VtkEncoding::ascii, VtkEncoding::binary}) {
    const std::string tag = encoding == VtkEncoding::ascii ? "ascii" : "binary";
    write_particles(dir / (tag + "_particles.vtp"), p.frame(), encoding);
    write_contacts(dir / (tag + "_contacts.vtp"), c, encoding);
    const VtpData d = read_vtp(dir / (tag + "_particles.vtp"));
    REQUIRE(d.poly_offsets.size() == 7);
    REQUIRE(d.line_offsets.empty());
    REQUIRE(d.points.size() == p.vertices.size());
    for (std::size_t i = 0; i < 7; ++i) {
      const auto poly = d.polygon(i);
      REQUIRE(poly.size() == p.offsets[i + 1] - p.offsets[i]);
      for (std::size_t k = 0; k < poly.size(); ++k) REQUIRE(poly[k] == p.vertices[p.offsets[i] + k]);
    }
    const VtpArray& v = d.cell_array("velocity", 3);
    for (std::size_t i = 0; i < 7; ++i) {
      REQUIRE(v.values[3 * i] == p.velocity[i].x());
      REQUIRE(v.values[3 * i + 1] == p.velocity[i].y());
      REQUIRE(v.values[3 * i + 2] == 0.0);
    }
    REQUIRE(d.cell_array("accumulated_rotation").values == p.theta);
    REQUIRE(d.cell_array("kind").values == std::vector<double>{0, 1, 2, 0, 1, 2, 0});
    REQUIRE(d.cell_array("id").values[6] == 6'000'000'042.0);
    CHECK(d.find("rotation") == nullptr);  // omitted when empty
    CHECK_THROWS_WITH(d.cell_array("rotation"), Contains("no cell array \"rotation\"") && Contains("velocity"));
    CHECK_THROWS_WITH(d.cell_array("velocity"), Contains("has 3 components, expected 1"));

    const VtpData e = read_vtp(dir / (tag + "_contacts.vtp"));
    REQUIRE(e.line_offsets == std::vector<std::size_t>{2, 4});
    REQUIRE(e.points[e.line_connectivity[2]] == from[1]);
    REQUIRE(e.points[e.line_connectivity[3]] == to[1]);
    REQUIRE(e.cell_array("deformation").values == delta);
    REQUIRE(e.cell_array("normal_strain").values == strain);
    REQUIRE(e.cell_array("sliding").values == std::vector<double>{1, 0});
    REQUIRE(e.cell_array("point", 3).values[3] == 1.5);
  }
}

TEST_CASE("read_vtp: damaged or foreign files are refused naming the file", "[io][vtk]") {
  const fs::path dir = scratch("vtk_read_bad");
  const Particles p;
  const std::string binary = vtp_particles(p.frame(), VtkEncoding::binary);
  const std::string ascii = vtp_particles(p.frame(), VtkEncoding::ascii);
  const auto refused = [&](const std::string& name, const std::string& text) {
    write_file_atomic(dir / name, text);
    try {
      (void)read_vtp(dir / name);
    } catch (const IoError& e) {
      return std::string(e.what());
    }
    return std::string("(accepted)");
  };
  CHECK_THAT(refused("truncated.vtp", binary.substr(0, binary.size() - 200)),
             Contains("truncated.vtp") && Contains("truncated"));
  CHECK_THAT(refused("collection.vtp", "<?xml version=\"1.0\"?>\n<VTKFile type=\"Collection\">\n</VTKFile>\n"),
             Contains("collection.vtp") && Contains("not PolyData"));
  CHECK_THAT(refused("text.vtp", "hello\n"), Contains("no <VTKFile>"));
  std::string word = ascii;
  const std::size_t at = word.find('>', word.find("Name=\"velocity\"")) + 1;
  word.insert(at, " oops ");
  CHECK_THAT(refused("word.vtp", word), Contains("word.vtp") && Contains("\"velocity\"") && Contains("not a number"));
  std::string short_array = ascii;
  const std::size_t k = short_array.find("Name=\"kind\"");
  const std::size_t body = short_array.find('>', k) + 1;
  short_array.erase(body, short_array.find("</DataArray>", body) - body);
  short_array.insert(body, "\n0 1 2\n");
  CHECK_THAT(refused("short.vtp", short_array), Contains("\"kind\" has 3 tuples for 7 cells"));
  std::string compressed = binary;
  compressed.replace(compressed.find("header_type"), 0, "compressor=\"vtkZLibDataCompressor\" ");
  CHECK_THAT(refused("compressed.vtp", compressed), Contains("compressed"));
  CHECK_THROWS_WITH(read_vtp(dir / "missing.vtp"), Contains("missing.vtp"));
}
