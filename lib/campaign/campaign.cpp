// The campaign file, the runs' state on disk, the in-process execution of one run and the merged
// tables (campaign/campaign.hpp). TOML++ and nlohmann/json stay in this file.
#include <gouge/campaign/campaign.hpp>

#include <gouge/experiment/experiment.hpp>
#include <gouge/experiment/run_reader.hpp>
#include <gouge/io/files.hpp>
#include <gouge/stats/conditional.hpp>

#include <fmt/core.h>
#include <nlohmann/json.hpp>
#include <toml++/toml.h>

#include <algorithm>
#include <fstream>
#include <map>
#include <numeric>
#include <sstream>
#include <thread>

namespace gouge::campaign {
namespace fs = std::filesystem;
namespace {

constexpr std::string_view example_text = R"(# A miniature campaign (gouge-campaign --print-example): two configurations x two Voronoi
# seeds of an 8x8 sample, sheared ten times faster than the default to strain 0.5 (10 to 20
# events per run), about 20 s on one core. docs/campaign.md.
#   gouge-campaign --print-example > mini.toml && gouge-campaign mini.toml --out mini

[campaign]
base = ""          # experiment TOML every run starts from ("" = the embedded default)
strain = 0.5       # run.strain of every run; raise it to extend the finished runs
dgamma = 0.0016    # strain per interval of intervals.csv (the paper's)

[set]              # keys set in every run, before the grid's own
sample.nx = 8
sample.ny = 8
run.shear_rate = 1.25e-3           # 10x the default: the same strain in a tenth of the steps
events.baseline_window = 40.0      # the default's 0.05 of strain at this rate
events.min_quiet_gap = 0.5
events.transient_strain = 0.05
output.timeseries_every = 64       # 5 rows per interval of dgamma
output.snapshot_every = 0
output.snapshots_before_events = 1
output.checkpoint_every = 10000

[[grid]]
axes = [
  { keys = ["sample.lambda", "sample.orientation"], values = [[1.0, "H"], [2.3, "H"]] },
  { key = "sample.seed", values = [1, 2] },
]
)";

/// "SOURCE:LINE: KEY: message".
[[noreturn]] void fail(std::string_view source, const toml::node* at, std::string_view key, std::string_view message) {
  const std::uint32_t line = at ? at->source().begin.line : 0;
  throw CampaignError(fmt::format("{}{}: {}{}", source, line ? fmt::format(":{}", line) : "",
                                  key.empty() ? "" : fmt::format("{}: ", key), message));
}

/// A TOML value as the text `--set key=value` takes: the shortest exact form of a number.
std::string value_text(const toml::node& v, std::string_view source, std::string_view key) {
  if (const auto* i = v.as_integer()) return fmt::format("{}", i->get());
  if (const auto* d = v.as_floating_point()) return fmt::format("{}", d->get());
  if (const auto* s = v.as_string()) return s->get();
  if (const auto* b = v.as_boolean()) return b->get() ? "true" : "false";
  fail(source, &v, key, "expected a number, a string or a boolean");
}

double positive_number(const toml::node& v, std::string_view source, std::string_view key) {
  const std::optional<double> x = v.value<double>();
  if (!x || !(*x > 0) || !std::isfinite(*x)) fail(source, &v, key, "expected a positive number");
  return *x;
}

/// Leaves of a [set] table as "a.b=value", in file order.
void flatten(const toml::table& t, const std::string& prefix, std::string_view source, std::vector<std::string>& out) {
  for (const auto& [k, v] : t) {
    const std::string key = prefix.empty() ? std::string(k.str()) : prefix + "." + std::string(k.str());
    if (const auto* sub = v.as_table()) {
      flatten(*sub, key, source, out);
    } else {
      out.push_back(key + "=" + value_text(v, source, "set." + key));
    }
  }
}

/// One axis: its keys and, per point, one value text per key.
struct Axis {
  std::vector<std::string> keys;
  std::vector<std::vector<std::string>> points;
};

Axis parse_axis(const toml::node& node, std::string_view source, std::string_view where) {
  const auto* t = node.as_table();
  if (!t) fail(source, &node, where, "an axis is a table { keys = [...], values = [[...], ...] } or { key = \"...\", values = [...] }");
  Axis axis;
  const toml::node* keys = t->get("keys");
  const toml::node* key = t->get("key");
  const toml::array* values = (*t)["values"].as_array();
  for (const auto& [k, v] : *t)
    if (k != "keys" && k != "key" && k != "values") fail(source, &v, fmt::format("{}.{}", where, k.str()), "unknown key (an axis has key or keys, and values)");
  if ((keys != nullptr) == (key != nullptr)) fail(source, &node, where, "give either key = \"table.key\" or keys = [\"table.key\", ...]");
  if (!values || values->empty()) fail(source, &node, fmt::format("{}.values", where), "expected a non-empty array of values");
  if (key) {
    const auto* s = key->as_string();
    if (!s) fail(source, key, fmt::format("{}.key", where), "expected a key name \"table.key\"");
    axis.keys = {s->get()};
    for (const auto& v : *values) axis.points.push_back({value_text(v, source, fmt::format("{}.values", where))});
  } else {
    const auto* a = keys->as_array();
    if (!a || a->empty()) fail(source, keys, fmt::format("{}.keys", where), "expected a non-empty array of key names");
    for (const auto& k : *a) {
      const auto* s = k.as_string();
      if (!s) fail(source, &k, fmt::format("{}.keys", where), "expected key names \"table.key\"");
      axis.keys.push_back(s->get());
    }
    for (const auto& v : *values) {
      const auto* row = v.as_array();
      if (!row || row->size() != axis.keys.size())
        fail(source, &v, fmt::format("{}.values", where),
             fmt::format("expected one array of {} values per point (one per key)", axis.keys.size()));
      std::vector<std::string> point;
      for (const auto& x : *row) point.push_back(value_text(x, source, fmt::format("{}.values", where)));
      axis.points.push_back(std::move(point));
    }
  }
  return axis;
}

/// A TOML literal from config.toml without its quotes.
std::string unquoted(std::string s) {
  if (s.size() >= 2 && s.front() == '"' && s.back() == '"') s = s.substr(1, s.size() - 2);
  return s;
}

std::string leaf(const std::string& key) { return key.substr(key.rfind('.') + 1); }

/// The directory name of a run: "leaf=value" per key, '_' between them; characters outside
/// [A-Za-z0-9.+=-] become '-'.
std::string make_id(const std::vector<std::string>& keys, const std::vector<std::string>& values) {
  std::string id;
  for (std::size_t i = 0; i < keys.size(); ++i) {
    const bool shared = std::count_if(keys.begin(), keys.end(), [&](const auto& k) { return leaf(k) == leaf(keys[i]); }) > 1;
    if (i) id += '_';
    id += (shared ? keys[i] : leaf(keys[i])) + "=" + values[i];
  }
  for (char& c : id)
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '.' || c == '+' || c == '=' || c == '-' || c == '_')) c = '-';
  return id;
}

std::string csv_cell(const std::string& s) {
  if (s.find_first_of(",\"\n") == std::string::npos) return s;
  std::string q = "\"";
  for (char c : s) q += c == '"' ? std::string("\"\"") : std::string(1, c);
  return q + "\"";
}

/// The cells of one CSV line (double quotes around a cell with a comma, "" for a quote).
std::vector<std::string> split_csv(std::string_view line) {
  std::vector<std::string> cells(1);
  bool quoted = false;
  for (std::size_t i = 0; i < line.size(); ++i) {
    const char ch = line[i];
    if (quoted && ch == '"' && i + 1 < line.size() && line[i + 1] == '"') {
      cells.back() += '"';
      ++i;
    } else if (ch == '"') {
      quoted = !quoted;
    } else if (ch == ',' && !quoted) {
      cells.emplace_back();
    } else {
      cells.back() += ch;
    }
  }
  return cells;
}

std::string number(double x) { return std::isfinite(x) ? fmt::format("{:.17g}", x) : std::string(); }

/// The complete lines of a text file (a line being written at the end is left out).
std::vector<std::string> complete_lines(const fs::path& path) {
  std::vector<std::string> lines;
  const std::string text = io::read_file(path);
  std::size_t start = 0;
  for (std::size_t end; (end = text.find('\n', start)) != std::string::npos; start = end + 1)
    lines.push_back(text.substr(start, end - start));
  return lines;
}

nlohmann::json read_json(const fs::path& path) {
  try {
    return nlohmann::json::parse(io::read_file(path));
  } catch (const nlohmann::json::exception& e) {
    throw CampaignError(fmt::format("{}: not valid JSON: {}", path.string(), e.what()));
  }
}

/// The sessions of a run (sessions.csv: machine, steps_from, steps_to, wall_seconds, cpu_seconds).
constexpr std::string_view sessions_header = "machine,steps_from,steps_to,wall_seconds,cpu_seconds";

}  // namespace

Campaign parse_campaign(std::string_view text, std::string_view source, const fs::path& base_dir) {
  toml::table doc;
  try {
    doc = toml::parse(text, source);
  } catch (const toml::parse_error& e) {
    throw CampaignError(fmt::format("{}:{}: {}", source, e.source().begin.line, e.description()));
  }
  Campaign c;
  c.text = std::string(text);
  for (const auto& [k, v] : doc)
    if (k != "campaign" && k != "set" && k != "grid")
      fail(source, &v, k.str(), "unknown table (a campaign has [campaign], [set] and [[grid]])");

  std::string base;
  std::optional<double> strain;
  if (const toml::node* node = doc.get("campaign")) {
    const auto* t = node->as_table();
    if (!t) fail(source, node, "campaign", "expected a table");
    for (const auto& [k, v] : *t) {
      const std::string key = fmt::format("campaign.{}", k.str());
      if (k == "base") {
        if (!v.as_string()) fail(source, &v, key, "expected a file name (\"\" = the embedded default)");
        base = v.as_string()->get();
      } else if (k == "strain") {
        strain = positive_number(v, source, key);
      } else if (k == "dgamma") {
        c.dgamma = positive_number(v, source, key);
      } else {
        fail(source, &v, key, "unknown key (expected base, strain or dgamma)");
      }
    }
  }
  std::vector<std::string> common;
  if (const toml::node* node = doc.get("set")) {
    if (!node->as_table()) fail(source, node, "set", "expected a table of configuration keys");
    flatten(*node->as_table(), "", source, common);
  }
  const toml::array* grids = doc["grid"].as_array();
  if (!grids || grids->empty()) fail(source, nullptr, "grid", "expected at least one [[grid]] table");

  experiment::ExperimentConfig base_config;
  try {
    base_config = base.empty() ? experiment::parse_config(experiment::default_config_text(), "<embedded default>")
                               : experiment::load_config(base_dir / base);
  } catch (const experiment::ConfigError& e) {
    throw CampaignError(fmt::format("{}: campaign.base: {}", source, e.what()));
  }

  // the grids' points, then the union of their keys, then the runs
  struct Point {
    std::vector<std::string> assignments;
    std::size_t grid;
    std::vector<std::string> keys;  ///< the grid's axis keys (the run's name)
  };
  std::vector<Point> points;
  for (std::size_t g = 0; g < grids->size(); ++g) {
    const toml::node& node = *grids->get(g);
    const auto* t = node.as_table();
    const std::string where = fmt::format("grid[{}]", g + 1);
    if (!t) fail(source, &node, where, "expected a table");
    std::optional<double> grid_strain = strain;
    std::vector<Axis> axes;
    std::vector<std::string> grid_sets = common;
    for (const auto& [k, v] : *t) {
      if (k == "set") {
        if (!v.as_table()) fail(source, &v, where + ".set", "expected a table of configuration keys");
        flatten(*v.as_table(), "", source, grid_sets);
      } else if (k == "strain") {
        grid_strain = positive_number(v, source, where + ".strain");
      } else if (k == "axes") {
        const auto* a = v.as_array();
        if (!a || a->empty()) fail(source, &v, where + ".axes", "expected a non-empty array of axes");
        for (std::size_t i = 0; i < a->size(); ++i)
          axes.push_back(parse_axis(*a->get(i), source, fmt::format("{}.axes[{}]", where, i + 1)));
      } else {
        fail(source, &v, fmt::format("{}.{}", where, k.str()), "unknown key (a grid has axes, set and strain)");
      }
    }
    if (axes.empty()) fail(source, &node, where + ".axes", "expected a non-empty array of axes");
    std::vector<std::string> grid_keys;
    for (const Axis& a : axes)
      for (const auto& k : a.keys) {
        if (std::find(grid_keys.begin(), grid_keys.end(), k) != grid_keys.end())
          fail(source, &node, where + ".axes", fmt::format("{} is on two axes of this grid", k));
        grid_keys.push_back(k);
        if (std::find(c.keys.begin(), c.keys.end(), k) == c.keys.end()) c.keys.push_back(k);
      }
    // the product of the axes, the first one outermost
    std::vector<std::size_t> at(axes.size(), 0);
    for (;;) {
      Point p{grid_sets, g, grid_keys};
      for (std::size_t i = 0; i < axes.size(); ++i)
        for (std::size_t j = 0; j < axes[i].keys.size(); ++j) p.assignments.push_back(axes[i].keys[j] + "=" + axes[i].points[at[i]][j]);
      if (grid_strain) p.assignments.push_back(fmt::format("run.strain={}", *grid_strain));
      points.push_back(std::move(p));
      std::size_t i = axes.size();
      while (i > 0 && ++at[i - 1] == axes[i - 1].points.size()) at[--i] = 0;
      if (i == 0) break;
    }
  }

  std::map<std::string, std::size_t> seen;
  for (const Point& p : points) {
    Run run;
    run.assignments = p.assignments;
    run.config = base_config;
    try {
      experiment::apply_overrides(run.config, run.assignments);
      experiment::resolve_sample_file(run.config);
      for (const auto& k : c.keys) run.values.push_back(unquoted(experiment::config_value(run.config, k)));
    } catch (const std::exception& e) {
      throw CampaignError(fmt::format("{}: grid[{}]: {}", source, p.grid + 1, e.what()));
    }
    std::vector<std::string> own;
    for (const auto& k : p.keys) own.push_back(unquoted(experiment::config_value(run.config, k)));
    run.id = make_id(p.keys, own);
    // one run per experiment: the configuration without its length is the experiment
    experiment::ExperimentConfig bare = run.config;
    bare.run.strain = 0;
    bare.run.steps = 0;
    const std::string identity = experiment::to_toml(bare);
    if (const auto it = seen.find(identity); it != seen.end()) {
      const Run& first = c.runs[it->second];
      if (experiment::total_steps(first.config) != experiment::total_steps(run.config))
        throw CampaignError(fmt::format("{}: grid[{}]: the experiment of run {} is listed twice with different strains "
                                        "({} and {})",
                                        source, p.grid + 1, first.id, first.config.run.strain, run.config.run.strain));
      continue;
    }
    for (const Run& other : c.runs)
      if (other.id == run.id)
        throw CampaignError(fmt::format("{}: grid[{}]: two different experiments are named {}", source, p.grid + 1, run.id));
    seen.emplace(identity, c.runs.size());
    c.runs.push_back(std::move(run));
  }
  return c;
}

Campaign load_campaign(const fs::path& path) {
  std::string text;
  try {
    text = io::read_file(path);
  } catch (const std::exception& e) {
    throw CampaignError(e.what());
  }
  return parse_campaign(text, path.string(), path.parent_path());
}

std::string_view example_campaign_text() { return example_text; }

std::string_view status_name(RunStatus s) noexcept {
  switch (s) {
    case RunStatus::pending: return "pending";
    case RunStatus::partial: return "partial";
    case RunStatus::done: return "done";
  }
  return "pending";
}

fs::path run_dir(const fs::path& dir, const Run& run) { return dir / "runs" / run.id; }

RunProgress inspect(const fs::path& dir, const Run& run) {
  RunProgress p;
  p.target_steps = experiment::total_steps(run.config);
  const experiment::RunPaths paths(run_dir(dir, run));
  std::error_code ec;
  if (!fs::exists(paths.dir, ec)) return p;
  p.status = RunStatus::partial;
  if (!fs::exists(paths.summary, ec) || !fs::exists(paths.checkpoint, ec)) return p;
  const nlohmann::json s = read_json(paths.summary);
  try {
    p.steps = s.at("steps").get<std::uint64_t>();
    p.strain = s.at("final_strain").get<double>();
    p.n_events = s.at("n_events").get<std::uint64_t>();
    p.wall_seconds = s.at("wall_seconds").get<double>();
  } catch (const nlohmann::json::exception& e) {
    throw CampaignError(fmt::format("{}: {}", paths.summary.string(), e.what()));
  }
  if (p.steps >= p.target_steps) p.status = RunStatus::done;
  return p;
}

int execute(const fs::path& dir, const Run& run, unsigned threads) {
  const fs::path d = run_dir(dir, run);
  const experiment::RunPaths paths(d);
  const RunProgress before = inspect(dir, run);
  experiment::Request req{run.config, d, experiment::ExistingRun::refuse, threads};
  std::error_code ec;
  if (fs::exists(paths.config, ec)) {
    req.mode = experiment::ExistingRun::resume;
    // a cadence left to the run ("auto") was fixed when it started: keep it
    if (req.config.output.timeseries_every == 0)
      req.config.output.timeseries_every = experiment::load_config(paths.config).output.timeseries_every;
  }
  const std::clock_t cpu0 = std::clock();
  int code = experiment::exit_ok;
  try {
    code = experiment::run(req, experiment::DefaultLawSpec{}, "gouge-campaign");
  } catch (const std::invalid_argument& e) {
    std::fprintf(stderr, "gouge-campaign: %s: %s\n", run.id.c_str(), e.what());
    return experiment::exit_usage;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "gouge-campaign: %s: %s\n", run.id.c_str(), e.what());
    return experiment::exit_io;
  }
  record_session(dir, run, before, static_cast<double>(std::clock() - cpu0) / CLOCKS_PER_SEC);
  return code;
}

void record_session(const fs::path& dir, const Run& run, const RunProgress& before, double cpu_seconds) {
  const RunProgress after = inspect(dir, run);
  if (after.steps <= before.steps && !(cpu_seconds > 0)) return;
  const fs::path log = run_dir(dir, run) / "sessions.csv";
  std::error_code ec;
  std::string text = fs::exists(log, ec) ? io::read_file(log) : std::string(sessions_header) + "\n";
  text += fmt::format("{},{},{},{},{}\n", csv_cell(machine_description()), before.steps, std::max(after.steps, before.steps),
                      number(std::max(after.wall_seconds - before.wall_seconds, 0.0)), number(cpu_seconds));
  io::write_file_atomic(log, text);
}

std::vector<std::string> merge(const fs::path& dir, const Campaign& c) {
  std::vector<std::string> warnings;
  std::string key_header, key_units;
  for (const auto& k : c.keys) key_header.append(",").append(csv_cell(k)), key_units.append(",-");
  const auto key_cells = [&](const Run& r) {
    std::string s = csv_cell(r.id);
    for (const auto& v : r.values) s.append(",").append(csv_cell(v));
    return s;
  };

  // catalogue.csv: the events of every run, in campaign order
  std::string event_header, event_units;
  for (const auto& col : experiment::csv_columns(experiment::event_columns)) {
    event_header += (event_header.empty() ? "" : ",") + std::string(col.name);
    event_units += (event_units.empty() ? "" : ",") + std::string(col.unit);
  }
  std::string catalogue = "run" + key_header + "," + event_header + "\n# -" + key_units + "," + event_units + "\n";
  std::string intervals = "run" + key_header +
                          ",interval,start_time,end_time,start_strain,end_strain,stiffness,friction_ratio,avalanche_starts\n# -" +
                          key_units + ",-,s,s,-,-,N/m^2,-,-\n";
  std::string runs = "run" + key_header +
                     ",status,target_strain,strain,steps,target_steps,n_events,wall_seconds,cpu_seconds,machine\n# -" + key_units +
                     ",-,-,-,-,-,-,s,s,-\n";
  for (const Run& r : c.runs) {
    const experiment::RunPaths paths(run_dir(dir, r));
    const RunProgress p = inspect(dir, r);
    std::error_code ec;
    // sessions: CPU time and the last machine
    double cpu = 0;
    std::string machine;
    if (fs::exists(paths.dir / "sessions.csv", ec)) {
      const auto lines = complete_lines(paths.dir / "sessions.csv");
      for (std::size_t i = 1; i < lines.size(); ++i) {
        const auto cells = split_csv(lines[i]);
        if (cells.size() != 5) throw CampaignError(fmt::format("{}:{}: expected 5 cells ({})", (paths.dir / "sessions.csv").string(), i + 1, sessions_header));
        machine = cells[0];
        cpu += std::strtod(cells[4].c_str(), nullptr);
      }
    }
    runs += fmt::format("{},{},{},{},{},{},{},{},{},{}\n", key_cells(r), status_name(p.status), number(r.config.run.strain),
                        number(p.strain), p.steps, p.target_steps, p.n_events, number(p.wall_seconds), number(cpu),
                        csv_cell(machine));
    if (p.status == RunStatus::pending || !fs::exists(paths.events, ec)) continue;

    const auto lines = complete_lines(paths.events);
    if (lines.empty() || lines[0] != event_header)
      throw CampaignError(fmt::format("{}: the header is not gouge-shear's events header ({})", paths.events.string(),
                                      lines.empty() ? "empty file" : lines[0]));
    std::vector<double> starts;
    for (std::size_t i = 2; i < lines.size(); ++i) {
      catalogue += key_cells(r) + "," + lines[i] + "\n";
      starts.push_back(std::strtod(lines[i].c_str(), nullptr));  // start_time is the first column
    }

    // intervals.csv, from the time series and the event starts
    if (!fs::exists(paths.timeseries, ec)) continue;
    try {
      // a run stopped in the middle of a row left a partial last line
      const stats::Table ts = stats::read_table(paths.timeseries, {.complete_lines_only = true});
      const auto& time = ts.column("time");
      const auto& strain = ts.column("strain");
      const stats::IntervalSeries k = stats::interval_series({time, strain, ts.column("shear_stress"), ts.column("normal_force"), starts},
                                                             c.dgamma, stats::ConditionVariable::stiffness);
      const stats::IntervalSeries f = stats::interval_series({time, strain, ts.column("shear_force"), ts.column("normal_force"), starts},
                                                             c.dgamma, stats::ConditionVariable::friction);
      for (std::size_t i = 0; i < k.x.size(); ++i) {
        const double t0 = k.t0 + static_cast<double>(i) * k.dt, t1 = t0 + k.dt;
        intervals += fmt::format("{},{},{},{},{},{},{},{},{}\n", key_cells(r), i, number(t0), number(t1),
                                 number(experiment::interpolate(time, strain, t0)),
                                 number(experiment::interpolate(time, strain, t1)), number(k.x[i]), number(f.x[i]),
                                 static_cast<int>(k.starts[i]));
      }
    } catch (const std::exception& e) {
      warnings.push_back(fmt::format("{}: no intervals: {}", r.id, e.what()));
    }
  }
  io::write_file_atomic(dir / "catalogue.csv", catalogue);
  io::write_file_atomic(dir / "intervals.csv", intervals);
  io::write_file_atomic(dir / "runs.csv", runs);
  return warnings;
}

std::vector<std::vector<std::size_t>> partition(std::span<const double> work, std::size_t parts) {
  std::vector<std::vector<std::size_t>> out(std::max<std::size_t>(parts, 1));
  std::vector<std::size_t> order(work.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return work[a] > work[b]; });
  std::vector<double> load(out.size(), 0.0);
  for (std::size_t i : order) {
    const auto p = static_cast<std::size_t>(std::min_element(load.begin(), load.end()) - load.begin());
    out[p].push_back(i);
    load[p] += work[i];
  }
  return out;
}

std::string machine_description() {
  std::string model;
  std::ifstream cpuinfo("/proc/cpuinfo");
  for (std::string line; std::getline(cpuinfo, line);) {
    if (line.rfind("model name", 0) == 0) {
      model = line.substr(line.find(':') + 1);
      model.erase(0, model.find_first_not_of(" \t"));
      break;
    }
  }
  const unsigned cores = std::thread::hardware_concurrency();
  if (model.empty()) model = "unknown CPU";
  return cores ? fmt::format("{}, {} logical cores", model, cores) : model;
}

}  // namespace gouge::campaign
