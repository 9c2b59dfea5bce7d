#pragma once
/// @file
/// Reading a run directory back for analysis: its CSV tables (timeseries.csv, events.csv), the
/// keys of config.toml that describe the experiment, and the VTK snapshots kept before the largest
/// events. Files are read when first asked for; every problem is a stats::InputError naming the
/// file (and the column, key or line).

#include <gouge/experiment/run_directory.hpp>
#include <gouge/stats/table.hpp>

#include <cstdint>
#include <filesystem>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace gouge::experiment {

/// The keys of a run's config.toml that tell experiments apart (labels of figures) and give the
/// scales (cell width, shear rate).
struct RunInfo {
  std::int64_t nx = 0, ny = 0;  ///< lattice cells across and up
  double spacing = 0;           ///< lattice spacing ℓ (m); the cell is nx ℓ wide
  double lambda = 1;            ///< target mean aspect ratio λ
  std::string orientation;      ///< "H", "V" or an angle in degrees, as written
  std::int64_t seed = 0;        ///< seed of the sample
  double friction = 0;          ///< Coulomb friction μ
  double shear_rate = 0;        ///< γ̇ (1/s)
  double dt = 0;                ///< time step (s)
  double threshold_factor = 0;  ///< events.threshold_factor: an avalanche is K > factor × K0 (NaN when absent)

  /// Width of the periodic cell, nx ℓ (m).
  [[nodiscard]] double width() const noexcept { return static_cast<double>(nx) * spacing; }
  /// "16×16, λ = 2.3 H, μ = 0.5, seed 1" (λ = 1 without the orientation).
  [[nodiscard]] std::string label() const;
};

/// Short labels that tell the runs apart: only the parts of RunInfo::label() (size, λ with its
/// orientation, μ, seed) that differ between the runs, or "λ = …, μ = …" when they all agree.
[[nodiscard]] std::vector<std::string> distinguishing_labels(std::span<const RunInfo> runs);

/// A VTK snapshot pair that gouge-shear kept just before an event.
struct EventSnapshot {
  std::uint64_t event = 0;               ///< row of the event in events.csv (0-based)
  double time = 0;                       ///< time of the snapshot (s), from events.pvd (NaN if not listed)
  std::filesystem::path particles;       ///< snapshots/before_event_NNNNNN_particles.vtp
  std::filesystem::path contacts;        ///< snapshots/before_event_NNNNNN_contacts.vtp
};

/// A run directory opened for reading.
class RunReader {
 public:
  /// Throws stats::InputError when `dir` is not a directory.
  explicit RunReader(const std::filesystem::path& dir);

  /// The file names of the run.
  [[nodiscard]] const RunPaths& paths() const noexcept { return paths_; }
  /// timeseries.csv (read on first use). Throws stats::InputError naming the file.
  [[nodiscard]] const stats::Table& timeseries() const;
  /// events.csv (read on first use); a run without events gives a table without rows.
  [[nodiscard]] const stats::Table& events() const;
  /// The keys of config.toml (read on first use); a missing file or key is an InputError naming it.
  [[nodiscard]] const RunInfo& info() const;
  /// The snapshot pairs in snapshots/ kept before events (both files present), by event row;
  /// times from events.pvd when it lists them.
  [[nodiscard]] std::vector<EventSnapshot> event_snapshots() const;

 private:
  RunPaths paths_;
  mutable std::shared_ptr<const stats::Table> timeseries_, events_;
  mutable std::shared_ptr<const RunInfo> info_;
};

/// Whether the table has a column of that name.
[[nodiscard]] bool has_column(const stats::Table& table, std::string_view name) noexcept;

/// Linear interpolation of y(x) at `at` over increasing x; NaN outside [x.front(), x.back()] or
/// when the spans are empty or of different sizes.
[[nodiscard]] double interpolate(std::span<const double> x, std::span<const double> y, double at) noexcept;

/// The stiffness Δτ/Δγ just before an event: (τ(t) − τ(t − Δγ/γ̇)) / (γ(t) − γ(t − Δγ/γ̇)) with
/// τ and γ interpolated linearly in time on the samples (time increasing); NaN when the window
/// starts before the first sample or the strain does not change. Units of τ per unit strain.
[[nodiscard]] double stiffness_before(std::span<const double> time, std::span<const double> strain,
                                      std::span<const double> stress, double t, double dgamma,
                                      double shear_rate) noexcept;

}  // namespace gouge::experiment
