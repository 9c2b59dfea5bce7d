// geometry_demo: computes overlap() for two convex polygons and draws the result.
//
//   geometry_demo [--a "x,y x,y ..."] [--b "x,y x,y ..."] [--out DIR]
//
// Writes DIR/geometry_overlap.svg (both polygons, the overlap region, the crossing points P_in and
// P_out, the contact line S, the normal n at the centroid) and DIR/geometry_overlap.json (the same
// data, for examples/geometry_demo/plot.py, which renders the PNG). Without --a/--b it uses a
// pentagon pressed into a hexagon. Files are written to a temporary name and renamed.
#include <gouge/geometry/overlap.hpp>
#include <gouge/geometry/polygon.hpp>

#include <fmt/format.h>
#include <fmt/os.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace {

using gouge::Vec2;
using gouge::geometry::Overlap;
using gouge::geometry::OverlapFlag;
using gouge::geometry::Polygon;
namespace geo = gouge::geometry;

// "x,y x,y ..." -> polygon; throws std::invalid_argument naming the option and what is wrong.
Polygon parse_polygon(const std::string& option, const std::string& text) {
  std::istringstream in(text);
  std::string item;
  std::vector<Vec2> v;
  while (in >> item) {
    const auto comma = item.find(',');
    std::size_t used_x = 0, used_y = 0;
    try {
      if (comma == std::string::npos) throw std::invalid_argument("no comma");
      const double x = std::stod(item.substr(0, comma), &used_x), y = std::stod(item.substr(comma + 1), &used_y);
      if (used_x != comma || used_y != item.size() - comma - 1) throw std::invalid_argument("trailing characters");
      v.emplace_back(x, y);
    } catch (const std::exception&) {
      throw std::invalid_argument(fmt::format("{}: vertex '{}' is not of the form x,y", option, item));
    }
  }
  if (v.size() > static_cast<std::size_t>(geo::default_capacity)) {
    throw std::invalid_argument(fmt::format("{}: {} vertices, at most {} expected", option, v.size(), geo::default_capacity));
  }
  if (const std::string problem = geo::convexity_problem(v); !problem.empty()) {
    throw std::invalid_argument(fmt::format("{}: the polygon {}", option, problem));
  }
  return Polygon(v);
}

Polygon regular(int n, double r, const Vec2& c, double phase) {
  Polygon p;
  for (int k = 0; k < n; ++k) {
    const double t = phase + 2 * M_PI * k / n;
    p.push_back(c + r * Vec2(std::cos(t), std::sin(t)));
  }
  return p;
}

// Writes text to path through a temporary file in the same folder (no half-written output).
void write_file(const std::filesystem::path& path, const std::string& text) {
  const std::filesystem::path tmp = path.string() + ".tmp";
  {
    std::ofstream out(tmp, std::ios::binary);
    out << text;
    if (!out.flush()) throw std::runtime_error(fmt::format("{}: cannot write", tmp.string()));
  }
  std::filesystem::rename(tmp, path);
}

std::string json_points(std::span<const Vec2> p) {
  std::string s = "[";
  for (std::size_t k = 0; k < p.size(); ++k) s += fmt::format("{}[{:.17g}, {:.17g}]", k ? ", " : "", p[k].x(), p[k].y());
  return s + "]";
}

std::string flag_names(const Overlap& o) {
  static constexpr std::pair<OverlapFlag, const char*> names[] = {
      {OverlapFlag::touching, "touching"},   {OverlapFlag::collinear, "collinear"},
      {OverlapFlag::multiple_crossings, "multiple_crossings"}, {OverlapFlag::vanishing_line, "vanishing_line"},
      {OverlapFlag::a_in_b, "a_in_b"},       {OverlapFlag::b_in_a, "b_in_a"},
      {OverlapFlag::sliver, "sliver"},       {OverlapFlag::bad_input, "bad_input"}};
  std::string s = "[";
  for (const auto& [f, name] : names) {
    if (o.has(f)) s += fmt::format("{}\"{}\"", s.size() > 1 ? ", " : "", name);
  }
  return s + "]";
}

std::string to_json(const Polygon& a, const Polygon& b, const geo::OverlapRegion& region, const Overlap& o) {
  std::string crossings = "[";
  for (int k = 0; k < o.n_crossings; ++k) {
    const geo::Crossing& c = o.crossings[static_cast<std::size_t>(k)];
    crossings += fmt::format("{}{{\"point\": [{:.17g}, {:.17g}], \"exit\": {}}}", k ? ", " : "", c.point.x(), c.point.y(), c.exit);
  }
  crossings += "]";
  return fmt::format(
      "{{\n  \"a\": {},\n  \"b\": {},\n  \"region\": {},\n  \"area\": {:.17g},\n  \"centroid\": [{:.17g}, {:.17g}],\n"
      "  \"line\": [{:.17g}, {:.17g}],\n  \"length\": {:.17g},\n  \"normal\": [{:.17g}, {:.17g}],\n  \"depth\": {:.17g},\n"
      "  \"crossings\": {},\n  \"flags\": {}\n}}\n",
      json_points(a), json_points(b), json_points(region.vertices()), o.area, o.centroid.x(), o.centroid.y(), o.line.x(),
      o.line.y(), o.length, o.normal.x(), o.normal.y(), o.depth(), crossings, flag_names(o));
}

std::string to_svg(const Polygon& a, const Polygon& b, const geo::OverlapRegion& region, const Overlap& o) {
  Vec2 lo = a[0], hi = a[0];
  for (const Polygon* p : {&a, &b}) {
    for (const Vec2& v : *p) {
      lo = lo.cwiseMin(v);
      hi = hi.cwiseMax(v);
    }
  }
  const double pad = 0.08 * (hi - lo).maxCoeff(), scale = 600 / ((hi - lo).maxCoeff() + 2 * pad);
  const auto X = [&](const Vec2& v) { return (v.x() - lo.x() + pad) * scale; };
  const auto Y = [&](const Vec2& v) { return (hi.y() - v.y() + pad) * scale; };
  const auto path = [&](std::span<const Vec2> p) {
    std::string s;
    for (std::size_t k = 0; k < p.size(); ++k) s += fmt::format("{}{:.2f},{:.2f}", k ? " " : "", X(p[k]), Y(p[k]));
    return s;
  };
  const double w = (hi.x() - lo.x() + 2 * pad) * scale, h = (hi.y() - lo.y() + 2 * pad) * scale;
  std::string s = fmt::format(
      "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"{:.0f}\" height=\"{:.0f}\" viewBox=\"0 0 {:.0f} {:.0f}\" "
      "font-family=\"sans-serif\" font-size=\"14\">\n"
      "<defs><marker id=\"arrow\" viewBox=\"0 0 10 10\" refX=\"9\" refY=\"5\" markerWidth=\"7\" markerHeight=\"7\" "
      "orient=\"auto-start-reverse\"><path d=\"M 0 0 L 10 5 L 0 10 z\"/></marker></defs>\n"
      "<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n"
      "<polygon points=\"{}\" fill=\"#4c72b0\" fill-opacity=\"0.25\" stroke=\"#4c72b0\" stroke-width=\"2\"/>\n"
      "<polygon points=\"{}\" fill=\"#dd8452\" fill-opacity=\"0.25\" stroke=\"#dd8452\" stroke-width=\"2\"/>\n",
      w, h + 60, w, h + 60, path(a), path(b));
  if (!region.empty()) {
    s += fmt::format("<polygon points=\"{}\" fill=\"#c44e52\" fill-opacity=\"0.55\" stroke=\"#c44e52\"/>\n", path(region.vertices()));
  }
  for (int k = 0; k < o.n_crossings; ++k) {
    const geo::Crossing& c = o.crossings[static_cast<std::size_t>(k)];
    s += fmt::format("<circle cx=\"{:.2f}\" cy=\"{:.2f}\" r=\"5\" fill=\"black\"/><text x=\"{:.2f}\" y=\"{:.2f}\">{}</text>\n",
                     X(c.point), Y(c.point), X(c.point) + 8, Y(c.point) - 8, c.exit ? "P_out" : "P_in");
  }
  if (o.n_crossings == 2) {  // the contact line S from P_in to P_out
    const Vec2 p_in = o.crossings[0].exit ? o.crossings[1].point : o.crossings[0].point;
    s += fmt::format("<line x1=\"{:.2f}\" y1=\"{:.2f}\" x2=\"{:.2f}\" y2=\"{:.2f}\" stroke=\"black\" stroke-width=\"2\" "
                     "marker-end=\"url(#arrow)\"/>\n",
                     X(p_in), Y(p_in), X(p_in + o.line), Y(p_in + o.line));
  }
  if (!o.empty()) {
    const Vec2 tip = o.centroid + 0.5 * o.length * o.normal;
    s += fmt::format("<line x1=\"{:.2f}\" y1=\"{:.2f}\" x2=\"{:.2f}\" y2=\"{:.2f}\" stroke=\"#55a868\" stroke-width=\"3\" "
                     "marker-end=\"url(#arrow)\"/>\n<circle cx=\"{:.2f}\" cy=\"{:.2f}\" r=\"4\" fill=\"#55a868\"/>\n"
                     "<text x=\"{:.2f}\" y=\"{:.2f}\" fill=\"#55a868\">n</text>\n",
                     X(o.centroid), Y(o.centroid), X(tip), Y(tip), X(o.centroid), Y(o.centroid), X(tip) + 6, Y(tip));
  }
  s += fmt::format("<text x=\"10\" y=\"{:.0f}\">a (blue) ∩ b (orange): area {:.4g}, |S| {:.4g}, δ = area/|S| {:.4g}, "
                   "n = ({:.3f}, {:.3f}), flags {}</text>\n</svg>\n",
                   h + 35, o.area, o.length, o.depth(), o.normal.x(), o.normal.y(), flag_names(o));
  return s;
}

}  // namespace

int main(int argc, char** argv) {
  try {
    Polygon a = regular(6, 1.0, Vec2(0, 0), 0.1), b = regular(5, 0.8, Vec2(1.35, 0.5), 0.75);
    std::filesystem::path out = "out/demo";
    for (int k = 1; k < argc; ++k) {
      const std::string arg = argv[k];
      if ((arg == "--a" || arg == "--b" || arg == "--out") && k + 1 < argc) {
        const std::string value = argv[++k];
        if (arg == "--a") a = parse_polygon(arg, value);
        if (arg == "--b") b = parse_polygon(arg, value);
        if (arg == "--out") out = value;
      } else if (arg == "--help" || arg == "-h") {
        std::puts("usage: geometry_demo [--a \"x,y x,y ...\"] [--b \"x,y x,y ...\"] [--out DIR]");
        return 0;
      } else {
        throw std::invalid_argument(fmt::format("unknown or incomplete option '{}' (see --help)", arg));
      }
    }
    geo::OverlapRegion region;
    const Overlap o = geo::overlap(a, b, region);
    std::filesystem::create_directories(out);
    write_file(out / "geometry_overlap.svg", to_svg(a, b, region, o));
    write_file(out / "geometry_overlap.json", to_json(a, b, region, o));
    fmt::print("area {:.6g}  |S| {:.6g}  delta {:.6g}  normal ({:.4f}, {:.4f})  crossings {}  flags {}\n", o.area, o.length,
               o.depth(), o.normal.x(), o.normal.y(), o.n_crossings, flag_names(o));
    fmt::print("wrote {} and {}\n", (out / "geometry_overlap.svg").string(), (out / "geometry_overlap.json").string());
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "geometry_demo: %s\n", e.what());
    return 2;
  }
}
