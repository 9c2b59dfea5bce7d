// Reading back the VTK XML PolyData files that vtk.cpp writes (ASCII or appended raw data).
#include <gouge/io/files.hpp>
#include <gouge/io/vtk.hpp>

#include <fmt/format.h>

#include <algorithm>
#include <bit>
#include <charconv>
#include <cmath>
#include <cstring>
#include <map>
#include <optional>
#include <regex>

namespace gouge::io {

namespace {

using Attributes = std::map<std::string, std::string, std::less<>>;

/// The attributes name="value" of one tag's text.
Attributes attributes(std::string_view tag) {
  static const std::regex attribute(R"re(([A-Za-z_][A-Za-z0-9_]*)="([^"]*)")re");
  Attributes out;
  const std::string text(tag);
  for (auto it = std::sregex_iterator(text.begin(), text.end(), attribute); it != std::sregex_iterator(); ++it) {
    out.emplace((*it)[1].str(), (*it)[2].str());
  }
  return out;
}

class Reader {
 public:
  Reader(std::string source, std::string text) : source_(std::move(source)), text_(std::move(text)) {}

  [[nodiscard]] IoError fail(std::string_view what) const { return IoError(fmt::format("{}: {}", source_, what)); }

  VtpData read() {
    VtpData out;
    out.source = source_;
    const std::size_t appended = text_.find("<AppendedData");
    const std::string_view xml = std::string_view(text_).substr(0, appended);
    if (appended != std::string::npos) {
      const std::size_t end = text_.find('>', appended);
      if (end == std::string::npos) throw fail("truncated <AppendedData> tag");
      const Attributes a = attributes(std::string_view(text_).substr(appended, end - appended));
      if (value(a, "encoding") != "raw")
        throw fail(fmt::format("appended data in encoding \"{}\" (only \"raw\", as gouge writes it, is read)",
                               value(a, "encoding")));
      const std::size_t underscore = text_.find('_', end);
      if (underscore == std::string::npos) throw fail("no '_' marking the start of the appended data");
      data_ = underscore + 1;
    }
    header(xml);
    walk(xml, out);
    check(out);
    return out;
  }

 private:
  static std::string value(const Attributes& a, std::string_view key) {
    const auto it = a.find(key);
    return it == a.end() ? std::string() : it->second;
  }

  std::size_t count(const Attributes& a, std::string_view key) const {
    const std::string v = value(a, key);
    std::size_t n = 0;
    const auto [end, ec] = std::from_chars(v.data(), v.data() + v.size(), n);
    if (v.empty() || ec != std::errc() || end != v.data() + v.size())
      throw fail(fmt::format("attribute {}=\"{}\" is not a count", key, v));
    return n;
  }

  /// Checks <VTKFile> and reads the counts of <Piece>.
  void header(std::string_view xml) {
    const std::size_t file = xml.find("<VTKFile");
    if (file == std::string_view::npos) throw fail("not a VTK XML file (no <VTKFile> tag)");
    const Attributes f = attributes(xml.substr(file, xml.find('>', file) - file));
    if (value(f, "type") != "PolyData") throw fail(fmt::format("a VTK file of type \"{}\", not PolyData", value(f, "type")));
    if (f.contains("compressor")) throw fail("compressed VTK data is not read (gouge writes it uncompressed)");
    if (value(f, "byte_order") == "BigEndian") throw fail("big-endian VTK data is not read");
    const std::string h = value(f, "header_type");
    if (h.empty() || h == "UInt32") {
      header_bytes_ = 4;
    } else if (h == "UInt64") {
      header_bytes_ = 8;
    } else {
      throw fail(fmt::format("header_type \"{}\" (expected UInt32 or UInt64)", h));
    }
    const std::size_t piece = xml.find("<Piece");
    if (piece == std::string_view::npos) throw fail("no <Piece> in the PolyData");
    if (xml.find("<Piece", piece + 1) != std::string_view::npos) throw fail("more than one <Piece> (not read)");
    const Attributes p = attributes(xml.substr(piece, xml.find('>', piece) - piece));
    points_ = count(p, "NumberOfPoints");
    polys_ = count(p, "NumberOfPolys");
    lines_ = count(p, "NumberOfLines");
    if (count(p, "NumberOfVerts") != 0 || count(p, "NumberOfStrips") != 0)
      throw fail("vertex or strip cells are not read (gouge writes polygons and lines only)");
  }

  /// Walks the tags in order, reading each <DataArray> into the section it belongs to.
  void walk(std::string_view xml, VtpData& out) {
    enum class Section { none, points, cell_data, point_data, polys, lines };
    Section section = Section::none;
    std::vector<double> poly_conn, poly_off, line_conn, line_off, points;
    bool have_points = false;
    for (std::size_t at = xml.find('<'); at != std::string_view::npos; at = xml.find('<', at + 1)) {
      const std::size_t end = xml.find('>', at);
      if (end == std::string_view::npos) throw fail("truncated XML tag");
      const std::string_view tag = xml.substr(at + 1, end - at - 1);
      const std::string_view name = tag.substr(0, tag.find_first_of(" \t\r\n/"));
      if (name == "Points") section = Section::points;
      else if (name == "CellData") section = Section::cell_data;
      else if (name == "PointData") section = Section::point_data;
      else if (name == "Polys") section = Section::polys;
      else if (name == "Lines") section = Section::lines;
      else if (name == "Verts" || name == "Strips") section = Section::none;
      else if (!name.empty() && name.front() == '/' && name != "/DataArray") section = Section::none;
      if (name != "DataArray") continue;
      const Attributes a = attributes(tag);
      VtpArray array;
      array.name = value(a, "Name");
      const std::string components = value(a, "NumberOfComponents");
      array.components = components.empty() ? 1 : static_cast<int>(count(a, "NumberOfComponents"));
      if (array.components < 1) throw fail(fmt::format("array \"{}\" has {} components", array.name, array.components));
      const bool self_closing = !tag.empty() && tag.back() == '/';
      array.values = values(a, array.name, self_closing ? std::string_view() : body(xml, end + 1, array.name));
      if (array.values.size() % static_cast<std::size_t>(array.components) != 0)
        throw fail(fmt::format("array \"{}\" holds {} values, not a multiple of its {} components", array.name,
                               array.values.size(), array.components));
      switch (section) {
        case Section::points:
          if (array.components != 3) throw fail(fmt::format("the points have {} components, expected 3", array.components));
          points = std::move(array.values);
          have_points = true;
          break;
        case Section::cell_data:
          out.cell_data.push_back(std::move(array));
          break;
        case Section::polys:
        case Section::lines: {
          auto& conn = section == Section::polys ? poly_conn : line_conn;
          auto& off = section == Section::polys ? poly_off : line_off;
          if (array.name == "connectivity") conn = std::move(array.values);
          else if (array.name == "offsets") off = std::move(array.values);
          break;
        }
        default:
          break;
      }
    }
    if (!have_points && points_ > 0) throw fail("no <Points> array");
    if (points.size() != 3 * points_)
      throw fail(fmt::format("{} point coordinates for NumberOfPoints=\"{}\"", points.size(), points_));
    out.points.reserve(points_);
    for (std::size_t k = 0; k < points_; ++k) out.points.emplace_back(points[3 * k], points[3 * k + 1]);
    cells("polygon", poly_conn, poly_off, polys_, out.poly_connectivity, out.poly_offsets);
    cells("line", line_conn, line_off, lines_, out.line_connectivity, out.line_offsets);
  }

  /// The text between a <DataArray ...> tag (ending before `from`) and its </DataArray>.
  std::string_view body(std::string_view xml, std::size_t from, std::string_view name) const {
    const std::size_t close = xml.find("</DataArray>", from);
    if (close == std::string_view::npos) throw fail(fmt::format("array \"{}\" has no </DataArray>", name));
    return xml.substr(from, close - from);
  }

  std::vector<double> values(const Attributes& a, std::string_view name, std::string_view body) const {
    const std::string format = value(a, "format"), type = value(a, "type");
    if (format == "ascii") return ascii(body, name);
    if (format == "appended") {
      if (data_ == std::string::npos) throw fail(fmt::format("array \"{}\" is appended but the file has no appended data", name));
      const std::string o = value(a, "offset");
      std::size_t offset = 0;
      const auto [end, ec] = std::from_chars(o.data(), o.data() + o.size(), offset);
      if (o.empty() || ec != std::errc() || end != o.data() + o.size())
        throw fail(fmt::format("array \"{}\": offset \"{}\" is not a count", name, o));
      return appended(type, data_ + offset, name);
    }
    throw fail(fmt::format("array \"{}\" in format \"{}\" (only ascii and appended raw data are read)", name, format));
  }

  std::vector<double> ascii(std::string_view body, std::string_view name) const {
    std::vector<double> out;
    const char* p = body.data();
    const char* const end = body.data() + body.size();
    while (true) {
      while (p < end && (*p == ' ' || *p == '\n' || *p == '\t' || *p == '\r')) ++p;
      if (p == end) break;
      double v = 0;
      const auto [next, ec] = std::from_chars(p, end, v);
      if (ec != std::errc() || (next < end && *next != ' ' && *next != '\n' && *next != '\t' && *next != '\r'))
        throw fail(fmt::format("array \"{}\": \"{}\" is not a number", name,
                               std::string_view(p, static_cast<std::size_t>(std::min<std::ptrdiff_t>(end - p, 20)))));
      out.push_back(v);
      p = next;
    }
    return out;
  }

  /// An unsigned little-endian integer of `bytes` bytes at `at`.
  std::uint64_t little_endian(std::size_t at, std::size_t bytes) const {
    std::uint64_t v = 0;
    for (std::size_t b = 0; b < bytes; ++b)
      v |= static_cast<std::uint64_t>(static_cast<unsigned char>(text_[at + b])) << (8 * b);
    return v;
  }

  template <class T>
  std::vector<double> decode(std::size_t at, std::size_t n) const {
    std::vector<double> out(n);
    for (std::size_t k = 0; k < n; ++k) {
      const std::uint64_t raw = little_endian(at + k * sizeof(T), sizeof(T));
      if constexpr (std::is_same_v<T, double>) {
        out[k] = std::bit_cast<double>(raw);
      } else if constexpr (std::is_same_v<T, float>) {
        out[k] = static_cast<double>(std::bit_cast<float>(static_cast<std::uint32_t>(raw)));
      } else {
        using U = std::make_unsigned_t<T>;
        out[k] = static_cast<double>(std::bit_cast<T>(static_cast<U>(raw)));
      }
    }
    return out;
  }

  std::vector<double> appended(const std::string& type, std::size_t at, std::string_view name) const {
    if (at > text_.size() || text_.size() - at < header_bytes_)
      throw fail(fmt::format("array \"{}\": the appended data is truncated (no size header)", name));
    const std::uint64_t bytes = little_endian(at, header_bytes_);
    const std::size_t start = at + header_bytes_;
    if (bytes > text_.size() - start)
      throw fail(fmt::format("array \"{}\": the appended data is truncated ({} bytes announced, {} left)", name, bytes,
                             text_.size() - start));
    const auto take = [&]<class T>(T) {
      if (bytes % sizeof(T) != 0)
        throw fail(fmt::format("array \"{}\": {} bytes is not a whole number of {} values", name, bytes, type));
      return decode<T>(start, bytes / sizeof(T));
    };
    if (type == "Float64") return take(double{});
    if (type == "Float32") return take(float{});
    if (type == "Int64") return take(std::int64_t{});
    if (type == "UInt64") return take(std::uint64_t{});
    if (type == "Int32") return take(std::int32_t{});
    if (type == "UInt32") return take(std::uint32_t{});
    if (type == "Int16") return take(std::int16_t{});
    if (type == "UInt16") return take(std::uint16_t{});
    if (type == "Int8") return take(std::int8_t{});
    if (type == "UInt8") return take(std::uint8_t{});
    throw fail(fmt::format("array \"{}\" of type \"{}\" is not read", name, type));
  }

  /// Checks and converts one cell block (offsets end each cell; indices refer to points).
  void cells(std::string_view what, const std::vector<double>& conn, const std::vector<double>& off, std::size_t n,
             std::vector<std::size_t>& connectivity, std::vector<std::size_t>& offsets) const {
    if (off.size() != n)
      throw fail(fmt::format("{} {} offsets for {} {} cells", off.size(), what, n, what));
    double previous = 0;
    for (double o : off) {
      if (!(o >= previous) || o != std::floor(o))
        throw fail(fmt::format("the {} offsets do not increase (found {} after {})", what, o, previous));
      previous = o;
      offsets.push_back(static_cast<std::size_t>(o));
    }
    if (previous != static_cast<double>(conn.size()))
      throw fail(fmt::format("the {} offsets end at {} but the connectivity has {} entries", what, previous, conn.size()));
    for (double c : conn) {
      if (!(c >= 0) || c >= static_cast<double>(points_) || c != std::floor(c))
        throw fail(fmt::format("{} connectivity refers to point {} of {}", what, c, points_));
      connectivity.push_back(static_cast<std::size_t>(c));
    }
  }

  void check(const VtpData& out) const {
    for (const VtpArray& a : out.cell_data) {
      if (a.values.size() != out.cells() * static_cast<std::size_t>(a.components))
        throw fail(fmt::format("cell array \"{}\" has {} tuples for {} cells", a.name,
                               a.values.size() / static_cast<std::size_t>(a.components), out.cells()));
    }
  }

  std::string source_;
  std::string text_;
  std::size_t data_ = std::string::npos;  ///< first byte of the appended data
  std::size_t header_bytes_ = 8;
  std::size_t points_ = 0, polys_ = 0, lines_ = 0;
};

}  // namespace

const VtpArray* VtpData::find(std::string_view name) const noexcept {
  const auto it = std::find_if(cell_data.begin(), cell_data.end(), [&](const VtpArray& a) { return a.name == name; });
  return it == cell_data.end() ? nullptr : &*it;
}

const VtpArray& VtpData::cell_array(std::string_view name, int components) const {
  const VtpArray* a = find(name);
  if (a == nullptr) {
    std::string names;
    for (const VtpArray& c : cell_data) names += (names.empty() ? "" : ", ") + c.name;
    throw IoError(fmt::format("{}: no cell array \"{}\" (it has: {})", source, name, names.empty() ? "none" : names));
  }
  if (a->components != components)
    throw IoError(fmt::format("{}: cell array \"{}\" has {} components, expected {}", source, name, a->components,
                              components));
  return *a;
}

std::vector<Vec2> VtpData::polygon(std::size_t k) const {
  const std::size_t begin = k == 0 ? 0 : poly_offsets.at(k - 1), end = poly_offsets.at(k);
  std::vector<Vec2> out;
  out.reserve(end - begin);
  for (std::size_t v = begin; v < end; ++v) out.push_back(points[poly_connectivity[v]]);
  return out;
}

VtpData read_vtp(const std::filesystem::path& path) { return Reader(path.string(), read_file(path)).read(); }

}  // namespace gouge::io
