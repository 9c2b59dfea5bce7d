#include <gouge/experiment/run_reader.hpp>
#include <gouge/io/files.hpp>
#include <gouge/io/vtk.hpp>

#include <fmt/format.h>
#include <toml++/toml.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <regex>
#include <system_error>

namespace gouge::experiment {

namespace {

using stats::InputError;
constexpr double nan = std::numeric_limits<double>::quiet_NaN();

const toml::node& key(const toml::table& root, const std::string& source, std::string_view table, std::string_view name) {
  const toml::node* node = root.at_path(fmt::format("{}.{}", table, name)).node();
  if (node == nullptr) throw InputError(fmt::format("{}: no key {}.{}", source, table, name));
  return *node;
}

double number(const toml::table& root, const std::string& source, std::string_view table, std::string_view name) {
  const toml::node& node = key(root, source, table, name);
  if (const auto d = node.value_exact<double>()) return *d;
  if (const auto i = node.value_exact<std::int64_t>()) return static_cast<double>(*i);
  throw InputError(fmt::format("{}: key {}.{} is not a number", source, table, name));
}

std::int64_t integer(const toml::table& root, const std::string& source, std::string_view table, std::string_view name) {
  if (const auto i = key(root, source, table, name).value_exact<std::int64_t>()) return *i;
  throw InputError(fmt::format("{}: key {}.{} is not an integer", source, table, name));
}

RunInfo read_info(const std::filesystem::path& path) {
  const std::string source = path.string();
  std::string text;
  try {
    text = io::read_file(path);
  } catch (const io::IoError& e) {
    throw InputError(e.what());
  }
  toml::table root;
  try {
    root = toml::parse(text, source);
  } catch (const toml::parse_error& e) {
    throw InputError(fmt::format("{}:{}: TOML syntax: {}", source, e.source().begin.line, e.description()));
  }
  RunInfo info;
  info.nx = integer(root, source, "sample", "nx");
  info.ny = integer(root, source, "sample", "ny");
  info.spacing = number(root, source, "sample", "spacing");
  info.lambda = number(root, source, "sample", "lambda");
  const toml::node& orientation = key(root, source, "sample", "orientation");
  if (const auto s = orientation.value_exact<std::string>()) {
    info.orientation = *s;
  } else if (orientation.is_number()) {
    info.orientation = fmt::format("{:g}", orientation.value<double>().value_or(0.0));
  } else {
    throw InputError(fmt::format("{}: key sample.orientation is neither a name nor an angle", source));
  }
  info.seed = integer(root, source, "sample", "seed");
  info.friction = number(root, source, "material", "friction");
  info.shear_rate = number(root, source, "run", "shear_rate");
  info.dt = number(root, source, "run", "dt");
  info.threshold_factor = root.at_path("events.threshold_factor").node() != nullptr
                              ? number(root, source, "events", "threshold_factor")
                              : nan;
  return info;
}

/// The parts of a label: size, shape (λ with orientation), friction, seed.
std::vector<std::string> label_parts(const RunInfo& r) {
  std::string shape = fmt::format("λ = {:g}", r.lambda);
  if (r.lambda != 1.0) {
    shape += r.orientation == "H" || r.orientation == "V" ? " " + r.orientation : fmt::format(" at {}°", r.orientation);
  }
  return {fmt::format("{}×{}", r.nx, r.ny), shape, fmt::format("μ = {:g}", r.friction), fmt::format("seed {}", r.seed)};
}

std::string join(const std::vector<std::string>& parts) {
  std::string out;
  for (const auto& p : parts) out += (out.empty() ? "" : ", ") + p;
  return out;
}

}  // namespace

std::string RunInfo::label() const { return join(label_parts(*this)); }

std::vector<std::string> distinguishing_labels(std::span<const RunInfo> runs) {
  std::vector<std::vector<std::string>> parts;
  for (const RunInfo& r : runs) parts.push_back(label_parts(r));
  std::vector<bool> keep(4, false);
  for (std::size_t p = 0; p < 4; ++p)
    for (const auto& q : parts) keep[p] = keep[p] || q[p] != parts.front()[p];
  if (std::none_of(keep.begin(), keep.end(), [](bool k) { return k; })) keep = {false, true, true, false};
  std::vector<std::string> labels;
  for (const auto& q : parts) {
    std::vector<std::string> kept;
    for (std::size_t p = 0; p < 4; ++p)
      if (keep[p]) kept.push_back(q[p]);
    labels.push_back(join(kept));
  }
  // Identical configurations (the same run given twice, or runs that differ only in other keys).
  const std::vector<std::string> plain = labels;
  std::map<std::string, int> seen;
  for (std::size_t i = 0; i < labels.size(); ++i)
    if (std::count(plain.begin(), plain.end(), plain[i]) > 1) labels[i] += fmt::format(" (run {})", ++seen[plain[i]]);
  return labels;
}

RunReader::RunReader(const std::filesystem::path& dir) : paths_(dir) {
  std::error_code ec;
  if (!std::filesystem::is_directory(dir, ec))
    throw InputError(fmt::format("{}: not a run directory (no such directory)", dir.string()));
}

const stats::Table& RunReader::timeseries() const {
  if (!timeseries_) timeseries_ = std::make_shared<const stats::Table>(stats::read_table(paths_.timeseries));
  return *timeseries_;
}

const stats::Table& RunReader::events() const {
  if (!events_) events_ = std::make_shared<const stats::Table>(stats::read_table(paths_.events, {.allow_empty = true}));
  return *events_;
}

const RunInfo& RunReader::info() const {
  if (!info_) info_ = std::make_shared<const RunInfo>(read_info(paths_.config));
  return *info_;
}

std::vector<EventSnapshot> RunReader::event_snapshots() const {
  std::vector<EventSnapshot> out;
  std::error_code ec;
  if (!std::filesystem::is_directory(paths_.snapshots, ec)) return out;
  static const std::regex name(R"(before_event_(\d+)_particles\.vtp)");
  for (const auto& entry : std::filesystem::directory_iterator(paths_.snapshots, ec)) {
    std::smatch m;
    const std::string file = entry.path().filename().string();
    if (!std::regex_match(file, m, name)) continue;
    EventSnapshot s;
    s.event = std::stoull(m[1].str());
    s.time = nan;
    s.particles = entry.path();
    s.contacts = paths_.snapshots / fmt::format("before_event_{}_contacts.vtp", m[1].str());
    if (std::filesystem::is_regular_file(s.contacts, ec)) out.push_back(s);
  }
  std::sort(out.begin(), out.end(), [](const EventSnapshot& a, const EventSnapshot& b) { return a.event < b.event; });
  if (std::filesystem::is_regular_file(paths_.events_pvd, ec)) {
    std::vector<io::PvdEntry> entries;
    try {
      entries = io::PvdIndex::load(paths_.events_pvd).entries();
    } catch (const io::IoError& e) {
      throw InputError(e.what());
    }
    for (EventSnapshot& s : out) {
      const std::string relative = fmt::format("snapshots/{}", s.particles.filename().string());
      for (const io::PvdEntry& e : entries)
        if (e.file == relative) s.time = e.time;
    }
  }
  return out;
}

bool has_column(const stats::Table& table, std::string_view name) noexcept {
  return std::find(table.names.begin(), table.names.end(), name) != table.names.end();
}

double interpolate(std::span<const double> x, std::span<const double> y, double at) noexcept {
  if (x.empty() || x.size() != y.size() || !(at >= x.front()) || !(at <= x.back())) return nan;
  const auto hi = static_cast<std::size_t>(std::lower_bound(x.begin(), x.end(), at) - x.begin());
  if (x[hi] == at) return y[hi];
  const std::size_t lo = hi - 1;  // hi > 0: at > x.front()
  const double w = (at - x[lo]) / (x[hi] - x[lo]);
  return y[lo] + w * (y[hi] - y[lo]);
}

double stiffness_before(std::span<const double> time, std::span<const double> strain, std::span<const double> stress,
                        double t, double dgamma, double shear_rate) noexcept {
  if (!(dgamma > 0) || !(shear_rate > 0)) return nan;
  const double t0 = t - dgamma / shear_rate;
  const double g1 = interpolate(time, strain, t), g0 = interpolate(time, strain, t0);
  const double s1 = interpolate(time, stress, t), s0 = interpolate(time, stress, t0);
  if (!std::isfinite(g1 - g0) || !std::isfinite(s1 - s0) || g1 == g0) return nan;
  return (s1 - s0) / (g1 - g0);
}

}  // namespace gouge::experiment
