#pragma once
/// @file
/// The experiment configuration of gouge-shear: plain structs, TOML parsing with a schema
/// (every key typed, documented and checked), `--set table.key=value` overrides and a fully
/// resolved TOML writer that round-trips. TOML++ stays inside lib/io.

#include <gouge/sim/parameters.hpp>

#include <cstdint>
#include <filesystem>
#include <optional>
#include <span>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace gouge::io {

/// Restitution coefficient ε_n of the paper read literally (section 2 of the paper).
inline constexpr double paper_restitution_n = 0.9875;
/// Calibrated default ε_n: the paper's Fig. 4 (quiet baseline, bursts above K0) appears with it;
/// see reference/model-notes.md. Provisional until the calibration study is in docs/.
inline constexpr double calibrated_restitution_n = 0.5;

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

// The time integrator and the wall motion are the simulation's own enums, gouge::IntegratorKind
// (sim/parameters.hpp) and gouge::WallMode (boundary/shear_cell.hpp).
/// Corrector coefficient c0 of the Gear scheme: 3/16 (the usual one) or 3/20 (Gear's advice for
/// velocity-dependent forces).
enum class GearC0 { three_sixteenths, three_twentieths };
/// Damping preset: the calibrated ε_n, the paper's literal ε_n, an explicit ε_n, or the rate ν_n
/// given directly.
enum class Damping { calibrated, paper_literal, explicit_value, rate };
/// Reference level K0 of the avalanche threshold: measured steady velocity profile, or the
/// affine profile γ̇(y − y_mid).
enum class K0Method { profile, affine };
/// Encoding of the VTK XML snapshots.
enum class VtkEncoding { binary, ascii };

/// [sample]: the Voronoi sample.
struct SampleConfig {
    int nx = 16;               ///< cells across (periodic x), ≥ 3
    int ny = 16;               ///< cells up, wall rows included, ≥ 3
    double spacing = 1.0;      ///< lattice spacing ℓ (m)
    double lambda = 1.0;       ///< target mean aspect ratio ⟨λ⟩ (1 = isotropic, unstretched)
    double orientation = 0.0;  ///< direction of the long axes (degrees from x; "H" = 0, "V" = 90)
    std::uint64_t seed = 1;    ///< seed of the lattice jitter (std::mt19937_64), < 2^63
    double shrink = 1.0;       ///< scale of each cell about its centroid, (0, 1]; 1 = packed start

    /// Field-wise equality.
    friend bool operator==(const SampleConfig&, const SampleConfig&) = default;
};

/// [material]: particles and the contact law.
struct MaterialConfig {
    double density = 10.0;                ///< areal density ρ (kg/m²)
    double kn = 400.0;                    ///< normal stiffness k_n (N/m)
    double kt_over_kn = 1.0 / 3.0;        ///< k_t/k_n
    double friction = 0.5;                ///< Coulomb coefficient μ, ≥ 0
    Damping damping = Damping::calibrated;   ///< where the normal damping comes from
    double restitution_n = calibrated_restitution_n;  ///< ε_n, (0, 1]; the preset's value for calibrated / paper_literal; unused for rate
    double damping_n = 0.0;               ///< ν_n (1/s) when damping is rate, else 0
    /// ε_t/ε_n; empty ("derived"): ν_t = ν_n k_t/k_n, the paper's rule, which gives ≈ 1.0053 at ε_n = 0.9875.
    std::optional<double> restitution_t_over_n;

    /// Field-wise equality.
    friend bool operator==(const MaterialConfig&, const MaterialConfig&) = default;
};

/// [run]: time stepping and driving.
struct RunConfig {
    double dt = 0.005;                         ///< time step Δt (s)
    /// γ̇ (1/s): 10× the paper's 1.25e-5, still quasi-static (γ̇ · contact time ≈ 4e-5), so that
    /// the default run shows several avalanches in about a minute (docs/calibration.md).
    double shear_rate = 1.25e-4;
    double strain = 0.3;                       ///< total strain γ to run (ignored when steps > 0)
    std::uint64_t steps = 0;                   ///< total steps; 0 = derived from strain
    IntegratorKind integrator = IntegratorKind::gear5; ///< time integrator
    GearC0 gear_c0 = GearC0::three_sixteenths; ///< Gear corrector c0
    WallMode wall_mode = WallMode::symmetric;  ///< wall motion
    double skin = 0.1;                         ///< Verlet-list skin in units of the mean cell size ℓ

    /// Field-wise equality.
    friend bool operator==(const RunConfig&, const RunConfig&) = default;
};

/// [output]: what is written and how often (intervals in steps; 0 = never).
struct OutputConfig {
    std::uint64_t timeseries_every = 100;      ///< steps between rows of timeseries.csv, ≥ 1
    std::uint64_t snapshot_every = 200000;     ///< steps between scheduled VTK snapshots
    std::uint64_t checkpoint_every = 200000;   ///< steps between checkpoints
    std::uint64_t snapshots_before_events = 3; ///< snapshot just before this many largest events
    VtkEncoding vtk_encoding = VtkEncoding::binary; ///< VTK data encoding

    /// Field-wise equality.
    friend bool operator==(const OutputConfig&, const OutputConfig&) = default;
};

/// [events]: avalanche detection on the K stream.
struct EventsConfig {
    K0Method k0_method = K0Method::profile; ///< how K0 is obtained
    /// An avalanche is K > threshold_factor·K0; 2 sits above the baseline of K of the soft
    /// particles (1.0-1.5 K0, docs/calibration.md).
    double threshold_factor = 2.0;
    double min_quiet_gap = 5.0;             ///< runs above threshold closer than this merge (s)
    double k0_window = 0.005;               ///< strain over which the velocity profile is averaged
    int profile_bins = 0;                   ///< y bins of the profile; 0 = one per lattice row

    /// Field-wise equality.
    friend bool operator==(const EventsConfig&, const EventsConfig&) = default;
};

/// A complete gouge-shear experiment.
struct ExperimentConfig {
    SampleConfig sample;     ///< [sample]
    MaterialConfig material; ///< [material]
    RunConfig run;           ///< [run]
    OutputConfig output;     ///< [output]
    EventsConfig events;     ///< [events]

    /// Field-wise equality (exact for doubles: round trips must be exact).
    friend bool operator==(const ExperimentConfig&, const ExperimentConfig&) = default;
};

/// The embedded default experiment as commented TOML: `to_toml(ExperimentConfig{})` under a
/// header, so the member initializers above are its one source of truth. It is the calibrated
/// Fig. 4 experiment: the paper's 16×16 isotropic sample, μ = 0.5, the paper's parameters with
/// the calibrated damping, at 10× the paper's shear rate to strain 0.3 (480,000 steps, about a
/// minute) with the threshold at 2 K0.
[[nodiscard]] std::string_view default_config_text();

/// Parses a TOML text; keys not given keep the defaults of ExperimentConfig. `source_name`
/// names the text in error messages. Throws ConfigError.
[[nodiscard]] ExperimentConfig parse_config(std::string_view text, std::string_view source_name);

/// Reads and parses a TOML file. Throws ConfigError (also when the file cannot be read).
[[nodiscard]] ExperimentConfig load_config(const std::filesystem::path& path);

/// Applies overrides "table.key=value" in order (each value typed and range-checked by the
/// schema: integers, numbers, names; quotes around strings are optional), then checks the whole
/// configuration once, so that a cross-key rule sees all of them together (e.g. a high
/// run.shear_rate with the run.steps that follows it). Throws ConfigError with source "--set";
/// `config` is then unchanged.
void apply_overrides(ExperimentConfig& config, std::span<const std::string> assignments);

/// `apply_overrides` with one assignment.
void apply_override(ExperimentConfig& config, std::string_view assignment);

/// Checks every range rule and cross-key rule (ε_t ≤ 1, Δt against the contact time of a
/// mean pair, ...). `source_name` names the configuration in the message. Throws ConfigError.
void validate(const ExperimentConfig& config, std::string_view source_name);

/// The fully resolved configuration as commented TOML (every key, with its unit);
/// `parse_config(to_toml(c), ...) == c` for every valid c.
[[nodiscard]] std::string to_toml(const ExperimentConfig& config);

/// The fully resolved configuration as one JSON object {"sample": {...}, ...}.
[[nodiscard]] std::string to_json(const ExperimentConfig& config);

/// Total number of steps: run.steps when > 0, else round(strain / (γ̇ Δt)).
[[nodiscard]] std::uint64_t total_steps(const ExperimentConfig& config) noexcept;

/// Description of one configuration key, for documentation and `--help`.
struct KeyInfo {
    std::string_view name;     ///< "table.key"
    std::string_view unit;     ///< SI unit or "-" for dimensionless / names
    std::string_view meaning;  ///< one line
};

/// Every known key, in table order.
[[nodiscard]] std::vector<KeyInfo> config_keys();

}  // namespace gouge::io
