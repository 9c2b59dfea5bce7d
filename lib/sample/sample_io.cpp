// Sample measurement, validation and the text file format of docs/samples.md.
#include <gouge/io/files.hpp>

#include <gouge/geometry/overlap.hpp>
#include <gouge/sample/sample.hpp>

#include <fmt/format.h>

#include <algorithm>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <string_view>
#include <system_error>
#include <vector>

namespace gouge::sample {

const char* to_string(Kind kind) noexcept {
  switch (kind) {
    case Kind::bulk: return "bulk";
    case Kind::bottom_wall: return "bottom_wall";
    case Kind::top_wall: return "top_wall";
  }
  return "?";
}

double parse_orientation(std::string_view text) {
  if (text == "H" || text == "h") return 0.0;
  if (text == "V" || text == "v") return 90.0;
  double deg = 0;
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), deg);
  if (text.empty() || ec != std::errc() || end != text.data() + text.size() || !std::isfinite(deg)) {
    throw std::invalid_argument(fmt::format("orientation: expected H, V or an angle in degrees, got '{}'", text));
  }
  return deg;
}

SampleReport measure(const Sample& sample) {
  SampleReport r;
  const std::size_t n = sample.cells.size();
  double sum = 0, sum2 = 0, c2 = 0, s2 = 0;
  for (std::size_t k = 0; k < n; ++k) {
    const geometry::Polygon& p = sample.cells[k];
    const double lam = geometry::aspect_ratio(p), theta = geometry::orientation(p);
    sum += lam, sum2 += lam * lam;
    c2 += std::cos(2 * theta), s2 += std::sin(2 * theta);
    r.total_area += geometry::area(p);
    r.max_vertices = std::max(r.max_vertices, p.size());
    if (k < sample.kinds.size() && sample.kinds[k] != Kind::bulk) ++r.n_wall;
  }
  if (n > 0) {
    const double dn = static_cast<double>(n);
    r.mean_lambda = sum / dn;
    r.sd_lambda = n > 1 ? std::sqrt(std::max(0.0, (sum2 - dn * r.mean_lambda * r.mean_lambda) / (dn - 1))) : 0.0;
    r.nematic_order = std::hypot(c2, s2) / dn;
  }
  return r;
}

namespace {

struct Box {
  double x0, x1, y0, y1;
};
Box bounds(const geometry::Polygon& p) {
  Box b{HUGE_VAL, -HUGE_VAL, HUGE_VAL, -HUGE_VAL};
  for (const Vec2& v : p) b = {std::min(b.x0, v.x()), std::max(b.x1, v.x()), std::min(b.y0, v.y()), std::max(b.y1, v.y())};
  return b;
}

/// Index of the first particle that is not acceptable, with the reason; -1 when all are.
std::ptrdiff_t find_problem(const Sample& s, std::string& why) {
  const auto n = static_cast<std::ptrdiff_t>(s.cells.size());
  if (!(s.width > 0) || !std::isfinite(s.width) || !(s.height > 0) || !std::isfinite(s.height)) {
    why = fmt::format("box {} × {}: width and height must be positive and finite", s.width, s.height);
    return n;
  }
  if (s.kinds.size() != s.cells.size()) {
    why = fmt::format("{} kinds for {} cells", s.kinds.size(), s.cells.size());
    return n;
  }
  std::vector<Box> boxes(s.cells.size());
  double size = 0;
  for (std::ptrdiff_t i = 0; i < n; ++i) {
    const geometry::Polygon& p = s.cells[static_cast<std::size_t>(i)];
    if (std::string problem = geometry::convexity_problem(p); !problem.empty()) {
      why = fmt::format("particle {} {}", i, problem);
      return i;
    }
    const Box b = boxes[static_cast<std::size_t>(i)] = bounds(p);
    if (b.y0 < 0 || b.y1 > s.height) {
      why = fmt::format("particle {} reaches y = {} outside the box 0 ≤ y ≤ {}", i, b.y0 < 0 ? b.y0 : b.y1, s.height);
      return i;
    }
    if (b.x1 - b.x0 >= s.width) {
      why = fmt::format("particle {} is {} wide, not narrower than the period {}", i, b.x1 - b.x0, s.width);
      return i;
    }
    size = std::max({size, b.x1 - b.x0, b.y1 - b.y0});
  }
  if (n == 0) return -1;  // nothing to overlap (and size is 0)
  // Broad phase: bins at least as large as any particle, by bounding-box centre (wrapped in x).
  // The count is clamped before the conversion to int: the box over the largest particle need
  // not fit in an int (a height of 1e17 with unit particles).
  const auto bin_count = [&](double length) { return static_cast<int>(std::clamp(length / size, 1.0, double{1 << 12})); };
  const int nbx = bin_count(s.width);
  const int nby = bin_count(s.height);
  auto bin_x = [&](const Box& b) {
    const double cx = 0.5 * (b.x0 + b.x1);
    const double wrapped = cx - s.width * std::floor(cx / s.width);
    return std::min(static_cast<int>(wrapped / s.width * nbx), nbx - 1);
  };
  auto bin_y = [&](const Box& b) { return std::min(static_cast<int>(0.5 * (b.y0 + b.y1) / s.height * nby), nby - 1); };
  std::vector<std::vector<std::ptrdiff_t>> bins(static_cast<std::size_t>(nbx) * static_cast<std::size_t>(nby));
  for (std::ptrdiff_t i = 0; i < n; ++i) {
    const Box& b = boxes[static_cast<std::size_t>(i)];
    bins[static_cast<std::size_t>(bin_y(b) * nbx + bin_x(b))].push_back(i);
  }
  std::vector<std::ptrdiff_t> seen(s.cells.size(), -1);
  for (std::ptrdiff_t i = 0; i < n; ++i) {
    const Box& bi = boxes[static_cast<std::size_t>(i)];
    const geometry::Polygon& pi = s.cells[static_cast<std::size_t>(i)];
    const int bx = bin_x(bi), by = bin_y(bi);
    for (int dy = -1; dy <= 1; ++dy) {
      if (by + dy < 0 || by + dy >= nby) continue;
      for (int dx = -1; dx <= 1; ++dx) {
        const int cx = ((bx + dx) % nbx + nbx) % nbx;
        for (const std::ptrdiff_t j : bins[static_cast<std::size_t>((by + dy) * nbx + cx)]) {
          if (j <= i || seen[static_cast<std::size_t>(j)] == i) continue;
          seen[static_cast<std::size_t>(j)] = i;
          const Box& bj = boxes[static_cast<std::size_t>(j)];
          const geometry::Polygon& pj = s.cells[static_cast<std::size_t>(j)];
          const double tol = 1e-12 * std::min(geometry::area(pi), geometry::area(pj));
          for (int image = -1; image <= 1; ++image) {
            const double shift = image * s.width;
            if (bj.x0 + shift >= bi.x1 || bj.x1 + shift <= bi.x0 || bj.y0 >= bi.y1 || bj.y1 <= bi.y0) continue;
            geometry::Polygon moved = pj;
            for (Vec2& v : moved) v.x() += shift;
            if (const geometry::Overlap ov = geometry::overlap(pi, moved); !(ov.area <= tol)) {
              why = fmt::format("particle {} overlaps particle {} by an area of {:.3g}{}", j, i, ov.area,
                                image == 0 ? "" : " across the periodic boundary");
              return j;
            }
          }
        }
      }
    }
  }
  return -1;
}

std::string_view trim(std::string_view s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) s.remove_prefix(1);
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t' || s.back() == '\r')) s.remove_suffix(1);
  return s;
}

std::vector<std::string_view> split(std::string_view s) {
  std::vector<std::string_view> words;
  s = trim(s);
  while (!s.empty()) {
    const std::size_t end = std::min(s.find_first_of(" \t"), s.size());
    words.push_back(s.substr(0, end));
    s = trim(s.substr(end));
  }
  return words;
}

template <class T>
bool parse(std::string_view word, T& value) {
  const auto [end, ec] = std::from_chars(word.data(), word.data() + word.size(), value);
  if constexpr (std::is_floating_point_v<T>) {
    if (ec == std::errc() && !std::isfinite(value)) return false;
  }
  return ec == std::errc() && end == word.data() + word.size();
}

constexpr std::string_view format_tag = "gouge-sample-format";
constexpr int format_version = 1;

}  // namespace

std::string validation_problem(const Sample& sample) {
  std::string why;
  find_problem(sample, why);
  return why;
}

void write_sample(const Sample& s, const std::filesystem::path& path) {
  if (const std::string why = validation_problem(s); !why.empty()) {
    throw std::runtime_error(fmt::format("{}: refusing to write an invalid sample: {}", path.string(), why));
  }
  std::string text = fmt::format(
      "# gouge sample (docs/samples.md): periodic in x with period width, 0 <= y <= height;\n"
      "# one particle a line: kind n x1 y1 ... xn yn (counter-clockwise, metres)\n"
      "{} {}\nwidth {:.17g}\nheight {:.17g}\nparticles {}\n",
      format_tag, format_version, s.width, s.height, s.cells.size());
  for (std::size_t k = 0; k < s.cells.size(); ++k) {
    text += fmt::format("{} {}", to_string(s.kinds[k]), s.cells[k].size());
    for (const Vec2& v : s.cells[k]) text += fmt::format(" {:.17g} {:.17g}", v.x(), v.y());
    text += '\n';
  }
  io::write_file_atomic(path, text);
}

Sample read_sample(const std::filesystem::path& path) {
  const std::string name = path.string();
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error(fmt::format("{}: cannot open sample file: {}", name, std::strerror(errno)));
  std::ostringstream buffer;
  buffer << in.rdbuf();
  if (in.bad()) throw std::runtime_error(fmt::format("{}: read error", name));
  return parse_sample(buffer.str(), name);
}

Sample parse_sample(std::string_view text, std::string_view name) {
  Sample s;
  std::vector<int> line_of;  // line of each particle
  std::size_t expected = 0;
  int state = 0;  // 0 format line, 1 width, 2 height, 3 particles, 4 particle lines, 5 done
  int line_no = 0;
  auto fail = [&](const std::string& what) -> void {
    throw std::runtime_error(fmt::format("{}:{}: {}", name, line_no, what));
  };
  std::size_t pos = 0;
  while (pos < text.size()) {
    const std::size_t eol = std::min(text.find('\n', pos), text.size());
    const std::string_view line = trim(text.substr(pos, eol - pos));
    pos = eol + 1;
    ++line_no;
    if (line.empty() || line.front() == '#') continue;
    if (line.find('\0') != std::string_view::npos) fail("unexpected NUL byte");
    const std::vector<std::string_view> w = split(line);
    switch (state) {
      case 0: {
        int version = 0;
        if (w.size() != 2 || w[0] != format_tag || !parse(w[1], version)) {
          fail(fmt::format("expected '{} {}' as the first line, got '{}'", format_tag, format_version, line));
        }
        if (version != format_version) {
          fail(fmt::format("format version {} is not supported (this reader reads version {})", version, format_version));
        }
        break;
      }
      case 1:
      case 2: {
        const std::string_view key = state == 1 ? "width" : "height";
        double value = 0;
        if (w.size() != 2 || w[0] != key || !parse(w[1], value) || !(value > 0)) {
          fail(fmt::format("expected '{} <positive finite number in metres>', got '{}'", key, line));
        }
        (state == 1 ? s.width : s.height) = value;
        break;
      }
      case 3: {
        long long count = -1;
        if (w.size() != 2 || w[0] != "particles" || !parse(w[1], count) || count < 0 || count > (1LL << 26)) {
          fail(fmt::format("expected 'particles <count from 0 to 2^26>', got '{}'", line));
        }
        expected = static_cast<std::size_t>(count);
        // Reserve no more particles than the lines left in the file can hold: the count is only
        // the file's word (a 100-byte file saying 'particles 67108864' must not allocate 18 GB).
        const std::size_t lines_left =
            pos < text.size() ? static_cast<std::size_t>(std::count(text.begin() + static_cast<std::ptrdiff_t>(pos), text.end(), '\n')) + 1 : 0;
        const std::size_t room = std::min(expected, lines_left);
        s.cells.reserve(room), s.kinds.reserve(room), line_of.reserve(room);
        if (expected == 0) state = 4;
        break;
      }
      case 4: {
        const std::size_t index = s.cells.size();
        Kind kind = Kind::bulk;
        if (w[0] == "bulk") kind = Kind::bulk;
        else if (w[0] == "bottom_wall") kind = Kind::bottom_wall;
        else if (w[0] == "top_wall") kind = Kind::top_wall;
        else fail(fmt::format("particle {}: unknown kind '{}' (expected bulk, bottom_wall or top_wall)", index, w[0]));
        int count = 0;
        if (w.size() < 2 || !parse(w[1], count) || count < 3) {
          fail(fmt::format("particle {}: expected a vertex count of at least 3 after the kind", index));
        }
        if (count > geometry::default_capacity) {
          fail(fmt::format("particle {} has {} vertices, more than the capacity {}", index, count, geometry::default_capacity));
        }
        if (w.size() != 2 + 2 * static_cast<std::size_t>(count)) {
          fail(fmt::format("particle {}: expected {} coordinates for {} vertices, got {}", index, 2 * count, count, w.size() - 2));
        }
        geometry::Polygon p;
        for (int v = 0; v < count; ++v) {
          Vec2 xy;
          for (int d = 0; d < 2; ++d) {
            const std::string_view word = w[static_cast<std::size_t>(2 + 2 * v + d)];
            if (!parse(word, xy[d])) {
              fail(fmt::format("particle {}: vertex {} {} coordinate '{}' is not a finite number", index, v, d == 0 ? "x" : "y", word));
            }
          }
          p.push_back(xy);
        }
        s.cells.push_back(p), s.kinds.push_back(kind), line_of.push_back(line_no);
        break;
      }
      default: fail(fmt::format("expected the end of the file after {} particles, got '{}'", expected, line));
    }
    if (state == 4 && s.cells.size() == expected) state = 5;
    else if (state < 4) ++state;
  }
  if (state < 4) {
    static constexpr const char* what[] = {"the format line", "'width'", "'height'", "'particles'"};
    fail(fmt::format("file ended before {}", what[state]));
  }
  if (s.cells.size() != expected) fail(fmt::format("file ended after {} of {} particles", s.cells.size(), expected));
  std::string why;
  const std::ptrdiff_t bad = find_problem(s, why);
  if (bad >= 0) {
    line_no = static_cast<std::size_t>(bad) < line_of.size() ? line_of[static_cast<std::size_t>(bad)] : line_no;
    fail(why);
  }
  return s;
}

}  // namespace gouge::sample
