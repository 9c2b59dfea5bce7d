#pragma once
/// @file
/// The configuration of a shear experiment: the one parameter model of the project.
///
/// Each TOML table is one plain struct, and each struct is the library's own type where one
/// exists: [sample] is sample::SampleOptions (plus the sample file keys, SampleConfig),
/// [material] is gouge::MaterialParameters (the
/// particles' density and the default law), [run] the time stepping and driving, [output] and
/// [events] the experiment's. simulation_parameters() (experiment/experiment.hpp) is the one
/// mapping to a Simulation. A user's law adds its own numeric keys in a [law] table (LawKey).
/// Parsing is driven by a schema (every key typed, documented and range-checked); `--set
/// table.key=value` overrides go through the same schema; to_toml() writes a fully resolved
/// configuration that parses back to the same values. TOML++ stays inside lib/experiment.

#include <gouge/boundary/shear_cell.hpp>
#include <gouge/contact/default_law.hpp>
#include <gouge/io/vtk.hpp>
#include <gouge/sample/sample.hpp>
#include <gouge/sim/parameters.hpp>

#include <cstdint>
#include <filesystem>
#include <optional>
#include <span>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace gouge::experiment {

/// Any problem with a configuration: parse error, unknown key, wrong type, value out of range.
/// `what()` names the source (file name or "--set"), the key, the line when known and what was
/// expected.
class ConfigError : public std::runtime_error {
 public:
  /// Builds the message "SOURCE[:LINE]: KEY: MESSAGE" (LINE omitted when 0, KEY when empty).
  ConfigError(std::string source, std::string key, std::uint32_t line, const std::string& message);
  /// File name, "<embedded default>" or "--set".
  [[nodiscard]] const std::string& source() const noexcept { return source_; }
  /// The offending key as "table.key" (empty for a syntax error).
  [[nodiscard]] const std::string& key() const noexcept { return key_; }
  /// 1-based line in the source, 0 when unknown.
  [[nodiscard]] std::uint32_t line() const noexcept { return line_; }

 private:
  std::string source_;
  std::string key_;
  std::uint32_t line_;
};

/// Corrector coefficient c0 of the Gear scheme: 3/16 (the usual one) or 3/20 (Gear's advice for
/// velocity-dependent forces).
enum class GearC0 { three_sixteenths, three_twentieths };
/// Reference level K0 of the avalanche threshold: the run's quiet baseline (a running quantile
/// of K), or the kinetic energy of the measured steady velocity profile or of the affine profile
/// γ̇(y − y_mid).
enum class K0Method { baseline, profile, affine };
using io::VtkEncoding;  ///< encoding of the VTK XML snapshots (io/vtk.hpp)

/// [sample]: the generator's options, or a sample file written by gouge-sample.
///
/// With `file` empty the sample is sample::generate() of the options. With a file, the sample is
/// the file's (sample::read_sample()) and the generator options are ignored (they stay in
/// config.toml with their values, unused). A relative `file` is resolved when the configuration
/// is read: against the directory of the TOML file (load_config), against the current directory
/// on `--set` (apply_overrides); config.toml records the absolute path. `file_hash` is the FNV-1a
/// 64 hash of the file's bytes as 16 hex digits: resolve_sample_file() fills it in, make_sample()
/// refuses a file whose bytes no longer match it, so a changed file cannot be resumed.
struct SampleConfig : sample::SampleOptions {
  std::string file;       ///< sample file (gouge-sample --out); empty = generate from the options
  std::string file_hash;  ///< FNV-1a 64 of the file's bytes, 16 lowercase hex digits; empty = not yet known

  /// Field-wise equality.
  friend bool operator==(const SampleConfig&, const SampleConfig&) = default;
};

/// [run]: time stepping and driving.
struct RunConfig {
  double dt = default_time_step;            ///< time step Δt (s)
  double shear_rate = default_shear_rate;   ///< γ̇ (1/s)
  double strain = 0.3;                      ///< total strain γ to run (ignored when steps > 0)
  std::uint64_t steps = 0;                  ///< total steps; 0 = derived from strain
  /// Time integrator: velocity Verlet, converged at the default Δt; Gear5 needs Δt ≤ 0.0025 s here
  /// (the time-step rule, integrate/time_step.hpp).
  IntegratorKind integrator = IntegratorKind::verlet;
  GearC0 gear_c0 = GearC0::three_sixteenths;  ///< Gear corrector c0
  WallMode wall_mode = WallMode::symmetric;   ///< wall motion
  double skin = 0.1;                          ///< Verlet-list skin in units of the mean cell size ℓ
  /// Refuse a Δt above the time-step rule's bound (integrate/time_step.hpp); false runs it anyway,
  /// with a warning: for convergence studies that must show what the rule prevents.
  bool check_time_step = true;
  /// The memory a run may need (GB = 10^9 bytes), against which the estimate of 5.3 MB + 4.5 kB
  /// per particle is checked before the run; empty = the machine's physical memory.
  std::optional<double> memory_limit_gb;

  /// Field-wise equality.
  friend bool operator==(const RunConfig&, const RunConfig&) = default;
};

/// [output]: what is written and how often (intervals in steps; 0 = never).
struct OutputConfig {
  /// Steps between rows of timeseries.csv; 0 = auto, resolved when the run starts by
  /// resolve_output() (100, or more for long runs: at most 50,000 rows) and written so into the
  /// run's config.toml. Output only: avalanche detection samples every step.
  std::uint64_t timeseries_every = 0;
  std::uint64_t snapshot_every = 200000;       ///< steps between scheduled VTK snapshots
  std::uint64_t checkpoint_every = 200000;     ///< steps between checkpoints
  std::uint64_t snapshots_before_events = 3;   ///< snapshot just before this many largest events
  VtkEncoding vtk_encoding = VtkEncoding::binary;  ///< VTK data encoding

  /// Field-wise equality.
  friend bool operator==(const OutputConfig&, const OutputConfig&) = default;
};

/// [events]: avalanche detection on the K stream, sampled at every step (docs/shear.md).
struct EventsConfig {
  /// How K0 is obtained: the run's own quiet baseline (a running quantile of K, the default),
  /// or, fixed at strain k0_window, the kinetic energy of the measured mean velocity profile or
  /// of the affine one.
  K0Method k0_method = K0Method::baseline;
  /// An avalanche is K > threshold_factor·K0.
  double threshold_factor = 2.0;
  double min_quiet_gap = 5.0;       ///< runs above threshold closer than this merge (s)
  double baseline_window = 400.0;   ///< W: the baseline is a quantile of K over the last W (s)
  double baseline_quantile = 0.5;   ///< q of that quantile
  double k0_window = 0.005;         ///< "profile"/"affine": strain over which the profile is averaged
  int profile_bins = 0;             ///< y bins of the profile; 0 = one per lattice row
  /// Δγ of the stiffness Δτ/Δγ before an event (the paper's interval, 0.0016).
  double stiffness_window = 0.0016;
  /// End of the loading transient from the packed start: events that start at a smaller strain
  /// are flagged steady = 0 in events.csv.
  double transient_strain = 0.2;

  /// Field-wise equality.
  friend bool operator==(const EventsConfig&, const EventsConfig&) = default;
};

/// One numeric key of a user law's [law] table, with its current value.
struct LawKey {
  std::string name;     ///< key inside [law], e.g. "cohesion" (letters, digits, '_')
  std::string unit;     ///< SI unit, "-" when dimensionless
  std::string meaning;  ///< one line, for --help and config.toml
  double value = 0;     ///< default, then the configured value
  double min = -1e308;  ///< smallest accepted value (closed)
  double max = 1e308;   ///< largest accepted value (closed)

  /// Field-wise equality.
  friend bool operator==(const LawKey&, const LawKey&) = default;
};

/// [law]: the keys a user's law declares (empty for the default law, which reads [material]).
struct LawConfig {
  std::vector<LawKey> keys;  ///< in declaration order

  /// The value of key `name`; throws std::out_of_range naming it when the law has no such key.
  [[nodiscard]] double get(std::string_view name) const;
  /// Field-wise equality.
  friend bool operator==(const LawConfig&, const LawConfig&) = default;
};

/// A complete experiment.
struct ExperimentConfig {
  SampleConfig sample;          ///< [sample]
  MaterialParameters material;  ///< [material]
  RunConfig run;                ///< [run]
  OutputConfig output;          ///< [output]
  EventsConfig events;          ///< [events]
  LawConfig law;                ///< [law]

  /// Field-wise equality (exact for doubles: round trips must be exact).
  friend bool operator==(const ExperimentConfig&, const ExperimentConfig&) = default;
};

/// The time-series cadence "auto" (output.timeseries_every = 0) resolves to: 100 steps, or for a
/// run of more than 5 million steps the multiple of 100 that keeps it to 50,000 rows or fewer.
[[nodiscard]] std::uint64_t auto_timeseries_every(std::uint64_t total_steps) noexcept;
/// Resolves what the configuration leaves to the run (output.timeseries_every = 0), in place.
void resolve_output(ExperimentConfig& config) noexcept;

/// The embedded default experiment as commented TOML: `to_toml(ExperimentConfig{})` under a
/// header, so the member initializers are its one source of truth. It is the calibrated Fig. 4
/// experiment: the paper's 16×16 isotropic sample, μ = 0.5, the paper's parameters with the
/// calibrated damping, at 10× the paper's shear rate to strain 0.3 with the threshold at 2 K0.
[[nodiscard]] std::string_view default_config_text();

/// Parses a TOML text; keys not given keep the defaults of ExperimentConfig, and of `law_keys`
/// for the [law] table (a [law] table is refused when `law_keys` is empty). `source_name` names
/// the text in error messages. Throws ConfigError.
[[nodiscard]] ExperimentConfig parse_config(std::string_view text, std::string_view source_name,
                                            std::span<const LawKey> law_keys = {});

/// Reads and parses a TOML file. Throws ConfigError (also when the file cannot be read or is a
/// directory).
[[nodiscard]] ExperimentConfig load_config(const std::filesystem::path& path, std::span<const LawKey> law_keys = {});

/// Applies overrides "table.key=value" in order (each value typed and range-checked by the
/// schema: integers, numbers, names; quotes around strings are optional), then checks the whole
/// configuration once, so that a cross-key rule sees all of them together. Throws ConfigError
/// with source "--set"; `config` is then unchanged.
void apply_overrides(ExperimentConfig& config, std::span<const std::string> assignments);

/// `apply_overrides` with one assignment.
void apply_override(ExperimentConfig& config, std::string_view assignment);

/// Checks every range rule and cross-key rule of the configuration alone (presets against
/// explicit values, ε_t ≤ 1, a run with steps, ...). The time step is checked where the sample's
/// masses are known, by the one rule of integrate/time_step.hpp (experiment::check()).
/// `source_name` names the configuration in the message. Throws ConfigError.
void validate(const ExperimentConfig& config, std::string_view source_name);

/// The fully resolved configuration as commented TOML (every key, with its unit);
/// `parse_config(to_toml(c), ..., c.law.keys) == c` for every valid c.
[[nodiscard]] std::string to_toml(const ExperimentConfig& config);

/// The value of key `name` ("table.key", a [law] key included) as config.toml writes it: a number
/// in its shortest exact form, a name in double quotes. Throws ConfigError naming the key, with
/// the nearest known key, when there is no such key.
[[nodiscard]] std::string config_value(const ExperimentConfig& config, std::string_view name);

/// The fully resolved configuration as one JSON object {"sample": {...}, ...}.
[[nodiscard]] std::string to_json(const ExperimentConfig& config);

/// The hash that sample.file_hash records: FNV-1a 64 of `bytes` as 16 lowercase hex digits.
[[nodiscard]] std::string sample_file_hash(std::string_view bytes);

/// Records the hash of sample.file in sample.file_hash when it is empty, or checks it when it is
/// set (a configuration copied from a run, or DIR/config.toml on --resume). Nothing to do when
/// sample.file is empty. Throws io::IoError naming the file when it cannot be read or is not a
/// regular file, and when its bytes do not match a recorded hash. The command line calls it once
/// the configuration is complete, before anything is written.
void resolve_sample_file(ExperimentConfig& config);

/// The sample of an experiment: sample::generate(config.sample) when sample.file is empty, else
/// the file parsed and validated as sample::read_sample() does, from the same bytes whose hash is
/// checked against sample.file_hash (when set). Throws io::IoError (unreadable file, hash
/// mismatch), std::runtime_error "FILE:LINE: what" (malformed file) or std::invalid_argument (bad
/// generator options).
[[nodiscard]] sample::Sample make_sample(const ExperimentConfig& config);

/// The memory rule for a sample of `particles` particles: empty when a run fits in
/// run.memory_limit_gb (or, when that is empty, in the machine's physical memory; no limit when
/// that is unknown), else the message (estimate, limit, and the key that raises it).
[[nodiscard]] std::string memory_problem(const ExperimentConfig& config, double particles);

/// Total number of steps: run.steps when > 0, else round(strain / (γ̇ Δt)).
[[nodiscard]] std::uint64_t total_steps(const ExperimentConfig& config) noexcept;

/// Description of one configuration key, for documentation and `--help`.
struct KeyInfo {
  std::string name;     ///< "table.key"
  std::string unit;     ///< SI unit or "-" for dimensionless / names
  std::string meaning;  ///< one line
};

/// Every known key, in table order, with the [law] keys of `law_keys` last.
[[nodiscard]] std::vector<KeyInfo> config_keys(std::span<const LawKey> law_keys = {});

}  // namespace gouge::experiment
