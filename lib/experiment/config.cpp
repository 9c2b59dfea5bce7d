// Experiment configuration: a schema of typed keys drives parsing, overrides, output and checks.
#include <gouge/experiment/config.hpp>

#include <fmt/format.h>

#include <toml++/toml.h>

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <limits>
#include <map>
#include <numbers>
#include <optional>
#include <span>
#include <sstream>
#include <system_error>
#include <variant>

#include <unistd.h>

namespace gouge::experiment {

ConfigError::ConfigError(std::string source, std::string key, std::uint32_t line, const std::string& message)
    : std::runtime_error(fmt::format("{}{}: {}{}", source, line ? fmt::format(":{}", line) : "",
                                     key.empty() ? "" : key + ": ", message)),
      source_(std::move(source)),
      key_(std::move(key)),
      line_(line) {}

namespace {

/// A value as read from TOML or from the command line, before the schema types it.
using Value = std::variant<std::int64_t, double, std::string>;

/// A range or type problem of one field; parse/override attach source, key and line.
struct FieldError {
  std::string message;
};

std::string format_number(double x) {
  std::string s = fmt::format("{}", x);
  if (s.find_first_of(".eEn") == std::string::npos) s += ".0";  // keep it a TOML float
  return s;
}

std::string quote(std::string_view s) { return fmt::format("\"{}\"", s); }

/// A TOML basic string (also a JSON string): quotes, backslashes and control characters escaped.
std::string toml_string(std::string_view s) {
  std::string out = "\"";
  for (const char ch : s) {
    const auto u = static_cast<unsigned char>(ch);
    if (ch == '"' || ch == '\\') {
      out += '\\';
      out += ch;
    } else if (u < 0x20 || u == 0x7f) {
      out += fmt::format("\\u{:04x}", u);
    } else {
      out += ch;
    }
  }
  return out + '"';
}

/// Empty when `s` is valid UTF-8 without control characters, else what is wrong.
std::string text_problem(std::string_view s) {
  for (std::size_t i = 0; i < s.size();) {
    const auto u = static_cast<unsigned char>(s[i]);
    if (u < 0x20 || u == 0x7f) return fmt::format("control character 0x{:02x} at byte {}", u, i);
    const std::size_t n = u < 0x80 ? 1 : (u >> 5) == 0x6 ? 2 : (u >> 4) == 0xe ? 3 : (u >> 3) == 0x1e ? 4 : 0;
    bool ok = n > 0 && i + n <= s.size() && !(n == 2 && u < 0xc2);
    for (std::size_t k = 1; ok && k < n; ++k) ok = (static_cast<unsigned char>(s[i + k]) & 0xc0) == 0x80;
    if (!ok) return fmt::format("invalid UTF-8 at byte {}", i);
    i += n;
  }
  return {};
}

double as_number(const Value& v) {
  if (const auto* i = std::get_if<std::int64_t>(&v)) return static_cast<double>(*i);
  if (const auto* d = std::get_if<double>(&v)) {
    if (!std::isfinite(*d)) throw FieldError{"expected a finite number"};
    return *d;
  }
  throw FieldError{fmt::format("expected a number, got the string {}", quote(std::get<std::string>(v)))};
}

std::int64_t as_integer(const Value& v) {
  if (const auto* i = std::get_if<std::int64_t>(&v)) return *i;
  if (const auto* d = std::get_if<double>(&v)) throw FieldError{fmt::format("expected an integer, got {}", *d)};
  throw FieldError{fmt::format("expected an integer, got the string {}", quote(std::get<std::string>(v)))};
}

const std::string& as_string(const Value& v) {
  if (const auto* s = std::get_if<std::string>(&v)) return *s;
  throw FieldError{"expected a string"};
}

/// Range rule of a numeric field: lower bound (open or closed) and optional upper bound.
struct Range {
  double lo = -std::numeric_limits<double>::infinity();
  bool lo_open = false;
  double hi = std::numeric_limits<double>::infinity();
  bool hi_open = false;
  std::string_view why = {};  ///< the reason for the bounds, shown when a value is refused

  void check(double x) const {
    const bool ok = (lo_open ? x > lo : x >= lo) && (hi_open ? x < hi : x <= hi);
    if (ok) return;
    std::string lo_text = std::isinf(lo) ? "" : fmt::format("{} {:g}", lo_open ? ">" : "≥", lo);
    std::string hi_text = std::isinf(hi) ? "" : fmt::format("{} {:g}", hi_open ? "<" : "≤", hi);
    throw FieldError{fmt::format("expected a value {}{}{}, got {:g}{}", lo_text,
                                 lo_text.empty() || hi_text.empty() ? "" : " and ", hi_text, x,
                                 why.empty() ? "" : fmt::format(" ({})", why))};
  }
};
constexpr Range positive{0.0, true};
constexpr Range non_negative{0.0, false};

/// How a value is written in the TOML text.
enum class Kind { integer, number, choice, orientation, number_or_name, text };

struct Field {
  std::string name;
  std::string unit;
  std::string meaning;
  Kind kind;
  std::function<void(ExperimentConfig&, const Value&)> set;
  std::function<std::string(const ExperimentConfig&)> get;  ///< TOML (and JSON) literal
};

template <class Access>
Field number(std::string_view name, std::string_view unit, std::string_view meaning, Range range, Access access) {
  return {std::string(name),
          std::string(unit),
          std::string(meaning),
          Kind::number,
          [=](ExperimentConfig& c, const Value& v) {
            const double x = as_number(v);
            range.check(x);
            access(c) = x;
          },
          [=](const ExperimentConfig& c) { return format_number(access(c)); }};
}

template <class Access>
Field integer(std::string_view name, std::string_view unit, std::string_view meaning, std::int64_t lo, std::int64_t hi,
              Access access, std::string_view why = {}) {
  using T = std::remove_reference_t<decltype(access(std::declval<ExperimentConfig&>()))>;
  return {std::string(name),
          std::string(unit),
          std::string(meaning),
          Kind::integer,
          [=](ExperimentConfig& c, const Value& v) {
            const std::int64_t x = as_integer(v);
            if (x < lo || x > hi) {
              throw FieldError{(hi == std::numeric_limits<std::int64_t>::max()
                                    ? fmt::format("expected an integer ≥ {}, got {}", lo, x)
                                    : fmt::format("expected an integer from {} to {}, got {}", lo, hi, x)) +
                               (why.empty() ? std::string() : fmt::format(" ({})", why))};
            }
            access(c) = static_cast<T>(x);
          },
          [=](const ExperimentConfig& c) { return fmt::format("{}", access(c)); }};
}

template <class E, std::size_t N>
using Names = std::array<std::pair<std::string_view, E>, N>;

template <class E, std::size_t N, class Access>
Field choice(std::string_view name, std::string_view meaning, Names<E, N> names, Access access) {
  return {std::string(name),
          "-",
          std::string(meaning),
          Kind::choice,
          [=](ExperimentConfig& c, const Value& v) {
            const std::string& s = as_string(v);
            for (const auto& [text, e] : names) {
              if (s == text) {
                access(c) = e;
                return;
              }
            }
            std::string list;
            for (const auto& [text, e] : names) list += (list.empty() ? "" : ", ") + quote(text);
            throw FieldError{fmt::format("expected one of {}, got {}", list, quote(s))};
          },
          [=](const ExperimentConfig& c) {
            for (const auto& [text, e] : names) {
              if (e == access(c)) return quote(text);
            }
            return quote("?");
          }};
}

constexpr Names<Damping, 4> damping_names{{{"calibrated", Damping::calibrated},
                                           {"paper-literal", Damping::paper_literal},
                                           {"explicit", Damping::explicit_value},
                                           {"rate", Damping::rate}}};

std::optional<double> preset_restitution(Damping d) {
  switch (d) {
    case Damping::calibrated:
      return calibrated_restitution_n;
    case Damping::paper_literal:
      return paper_restitution_n;
    case Damping::explicit_value:
    case Damping::rate:
      break;
  }
  return std::nullopt;
}

/// `field` whose setter also runs `effect` afterwards (a preset that sets other keys).
template <class Effect>
Field with_effect(Field field, Effect effect) {
  field.set = [set = field.set, effect](ExperimentConfig& c, const Value& v) {
    set(c, v);
    effect(c);
  };
  return field;
}

/// A restitution_n or damping_n given without material.damping: label the damping accordingly
/// (a restitution_n equal to the current preset's value keeps the preset).
void mark_damping(ExperimentConfig& c, std::string_view key) {
  if (key == "material.damping_n") {
    c.material.damping = Damping::rate;
  } else if (auto r = preset_restitution(c.material.damping);
             c.material.damping == Damping::rate || (r && *r != c.material.restitution_n)) {
    c.material.damping = Damping::explicit_value;
    c.material.damping_n = 0.0;
  }
}

/// Keeps run.strain consistent with run.steps once both are known.
void resolve(ExperimentConfig& c) {
  if (c.run.steps > 0) c.run.strain = static_cast<double>(c.run.steps) * c.run.dt * c.run.shear_rate;
}

const std::vector<Field>& base_schema() {
  constexpr auto max_int = std::numeric_limits<int>::max();
  constexpr auto max_i64 = std::numeric_limits<std::int64_t>::max();
  static const std::vector<Field> fields = {
      integer(
          "sample.nx", "-", "lattice cells across the periodic x direction", 3, 4096,
          [](auto& c) -> auto& { return c.sample.nx; }),
      integer(
          "sample.ny", "-", "lattice cells up, the bottom and top wall rows included", 3, 4096,
          [](auto& c) -> auto& { return c.sample.ny; }),
      number(
          "sample.spacing", "m", "lattice spacing l (mean cell area l^2)", positive,
          [](auto& c) -> auto& { return c.sample.spacing; }),
      number(
          "sample.lambda", "-", "target mean aspect ratio <lambda> of the cells (1 = unstretched)",
          Range{1.0, false, sample::max_lambda, false,
                "the generator's stretch saturates near <lambda> = 5e7 and beyond 100 a cell is longer than any "
                "useful sample"},
          [](auto& c) -> auto& { return c.sample.lambda; }),
      Field{"sample.orientation", "deg", "long axes: \"H\" (along x), \"V\" (along y) or an angle from x",
            Kind::orientation,
            [](ExperimentConfig& c, const Value& v) {
              double angle = 0.0;
              if (const auto* s = std::get_if<std::string>(&v)) {
                if (*s == "H" || *s == "h") {
                  angle = 0.0;
                } else if (*s == "V" || *s == "v") {
                  angle = 90.0;
                } else {
                  throw FieldError{fmt::format("expected \"H\", \"V\" or an angle in degrees, got {}", quote(*s))};
                }
              } else {
                angle = as_number(v);
              }
              Range{-180.0, false, 180.0, false}.check(angle);
              c.sample.orientation_deg = angle;
            },
            [](const ExperimentConfig& c) {
              if (c.sample.orientation_deg == 0.0) return quote("H");
              if (c.sample.orientation_deg == 90.0) return quote("V");
              return format_number(c.sample.orientation_deg);
            }},
      integer(
          "sample.seed", "-", "seed of the lattice jitter (std::mt19937_64)", 0, max_i64,
          [](auto& c) -> auto& { return c.sample.seed; }),
      number(
          "sample.shrink", "-", "scale of every cell about its centroid (1 = packed start)",
          Range{0.0, true, 1.0, false}, [](auto& c) -> auto& { return c.sample.shrink; }),
      with_effect(Field{"sample.file", "-",
                        "sample file written by gouge-sample --out (the keys above are then ignored); \"\" = "
                        "generate the sample",
                        Kind::text,
                        [](ExperimentConfig& c, const Value& v) {
                          const std::string& path = as_string(v);
                          if (std::string why = text_problem(path); !why.empty())
                            throw FieldError{fmt::format("expected a file path, got {}", why)};
                          c.sample.file = path;
                        },
                        [](const ExperimentConfig& c) { return toml_string(c.sample.file); }},
                  [](ExperimentConfig& c) { c.sample.file_hash.clear(); }),  // a new file, a new hash
      Field{
          "sample.file_hash", "-",
          "FNV-1a 64 hash of sample.file (16 hex digits), written by the program and checked on every run", Kind::text,
          [](ExperimentConfig& c, const Value& v) {
            const std::string& h = as_string(v);
            if (!h.empty() && (h.size() != 16 || h.find_first_not_of("0123456789abcdef") != std::string::npos))
              throw FieldError{fmt::format("expected \"\" or 16 lowercase hexadecimal digits, got {}", toml_string(h))};
            c.sample.file_hash = h;
          },
          [](const ExperimentConfig& c) { return toml_string(c.sample.file_hash); }},

      number(
          "material.density", "kg/m^2", "areal density rho", positive,
          [](auto& c) -> auto& { return c.material.density; }),
      number(
          "material.kn", "N/m", "normal stiffness k_n", positive, [](auto& c) -> auto& { return c.material.kn; }),
      number(
          "material.kt_over_kn", "-", "tangential to normal stiffness k_t/k_n", non_negative,
          [](auto& c) -> auto& { return c.material.kt_over_kn; }),
      number(
          "material.friction", "-", "Coulomb friction coefficient mu", non_negative,
          [](auto& c) -> auto& { return c.material.friction; }),
      Field{"material.wall_friction", "-",
            "friction coefficient of contacts with a wall particle, or \"same\" (= material.friction)",
            Kind::number_or_name,
            [](ExperimentConfig& c, const Value& v) {
              if (const auto* s = std::get_if<std::string>(&v)) {
                if (*s != "same") throw FieldError{fmt::format("expected a number or \"same\", got {}", quote(*s))};
                c.material.wall_friction.reset();
                return;
              }
              const double x = as_number(v);
              non_negative.check(x);
              c.material.wall_friction = x;
            },
            [](const ExperimentConfig& c) {
              return c.material.wall_friction ? format_number(*c.material.wall_friction) : quote("same");
            }},
      with_effect(choice(
                      "material.damping",
                      "damping: \"calibrated\" (eps_n = 0.5), \"paper-literal\" (0.9875), \"explicit\" (restitution_n) "
                      "or \"rate\" (damping_n)",
                      damping_names, [](auto& c) -> auto& { return c.material.damping; }),
                  [](ExperimentConfig& c) {
                    if (auto r = preset_restitution(c.material.damping)) c.material.restitution_n = *r;
                    if (c.material.damping != Damping::rate) c.material.damping_n = 0.0;
                  }),
      Field{"material.restitution_n", "-",
            "normal restitution coefficient eps_n of a mean pair, (0, 1]; given alone it means "
            "damping = \"explicit\"",
            Kind::number,
            [](ExperimentConfig& c, const Value& v) {
              const double x = as_number(v);
              Range{0.0, true, 1.0, false}.check(x);
              c.material.restitution_n = x;
            },
            [](const ExperimentConfig& c) { return format_number(c.material.restitution_n); }},
      number(
          "material.damping_n", "1/s",
          "normal damping rate nu_n when damping = \"rate\" (else 0); given alone it "
          "means damping = \"rate\"",
          non_negative, [](auto& c) -> auto& { return c.material.damping_n; }),
      Field{"material.restitution_t_over_n", "-",
            "eps_t/eps_n, or \"derived\": nu_t = nu_n k_t/k_n (the paper's rule; 1.0053 at eps_n = 0.9875)",
            Kind::number_or_name,
            [](ExperimentConfig& c, const Value& v) {
              if (const auto* s = std::get_if<std::string>(&v)) {
                if (*s != "derived")
                  throw FieldError{fmt::format("expected a number or \"derived\", got {}", quote(*s))};
                c.material.restitution_t_over_n.reset();
                return;
              }
              const double x = as_number(v);
              positive.check(x);
              c.material.restitution_t_over_n = x;
            },
            [](const ExperimentConfig& c) {
              return c.material.restitution_t_over_n ? format_number(*c.material.restitution_t_over_n)
                                                     : quote("derived");
            }},

      number(
          "run.dt", "s", "time step", positive, [](auto& c) -> auto& { return c.run.dt; }),
      number(
          "run.shear_rate", "1/s", "shear rate gamma-dot of the walls",
          Range{0.0, true, 1e6, false, "the wall speeds and positions must stay finite"},
          [](auto& c) -> auto& { return c.run.shear_rate; }),
      with_effect(number(
                      "run.strain", "-", "total shear strain gamma to run (written derived when run.steps > 0)",
                      positive, [](auto& c) -> auto& { return c.run.strain; }),
                  [](ExperimentConfig& c) { c.run.steps = 0; }),
      integer(
          "run.steps", "-", "total steps; overrides run.strain when > 0", 0, max_i64,
          [](auto& c) -> auto& { return c.run.steps; }),
      choice(
          "run.integrator", "time integrator: \"gear5\" (Gear predictor-corrector) or \"verlet\"",
          Names<IntegratorKind, 2>{{{"gear5", IntegratorKind::gear5}, {"verlet", IntegratorKind::verlet}}},
          [](auto& c) -> auto& { return c.run.integrator; }),
      choice(
          "run.gear_c0", "Gear corrector coefficient c0: \"3/16\" or \"3/20\"",
          Names<GearC0, 2>{{{"3/16", GearC0::three_sixteenths}, {"3/20", GearC0::three_twentieths}}},
          [](auto& c) -> auto& { return c.run.gear_c0; }),
      choice(
          "run.wall_mode", "\"symmetric\" (walls at +-v/2) or \"bottom-fixed\" (top at v)",
          Names<WallMode, 2>{{{"symmetric", WallMode::symmetric}, {"bottom-fixed", WallMode::bottom_fixed}}},
          [](auto& c) -> auto& { return c.run.wall_mode; }),
      number(
          "run.skin", "-", "Verlet-list skin in units of the mean cell size l (speed only)",
          Range{0.0, true, 10.0, false, "a skin above 10 cells lists far more pairs than it saves rebuilds"},
          [](auto& c) -> auto& { return c.run.skin; }),
      Field{"run.memory_limit_gb", "GB",
            "memory a run may use (10^9 bytes), checked against 5.3 MB + 4.5 kB per particle, or \"machine\" "
            "(its physical memory)",
            Kind::number_or_name,
            [](ExperimentConfig& c, const Value& v) {
              if (const auto* s = std::get_if<std::string>(&v)) {
                if (*s != "machine")
                  throw FieldError{fmt::format("expected a number of GB or \"machine\", got {}", quote(*s))};
                c.run.memory_limit_gb.reset();
                return;
              }
              const double x = as_number(v);
              Range{0.0, true, 1e9, false, "10^9 GB is an exabyte"}.check(x);
              c.run.memory_limit_gb = x;
            },
            [](const ExperimentConfig& c) {
              return c.run.memory_limit_gb ? format_number(*c.run.memory_limit_gb) : quote("machine");
            }},
      choice(
          "run.time_step_check",
          "\"on\": refuse a run.dt above the time-step rule's bound; \"off\": run it with a warning (convergence "
          "studies)",
          Names<bool, 2>{{{"on", true}, {"off", false}}}, [](auto& c) -> auto& { return c.run.check_time_step; }),

      integer(
          "output.timeseries_every", "steps",
          "steps between rows of timeseries.csv; 0 = auto (100, more for runs over 5e6 steps: at most 50,000 rows)", 0,
          max_i64,
          [](auto& c) -> auto& { return c.output.timeseries_every; }),
      integer(
          "output.snapshot_every", "steps", "steps between scheduled VTK snapshots (0 = none)", 0, max_i64,
          [](auto& c) -> auto& { return c.output.snapshot_every; }),
      integer(
          "output.checkpoint_every", "steps", "steps between checkpoints (0 = none)", 0, max_i64,
          [](auto& c) -> auto& { return c.output.checkpoint_every; }),
      integer(
          "output.snapshots_before_events", "-", "VTK snapshots just before this many largest events", 0, max_i64,
          [](auto& c) -> auto& { return c.output.snapshots_before_events; }),
      choice(
          "output.vtk_encoding", "VTK XML data: \"binary\" (appended raw) or \"ascii\"",
          Names<VtkEncoding, 2>{{{"binary", VtkEncoding::binary}, {"ascii", VtkEncoding::ascii}}},
          [](auto& c) -> auto& { return c.output.vtk_encoding; }),

      choice(
          "events.k0_method",
          "K0: the run's quiet \"baseline\" (running quantile of K), or fixed at events.k0_window from the "
          "measured mean velocity \"profile\" or the \"affine\" one",
          Names<K0Method, 3>{{{"baseline", K0Method::baseline}, {"profile", K0Method::profile}, {"affine", K0Method::affine}}},
          [](auto& c) -> auto& { return c.events.k0_method; }),
      number(
          "events.threshold_factor", "-", "an avalanche is K > threshold_factor * K0", positive,
          [](auto& c) -> auto& { return c.events.threshold_factor; }),
      number(
          "events.min_quiet_gap", "s", "runs above threshold separated by less than this merge", non_negative,
          [](auto& c) -> auto& { return c.events.min_quiet_gap; }),
      number(
          "events.baseline_window", "s", "\"baseline\": K0 is a quantile of K over this trailing time window", positive,
          [](auto& c) -> auto& { return c.events.baseline_window; }),
      number(
          "events.baseline_quantile", "-", "\"baseline\": that quantile, in (0, 1)",
          Range{0.0, true, 1.0, true, "a quantile"}, [](auto& c) -> auto& { return c.events.baseline_quantile; }),
      number(
          "events.k0_window", "-", "\"profile\"/\"affine\": strain over which the velocity profile is averaged for K0",
          positive, [](auto& c) -> auto& { return c.events.k0_window; }),
      integer(
          "events.profile_bins", "-", "y bins of the velocity profile (0 = one per lattice row)", 0, max_int,
          [](auto& c) -> auto& { return c.events.profile_bins; }),
      number(
          "events.stiffness_window", "-", "strain interval of the stiffness dtau/dgamma before each event", positive,
          [](auto& c) -> auto& { return c.events.stiffness_window; }),
      number(
          "events.transient_strain", "-", "events starting below this strain are flagged steady = 0 (loading transient)",
          non_negative, [](auto& c) -> auto& { return c.events.transient_strain; }),
  };
  return fields;
}

/// The field of [law] key `key` (its range and value live in ExperimentConfig::law).
Field law_field(const LawKey& key) {
  const std::string name = key.name;
  const auto find = [name](auto& c) -> auto& {
    for (auto& k : c.law.keys) {
      if (k.name == name) return k;
    }
    throw FieldError{"the law has no such key"};
  };
  return {"law." + key.name,
          key.unit,
          key.meaning,
          Kind::number,
          [find](ExperimentConfig& c, const Value& v) {
            const double x = as_number(v);
            LawKey& k = find(c);
            Range{k.min, false, k.max, false}.check(x);
            k.value = x;
          },
          [find](const ExperimentConfig& c) { return format_number(find(c).value); }};
}

/// Every field: the base schema, then one per [law] key.
std::vector<Field> schema(std::span<const LawKey> law_keys) {
  std::vector<Field> fields = base_schema();
  for (const LawKey& k : law_keys) fields.push_back(law_field(k));
  return fields;
}

const Field* find_field(std::span<const Field> fields, std::string_view name) {
  for (const Field& f : fields) {
    if (f.name == name) return &f;
  }
  return nullptr;
}

std::size_t edit_distance(std::string_view a, std::string_view b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diag = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t up = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diag + (a[i - 1] == b[j - 1] ? 0U : 1U)});
      diag = up;
    }
  }
  return row[b.size()];
}

/// Names of the paper's symbols that users type instead of our keys.
constexpr std::array<std::pair<std::string_view, std::string_view>, 9> aliases{{{"mu", "material.friction"},
                                                                                {"rho", "material.density"},
                                                                                {"k_n", "material.kn"},
                                                                                {"epsilon_n", "material.restitution_n"},
                                                                                {"eps_n", "material.restitution_n"},
                                                                                {"nu_n", "material.damping_n"},
                                                                                {"gamma_dot", "run.shear_rate"},
                                                                                {"timestep", "run.dt"},
                                                                                {"gamma", "run.strain"}}};

/// "unknown key; did you mean ...?" with the nearest known key: an alias of a paper symbol, or
/// the smallest edit distance on the full name or on the key alone (one more across tables).
std::string unknown_key_message(std::span<const Field> fields, std::string_view name) {
  const auto dot = name.find('.');
  const std::string_view table = dot == std::string_view::npos ? std::string_view{} : name.substr(0, dot);
  const std::string_view leaf = dot == std::string_view::npos ? name : name.substr(dot + 1);
  for (const auto& [alias, key] : aliases) {
    if (leaf == alias) return fmt::format("unknown key; did you mean \"{}\"?", key);
  }
  const Field* best = nullptr;
  std::size_t best_d = std::numeric_limits<std::size_t>::max();
  for (const Field& f : fields) {
    const std::string_view f_name = f.name;
    const std::string_view f_table = f_name.substr(0, f_name.find('.'));
    const std::string_view f_leaf = f_name.substr(f_name.find('.') + 1);
    const std::size_t d =
        std::min(edit_distance(name, f.name), edit_distance(leaf, f_leaf) + (f_table == table ? 0U : 1U));
    if (d < best_d) {
      best_d = d;
      best = &f;
    }
  }
  if (best && best_d <= std::max<std::size_t>(2, leaf.size() / 3)) {
    return fmt::format("unknown key; did you mean \"{}\"?", best->name);
  }
  return "unknown key (the keys are listed in docs/configuration.md)";
}

std::string_view toml_type_name(const toml::node& node) {
  switch (node.type()) {
    case toml::node_type::table:
      return "table";
    case toml::node_type::array:
      return "array";
    case toml::node_type::boolean:
      return "boolean";
    case toml::node_type::date:
      return "date";
    case toml::node_type::time:
      return "time";
    case toml::node_type::date_time:
      return "date-time";
    default:
      return "value";
  }
}

std::uint32_t line_of(const toml::node& node) { return node.source().begin.line; }

/// Parses the text of `--set` values: integer, number, or a string (optionally quoted).
Value parse_value_text(std::string_view text, Kind kind) {
  auto trim = [](std::string_view s) {
    while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) s.remove_prefix(1);
    while (!s.empty() && (s.back() == ' ' || s.back() == '\t')) s.remove_suffix(1);
    return s;
  };
  text = trim(text);
  if (text.size() >= 2 && (text.front() == '"' || text.front() == '\'') && text.back() == text.front()) {
    return std::string(text.substr(1, text.size() - 2));
  }
  if (kind == Kind::choice || kind == Kind::text) return std::string(text);
  std::int64_t i = 0;
  if (auto [p, ec] = std::from_chars(text.data(), text.data() + text.size(), i);
      ec == std::errc{} && p == text.data() + text.size()) {
    return i;
  }
  double d = 0.0;
  if (auto [p, ec] = std::from_chars(text.data(), text.data() + text.size(), d);
      ec == std::errc{} && p == text.data() + text.size()) {
    return d;
  }
  return std::string(text);
}

/// The least sample.nx that the simulation accepts for an isotropic sample (validate_impl).
constexpr int min_nx = 5;

/// Peak memory of a run of a sample of `cells` particles (bytes), from two measured runs (see
/// validate_impl).
double run_memory_bytes(double cells) noexcept { return 5.3e6 + 4.5e3 * cells; }

/// The machine's physical memory (bytes), 0 when unknown.
double physical_memory_bytes() noexcept {
  const long pages = sysconf(_SC_PHYS_PAGES), page = sysconf(_SC_PAGE_SIZE);
  return pages > 0 && page > 0 ? static_cast<double>(pages) * static_cast<double>(page) : 0.0;
}

/// Cross-key rules; `line` gives the line of a key when known.
void validate_impl(const ExperimentConfig& c, std::string_view source,
                   const std::function<std::uint32_t(std::string_view)>& line) {
  auto fail = [&](std::string_view key, const std::string& message) {
    throw ConfigError(std::string(source), std::string(key), line(key), message);
  };
  // Every single-key rule again, so that a hand-built struct is checked the same way.
  const std::vector<Field> fields = schema(c.law.keys);
  for (const Field& f : fields) {
    ExperimentConfig copy = c;
    try {
      f.set(copy, parse_value_text(f.get(c), f.kind));
    } catch (const FieldError& e) {
      fail(f.name, e.message);
    }
  }
  if (auto r = preset_restitution(c.material.damping); r && *r != c.material.restitution_n) {
    fail("material.restitution_n",
         fmt::format("{} conflicts with material.damping = {} (eps_n = {}); set material.damping = "
                     "\"explicit\" or drop one of the two",
                     c.material.restitution_n, find_field(fields, "material.damping")->get(c), *r));
  }
  if (c.material.damping == Damping::rate && !(c.material.damping_n > 0.0)) {
    fail("material.damping_n", "material.damping = \"rate\" needs material.damping_n > 0 (1/s)");
  }
  if (c.material.damping != Damping::rate && c.material.damping_n != 0.0) {
    fail("material.damping_n", fmt::format("{} 1/s conflicts with material.damping = {}; set material.damping = "
                                           "\"rate\" or drop material.damping_n",
                                           c.material.damping_n, find_field(fields, "material.damping")->get(c)));
  }
  if (const auto ratio = c.material.restitution_t_over_n; ratio && c.material.damping != Damping::rate) {
    const double eps_t = c.material.restitution_n * *ratio;
    if (eps_t > 1.0) {
      fail("material.restitution_t_over_n",
           fmt::format("eps_t = eps_n * restitution_t_over_n = {} must not exceed 1", eps_t));
    }
  }
  if (total_steps(c) == 0) {
    fail("run.strain",
         fmt::format("strain {} at run.shear_rate = {} 1/s and run.dt = {} s is {} steps: expected "
                     "1 to 1e18 steps; change run.strain or set run.steps",
                     c.run.strain, c.run.shear_rate, c.run.dt, c.run.strain / (c.run.shear_rate * c.run.dt)));
  }
  if (!c.sample.file_hash.empty() && c.sample.file.empty()) {
    fail("sample.file_hash", "given without sample.file (the hash of which file?)");
  }
  const bool generated = c.sample.file.empty();  // else the generator keys are not used
  // Bounds within the schema's ranges (checked here so that the schema's messages stay as they are).
  // The Verlet list needs a period of more than twice the neighbour range (two particle diameters
  // plus the skin): measured, nx = 5 is the least an isotropic sample runs with (nx = 4 works
  // only for cells stretched along x; stretched along y needs more, which the simulation reports).
  if (generated && c.sample.nx < min_nx) {
    fail("sample.nx", fmt::format("{} cells across are too few: expected at least {} (the period must exceed "
                                  "twice the neighbour range, two particle diameters plus the skin)",
                                  c.sample.nx, min_nx));
  }
  // Masses ρ l², inertias ρ l⁴, contact times √(m/k_n) and energies k_n l² must stay finite and
  // normal: each of spacing, density and k_n within 30 (spacing 9) orders of magnitude of 1.
  const auto bounded = [&](std::string_view key, double x, double lo, double hi, std::string_view unit,
                           std::string_view what) {
    if (!(x >= lo && x <= hi))
      fail(key, fmt::format("{:g} {} is outside [{:g}, {:g}] {}: {} would not be representable", x, unit, lo, hi, unit,
                            what));
  };
  bounded("sample.spacing", c.sample.spacing, 1e-9, 1e9, "m", "masses, inertias and contact times");
  bounded("material.density", c.material.density, 1e-30, 1e30, "kg/m^2", "masses, contact times and energies");
  bounded("material.kn", c.material.kn, 1e-30, 1e30, "N/m", "contact times, forces and energies");
  // memory: gouge-shear's peak RSS measured (/usr/bin/time -v, 2 steps, docs/io.md) at 128x128
  // (77.7 MB) and 256x256 (295 MB): 5.3 MB + 4.5 kB per lattice cell (a sample file: make_sample)
  if (generated) {
    if (const std::string why = memory_problem(c, static_cast<double>(c.sample.nx) * c.sample.ny); !why.empty())
      fail(c.sample.nx >= c.sample.ny ? "sample.nx" : "sample.ny",
           fmt::format("sample.nx x sample.ny = {} x {} cells {}", c.sample.nx, c.sample.ny, why));
  }
  if (generated && c.events.profile_bins > c.sample.ny) {
    fail("events.profile_bins", fmt::format("{} bins exceed sample.ny = {} rows", c.events.profile_bins, c.sample.ny));
  }
}

}  // namespace

std::string memory_problem(const ExperimentConfig& c, double particles) {
  const double need = run_memory_bytes(particles);
  if (c.run.memory_limit_gb) {
    const double limit = *c.run.memory_limit_gb * 1e9;
    if (!(need > limit)) return {};
    return fmt::format("would need about {:.3g} GB (4.5 kB per cell), more than run.memory_limit_gb = {:g} GB",
                       need / 1e9, *c.run.memory_limit_gb);
  }
  const double have = physical_memory_bytes();
  if (!(have > 0 && need > have)) return {};
  return fmt::format(
      "would need about {:.3g} GB (4.5 kB per cell), more than the {:.3g} GB of memory of this "
      "machine (run.memory_limit_gb = N runs it within N GB, e.g. with swap)",
      need / 1e9, have / 1e9);
}

std::uint64_t auto_timeseries_every(std::uint64_t total) noexcept {
  constexpr std::uint64_t base = 100, rows = 50000;
  const std::uint64_t every = (total + rows - 1) / rows;  // at most `rows` rows
  return std::max(base, (every + base - 1) / base * base);
}

void resolve_output(ExperimentConfig& c) noexcept {
  if (c.output.timeseries_every == 0) c.output.timeseries_every = auto_timeseries_every(total_steps(c));
}

std::uint64_t total_steps(const ExperimentConfig& c) noexcept {
  if (c.run.steps > 0) return c.run.steps;
  const double n = std::round(c.run.strain / (c.run.shear_rate * c.run.dt));
  return n >= 0.0 && n < 9.2e18 ? static_cast<std::uint64_t>(n) : 0;
}

void validate(const ExperimentConfig& config, std::string_view source_name) {
  validate_impl(config, source_name, [](std::string_view) { return 0U; });
}

ExperimentConfig parse_config(std::string_view text, std::string_view source_name, std::span<const LawKey> law_keys) {
  const std::string source(source_name);
  toml::table root;
  try {
    root = toml::parse(text, source_name);
  } catch (const toml::parse_error& e) {
    throw ConfigError(source, "", e.source().begin.line, fmt::format("TOML syntax: {}", e.description()));
  }
  ExperimentConfig c;
  c.law.keys.assign(law_keys.begin(), law_keys.end());
  const std::vector<Field> fields = schema(law_keys);
  std::map<std::string, std::uint32_t, std::less<>> lines;
  std::vector<std::pair<std::string, const toml::node*>> items;
  for (const auto& [table_key, table_node] : root) {
    const std::string table_name(table_key.str());
    const toml::table* table = table_node.as_table();
    if (!table) {
      throw ConfigError(
          source, table_name, line_of(table_node),
          fmt::format("{} (keys belong to tables such as [sample])", unknown_key_message(fields, table_name)));
    }
    if (std::none_of(fields.begin(), fields.end(),
                     [&](const Field& f) { return f.name.substr(0, f.name.find('.')) == table_name; })) {
      throw ConfigError(source, table_name, line_of(table_node),
                        table_name == "law" ? "this program's contact law has no [law] keys (the default law "
                                              "reads [material])"
                                            : "unknown table (expected [sample], [material], [run], [output], "
                                              "[events] or, for a user's law, [law])");
    }
    for (const auto& [key, node] : *table) {
      items.emplace_back(table_name + "." + std::string(key.str()), &node);
    }
  }
  // Unknown keys fail first; known ones are applied in schema order (TOML++ iterates tables
  // alphabetically), so that presets precede restitution_n and run.strain precedes run.steps.
  for (const auto& [name, node] : items) {
    if (!find_field(fields, name)) throw ConfigError(source, name, line_of(*node), unknown_key_message(fields, name));
  }
  auto rank = [&](const std::string& name) { return find_field(fields, name) - fields.data(); };
  std::sort(items.begin(), items.end(), [&](const auto& a, const auto& b) { return rank(a.first) < rank(b.first); });
  for (const auto& [name, node] : items) {
    const Field* f = find_field(fields, name);
    lines[name] = line_of(*node);
    Value v;
    if (auto i = node->value_exact<std::int64_t>()) {
      v = *i;
    } else if (auto d = node->value_exact<double>()) {
      v = *d;
    } else if (auto s = node->value_exact<std::string>()) {
      v = *s;
    } else {
      throw ConfigError(source, name, line_of(*node),
                        fmt::format("expected {}, got a TOML {}",
                                    f->kind == Kind::integer                           ? "an integer"
                                    : f->kind == Kind::choice || f->kind == Kind::text ? "a string"
                                                                                       : "a number",
                                    toml_type_name(*node)));
    }
    try {
      f->set(c, v);
    } catch (const FieldError& e) {
      throw ConfigError(source, name, line_of(*node), e.message);
    }
    if ((name == "material.restitution_n" || name == "material.damping_n") && !lines.contains("material.damping")) {
      mark_damping(c, name);
    }
  }
  resolve(c);
  validate_impl(c, source, [&](std::string_view key) {
    auto it = lines.find(key);
    return it == lines.end() ? 0U : it->second;
  });
  return c;
}

std::string_view default_config_text() {
  static const std::string text =
      "# default experiment of gouge-shear: the calibrated Fig. 4 experiment (docs/calibration.md).\n"
      "# The paper's 16x16 isotropic sample, mu = 0.5, the paper's parameters (Pena, McNamara, Lind &\n"
      "# Herrmann, section 2) with the calibrated damping eps_n = 0.5, sheared at 10x the paper's rate\n"
      "# (still quasi-static: shear_rate * contact time ~ 4e-5) to strain 0.3, so that several avalanches\n"
      "# appear in about a minute; the threshold 2 K0 sits above the baseline of K (1.0-1.5 K0).\n"
      "# The paper's literal rate: --set run.shear_rate=1.25e-5. Units are SI; in 2D a force is per unit\n"
      "# thickness. Every key is described in docs/configuration.md.\n" +
      to_toml(ExperimentConfig{});
  return text;
}

ExperimentConfig load_config(const std::filesystem::path& path, std::span<const LawKey> law_keys) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) {
    throw ConfigError(path.string(), "", 0, "is a directory; expected a TOML configuration file");
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) throw ConfigError(path.string(), "", 0, "cannot open the configuration file for reading");
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad()) throw ConfigError(path.string(), "", 0, "read error");
  ExperimentConfig c = parse_config(text.str(), path.string(), law_keys);
  // a relative sample.file names a file beside the configuration file
  if (const std::filesystem::path file(c.sample.file); !c.sample.file.empty() && file.is_relative()) {
    const std::filesystem::path dir = std::filesystem::absolute(path, ec).parent_path();
    if (ec)
      throw ConfigError(path.string(), "sample.file", 0,
                        fmt::format("cannot resolve {}: {}", c.sample.file, ec.message()));
    c.sample.file = (dir / file).lexically_normal().string();
  }
  return c;
}

void apply_overrides(ExperimentConfig& config, std::span<const std::string> assignments) {
  const std::string source = "--set";
  ExperimentConfig updated = config;
  const std::vector<Field> fields = schema(config.law.keys);
  // As in a file: material.damping is applied before the other keys, and restitution_n or
  // damping_n only mean "explicit" or "rate" when material.damping is not given, so that a preset
  // and a conflicting value are refused whatever their order.
  const auto sets_damping = [](std::string_view a) {
    std::string name(a.substr(0, a.find('=')));
    std::erase_if(name, [](char ch) { return ch == ' ' || ch == '\t'; });
    return name == "material.damping";
  };
  std::vector<std::string_view> ordered(assignments.begin(), assignments.end());
  std::stable_partition(ordered.begin(), ordered.end(), sets_damping);
  const bool damping_given = std::any_of(ordered.begin(), ordered.end(), sets_damping);
  for (const std::string_view assignment : ordered) {
    const auto eq = assignment.find('=');
    if (eq == std::string_view::npos) {
      throw ConfigError(source, std::string(assignment), 0, "expected table.key=value");
    }
    std::string name(assignment.substr(0, eq));
    std::erase_if(name, [](char ch) { return ch == ' ' || ch == '\t'; });
    const Field* f = find_field(fields, name);
    if (!f) throw ConfigError(source, name, 0, unknown_key_message(fields, name));
    try {
      f->set(updated, parse_value_text(assignment.substr(eq + 1), f->kind));
    } catch (const FieldError& e) {
      throw ConfigError(source, name, 0, e.message);
    }
    if (!damping_given && (name == "material.restitution_n" || name == "material.damping_n")) mark_damping(updated, name);
    // a relative sample.file on the command line names a file in the current directory
    if (const std::filesystem::path file(updated.sample.file);
        name == "sample.file" && !updated.sample.file.empty() && file.is_relative()) {
      std::error_code ec;
      updated.sample.file = std::filesystem::absolute(file, ec).lexically_normal().string();
      if (ec)
        throw ConfigError(source, name, 0, fmt::format("cannot make {} absolute: {}", file.string(), ec.message()));
    }
    resolve(updated);
  }
  validate_impl(updated, source, [](std::string_view) { return 0U; });
  config = updated;
}

void apply_override(ExperimentConfig& config, std::string_view assignment) {
  const std::string one(assignment);
  apply_overrides(config, std::span(&one, 1));
}

std::string to_toml(const ExperimentConfig& config) {
  std::string out = fmt::format("# shear experiment, fully resolved ({} steps).\n", total_steps(config));
  std::string_view table;
  const std::vector<Field> fields = schema(config.law.keys);
  for (const Field& f : fields) {
    const std::string_view t = std::string_view(f.name).substr(0, f.name.find('.'));
    if (t != table) {
      out += fmt::format("\n[{}]\n", t);
      table = t;
    }
    const std::string value = f.get(config);
    out += fmt::format("{:<24} = {:<16} # [{}] {}\n", f.name.substr(f.name.find('.') + 1), value, f.unit, f.meaning);
  }
  return out;
}

std::string config_value(const ExperimentConfig& config, std::string_view name) {
  const std::vector<Field> fields = schema(config.law.keys);
  const Field* f = find_field(fields, name);
  if (f == nullptr) throw ConfigError("", std::string(name), 0, unknown_key_message(fields, name));
  return f->get(config);
}

std::string to_json(const ExperimentConfig& config) {
  std::string out = "{";
  std::string_view table;
  const std::vector<Field> fields = schema(config.law.keys);
  for (const Field& f : fields) {
    const std::string_view t = std::string_view(f.name).substr(0, f.name.find('.'));
    if (t != table) {
      out += fmt::format("{}\"{}\": {{", table.empty() ? "" : "}, ", t);
      table = t;
    } else {
      out += ", ";
    }
    out += fmt::format("\"{}\": {}", f.name.substr(f.name.find('.') + 1), f.get(config));
  }
  return out + "}}";
}

std::vector<KeyInfo> config_keys(std::span<const LawKey> law_keys) {
  std::vector<KeyInfo> keys;
  for (const Field& f : schema(law_keys)) keys.push_back({f.name, f.unit, f.meaning});
  return keys;
}

double LawConfig::get(std::string_view name) const {
  for (const LawKey& k : keys) {
    if (k.name == name) return k.value;
  }
  throw std::out_of_range(fmt::format("law.{}: the law declares no such key", name));
}

}  // namespace gouge::experiment
