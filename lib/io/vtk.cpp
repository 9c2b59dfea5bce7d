// VTK XML PolyData writer (ASCII or appended raw binary) and .pvd collections.
#include <gouge/io/files.hpp>
#include <gouge/io/vtk.hpp>

#include <fmt/format.h>

#include <cstring>
#include <regex>
#include <sstream>
#include <stdexcept>

namespace gouge::io {

namespace {

template <class T>
constexpr std::string_view vtk_type() {
  if constexpr (std::is_same_v<T, double>) return "Float64";
  if constexpr (std::is_same_v<T, std::int64_t>) return "Int64";
  if constexpr (std::is_same_v<T, std::int32_t>) return "Int32";
  if constexpr (std::is_same_v<T, std::uint8_t>) return "UInt8";
}

/// Accumulates the XML and, for binary output, the appended raw data block.
class Document {
 public:
  explicit Document(VtkEncoding encoding) : encoding_(encoding) {}

  std::string xml;

  /// A <DataArray> of `values` (components interleaved).
  template <class T>
  void array(std::string_view name, int components, const std::vector<T>& values) {
    xml += fmt::format(R"(        <DataArray type="{}"{} NumberOfComponents="{}" format="{}")", vtk_type<T>(),
                       name.empty() ? "" : fmt::format(R"( Name="{}")", name), components,
                       encoding_ == VtkEncoding::ascii ? "ascii" : "appended");
    if (encoding_ == VtkEncoding::ascii) {
      xml += ">\n";
      std::size_t i = 0;
      for (const T& v : values) {
        if constexpr (std::is_floating_point_v<T>) {
          fmt::format_to(std::back_inserter(xml), "{:.17g}", v);
        } else {
          fmt::format_to(std::back_inserter(xml), "{}", static_cast<std::int64_t>(v));
        }
        xml += (++i % 9 == 0 || i == values.size()) ? '\n' : ' ';
      }
      xml += "        </DataArray>\n";
    } else {
      xml += fmt::format(" offset=\"{}\"/>\n", appended_.size());
      const std::uint64_t bytes = values.size() * sizeof(T);
      append(&bytes, sizeof bytes);
      append(values.data(), bytes);
    }
  }

  std::string finish() {
    xml += "  </PolyData>\n";
    if (encoding_ == VtkEncoding::binary) {
      xml += "  <AppendedData encoding=\"raw\">\n   _";
      xml += appended_;
      xml += "\n  </AppendedData>\n";
    }
    xml += "</VTKFile>\n";
    return std::move(xml);
  }

 private:
  void append(const void* data, std::size_t size) {
    const std::size_t old = appended_.size();
    appended_.resize(old + size);
    if (size > 0) std::memcpy(appended_.data() + old, data, size);
  }

  VtkEncoding encoding_;
  std::string appended_;
};

std::vector<double> xyz(std::span<const Vec2> v) {
  std::vector<double> out;
  out.reserve(3 * v.size());
  for (const Vec2& p : v) out.insert(out.end(), {p.x(), p.y(), 0.0});
  return out;
}

template <class T>
void check_size(std::span<const T> values, std::size_t n, std::string_view what, std::string_view name) {
  if (!values.empty() && values.size() != n) {
    throw std::invalid_argument(
        fmt::format("VTK {}: \"{}\" has {} entries for {} cells", what, name, values.size(), n));
  }
}

/// Cell data: every non-empty array, scalar or 2-vector (written with z = 0).
struct CellArrays {
  Document& doc;
  std::size_t n;
  std::string_view what;

  void vec(std::string_view name, std::span<const Vec2> v) const {
    check_size(v, n, what, name);
    if (!v.empty()) doc.array(name, 3, xyz(v));
  }
  template <class T>
  void scalar(std::string_view name, std::span<const T> v) const {
    check_size(v, n, what, name);
    if (!v.empty()) doc.array(name, 1, std::vector<T>(v.begin(), v.end()));
  }
};

void begin(Document& doc, std::size_t points, std::size_t lines, std::size_t polys) {
  doc.xml = fmt::format(
      "<?xml version=\"1.0\"?>\n"
      "<VTKFile type=\"PolyData\" version=\"1.0\" byte_order=\"LittleEndian\" header_type=\"UInt64\">\n"
      "  <PolyData>\n"
      "    <Piece NumberOfPoints=\"{}\" NumberOfVerts=\"0\" NumberOfLines=\"{}\" NumberOfStrips=\"0\" "
      "NumberOfPolys=\"{}\">\n",
      points, lines, polys);
}

void cells(Document& doc, std::string_view tag, const std::vector<std::int64_t>& connectivity,
           const std::vector<std::int64_t>& offsets) {
  doc.xml += fmt::format("      <{}>\n", tag);
  doc.array("connectivity", 1, connectivity);
  doc.array("offsets", 1, offsets);
  doc.xml += fmt::format("      </{}>\n", tag);
}

std::string xml_escape(std::string_view s) {
  std::string out;
  for (char c : s) {
    switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      default:
        out += c;
    }
  }
  return out;
}

std::string xml_unescape(std::string s) {
  for (auto [from, to] : {std::pair{"&lt;", "<"}, {"&gt;", ">"}, {"&quot;", "\""}, {"&amp;", "&"}}) {
    for (std::size_t p = s.find(from); p != std::string::npos; p = s.find(from, p + 1)) {
      s.replace(p, std::strlen(from), to);
    }
  }
  return s;
}

}  // namespace

std::string vtp_particles(const ParticleFrame& f, VtkEncoding encoding) {
  if (f.offsets.empty() && !f.vertices.empty()) throw std::invalid_argument("VTK particles: vertices without offsets");
  const std::size_t n = f.offsets.empty() ? 0 : f.offsets.size() - 1;
  if (!f.offsets.empty() && (f.offsets.front() != 0 || f.offsets.back() != f.vertices.size())) {
    throw std::invalid_argument(
        fmt::format("VTK particles: offsets must run from 0 to the {} vertices", f.vertices.size()));
  }
  std::vector<std::int64_t> connectivity(f.vertices.size());
  std::vector<std::int64_t> ends(n);
  for (std::size_t i = 0; i < n; ++i) {
    if (f.offsets[i + 1] < f.offsets[i] + 3) {
      throw std::invalid_argument(fmt::format("VTK particles: polygon {} has fewer than 3 vertices", i));
    }
    ends[i] = f.offsets[i + 1];
  }
  for (std::size_t k = 0; k < connectivity.size(); ++k) connectivity[k] = static_cast<std::int64_t>(k);

  Document doc(encoding);
  begin(doc, f.vertices.size(), 0, n);
  doc.xml += "      <CellData>\n";
  const CellArrays cell{doc, n, "particles"};
  cell.vec("velocity", f.velocity);
  cell.scalar("angular_velocity", f.angular_velocity);
  cell.scalar("rotation", f.rotation);
  cell.scalar("accumulated_rotation", f.accumulated_rotation);
  cell.vec("force", f.force);
  cell.scalar("torque", f.torque);
  cell.scalar("kind", f.kind);
  cell.scalar("id", f.id);
  doc.xml += "      </CellData>\n      <Points>\n";
  doc.array("", 3, xyz(f.vertices));
  doc.xml += "      </Points>\n";
  cells(doc, "Polys", connectivity, ends);
  doc.xml += "    </Piece>\n";
  return doc.finish();
}

std::string vtp_contacts(const ContactFrame& f, VtkEncoding encoding) {
  const std::size_t n = f.from.size();
  if (f.to.size() != n) {
    throw std::invalid_argument(fmt::format("VTK contacts: {} line starts but {} ends", n, f.to.size()));
  }
  std::vector<Vec2> ends_xy(2 * n);
  std::vector<std::int64_t> connectivity(2 * n);
  std::vector<std::int64_t> offsets(n);
  for (std::size_t k = 0; k < n; ++k) {
    ends_xy[2 * k] = f.from[k];
    ends_xy[2 * k + 1] = f.to[k];
    connectivity[2 * k] = static_cast<std::int64_t>(2 * k);
    connectivity[2 * k + 1] = static_cast<std::int64_t>(2 * k + 1);
    offsets[k] = static_cast<std::int64_t>(2 * k + 2);
  }
  Document doc(encoding);
  begin(doc, 2 * n, n, 0);
  doc.xml += "      <CellData>\n";
  const CellArrays cell{doc, n, "contacts"};
  cell.vec("point", f.point);
  cell.vec("normal", f.normal);
  cell.scalar("normal_force", f.normal_force);
  cell.scalar("tangential_force", f.tangential_force);
  cell.scalar("deformation", f.deformation);
  cell.scalar("tangential_spring", f.tangential_spring);
  cell.scalar("normal_strain", f.normal_strain);
  cell.scalar("tangential_strain", f.tangential_strain);
  cell.scalar("sliding", f.sliding);
  cell.scalar("particle_i", f.particle_i);
  cell.scalar("particle_j", f.particle_j);
  doc.xml += "      </CellData>\n      <Points>\n";
  doc.array("", 3, xyz(ends_xy));
  doc.xml += "      </Points>\n";
  cells(doc, "Lines", connectivity, offsets);
  doc.xml += "    </Piece>\n";
  return doc.finish();
}

void write_particles(const std::filesystem::path& path, const ParticleFrame& frame, VtkEncoding encoding) {
  write_file_atomic(path, vtp_particles(frame, encoding));
}

void write_contacts(const std::filesystem::path& path, const ContactFrame& frame, VtkEncoding encoding) {
  write_file_atomic(path, vtp_contacts(frame, encoding));
}

PvdIndex::PvdIndex(std::filesystem::path path) : path_(std::move(path)) {}

PvdIndex PvdIndex::load(const std::filesystem::path& path) {
  PvdIndex index(path);
  std::istringstream text(read_file(path));
  static const std::regex dataset(R"re(^\s*<DataSet timestep="([^"]*)" group="" part="(\d+)" file="([^"]*)"/>\s*$)re");
  std::string line;
  bool header = false;
  for (std::uint32_t number = 1; std::getline(text, line); ++number) {
    std::smatch m;
    if (std::regex_match(line, m, dataset)) {
      char* end = nullptr;
      const std::string t = m[1].str();
      const double time = std::strtod(t.c_str(), &end);
      if (end != t.c_str() + t.size()) {
        throw IoError(fmt::format("{}:{}: timestep \"{}\" is not a number", path.string(), number, t));
      }
      index.entries_.push_back({time, std::stoi(m[2].str()), xml_unescape(m[3].str())});
    } else if (line.find("<VTKFile type=\"Collection\"") != std::string::npos) {
      header = true;
    } else if (line.find("DataSet") != std::string::npos) {
      throw IoError(fmt::format("{}:{}: unexpected DataSet line (not written by gouge)", path.string(), number));
    }
  }
  if (!header) throw IoError(fmt::format("{}: not a VTK collection (.pvd) file", path.string()));
  return index;
}

PvdIndex PvdIndex::restore(std::filesystem::path path, std::vector<PvdEntry> entries) {
  PvdIndex index(std::move(path));
  index.entries_ = std::move(entries);
  index.write();
  return index;
}

void PvdIndex::add(PvdEntry entry) {
  entries_.push_back(std::move(entry));
  write();
}

void PvdIndex::drop_after(double time) {
  std::erase_if(entries_, [time](const PvdEntry& e) { return e.time > time; });
  write();
}

std::string PvdIndex::text() const {
  std::string out =
      "<?xml version=\"1.0\"?>\n"
      "<VTKFile type=\"Collection\" version=\"0.1\" byte_order=\"LittleEndian\">\n"
      "  <Collection>\n";
  for (const PvdEntry& e : entries_) {
    out += fmt::format("    <DataSet timestep=\"{:.17g}\" group=\"\" part=\"{}\" file=\"{}\"/>\n", e.time, e.part,
                       xml_escape(e.file));
  }
  return out + "  </Collection>\n</VTKFile>\n";
}

void PvdIndex::write() const { write_file_atomic(path_, text()); }

}  // namespace gouge::io
