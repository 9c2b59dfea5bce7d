// SVG drawing of a sample.
#include <gouge/io/files.hpp>

#include <gouge/sample/svg.hpp>

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

namespace gouge::sample {

std::string to_svg(const Sample& s, double ppm) {
  double x0 = 0, x1 = s.width;
  for (const auto& p : s.cells) {
    for (const Vec2& v : p) x0 = std::min(x0, v.x()), x1 = std::max(x1, v.x());
  }
  const double margin = 0.02 * std::max(s.width, s.height);
  x0 -= margin, x1 += margin;
  const double y0 = -margin, y1 = s.height + margin;
  std::string out = fmt::format(
      "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
      "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"{:.1f}\" height=\"{:.1f}\" viewBox=\"{:.6g} {:.6g} {:.6g} {:.6g}\">\n"
      "<g transform=\"scale(1,-1)\" stroke=\"#222\" stroke-width=\"{:.4g}\" stroke-linejoin=\"round\">\n"
      "<rect x=\"0\" y=\"0\" width=\"{:.17g}\" height=\"{:.17g}\" fill=\"none\" stroke=\"#c00\" stroke-dasharray=\"{:.4g}\"/>\n",
      (x1 - x0) * ppm, (y1 - y0) * ppm, x0, -y1, x1 - x0, y1 - y0, 0.6 / ppm, s.width, s.height, 4 / ppm);
  for (std::size_t k = 0; k < s.cells.size(); ++k) {
    const Kind kind = k < s.kinds.size() ? s.kinds[k] : Kind::bulk;
    const char* fill = kind == Kind::bulk ? "#d9d9d9" : kind == Kind::bottom_wall ? "#4a7fc1" : "#d9822b";
    out += fmt::format("<polygon class=\"{}\" fill=\"{}\" points=\"", to_string(kind), fill);
    for (const Vec2& v : s.cells[k]) out += fmt::format("{:.9g},{:.9g} ", v.x(), v.y());
    out += "\"/>\n";
  }
  out += "</g>\n</svg>\n";
  return out;
}

void write_svg(const Sample& s, const std::filesystem::path& path, double ppm) {
  io::write_file_atomic(path, to_svg(s, ppm));
}

}  // namespace gouge::sample
