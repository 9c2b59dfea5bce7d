#pragma once
/// @file
/// Streaming CSV tables with a fixed column set: the time series and the event catalogue.
///
/// Layout: line 1 holds the column names, line 2 is a comment "# unit,unit,..." (one unit per
/// column), then one row per record, every number with 17 significant digits (exact round trip).
/// pandas reads it with `read_csv(path, comment="#")`.

#include <gouge/io/files.hpp>

#include <array>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <span>
#include <string>
#include <vector>

namespace gouge::io {

/// One column: its name (the header), its unit and what it holds (for docs/io.md and `--help`).
struct Column {
    std::string name;     ///< header name, no comma
    std::string unit;     ///< SI unit, "-" when dimensionless
    std::string meaning;  ///< one line
};

/// Where a CSV file stands: recorded in a checkpoint, given back to CsvWriter::resume.
struct CsvPosition {
    std::uint64_t bytes = 0;  ///< file size after the last complete row
    std::uint64_t rows = 0;   ///< data rows written

    /// Archive visitation (see archive.hpp).
    template <class Archive>
    void serialize(Archive& ar) { ar(bytes, rows); }
    /// Field-wise equality.
    friend bool operator==(const CsvPosition&, const CsvPosition&) = default;
};

/// The columns of timeseries.csv (DESIGN.md §2 names first), in the order of TimeseriesRow.
[[nodiscard]] std::vector<Column> timeseries_columns();
/// The columns of events.csv (DESIGN.md §2 names first), in the order of EventRow.
[[nodiscard]] std::vector<Column> event_columns();

/// One row of timeseries.csv by name; units and meanings in timeseries_columns().
struct TimeseriesRow {
    double time = 0.0;                 ///< t (s)
    double strain = 0.0;               ///< γ
    double kinetic_energy = 0.0;       ///< K (J)
    double k0 = 0.0;                   ///< K0 (J)
    double shear_force = 0.0;          ///< F_s, mean of the walls (N)
    double normal_force = 0.0;         ///< F_n, mean of the walls (N)
    double stored_energy = 0.0;        ///< E_s (J)
    double sliding_fraction = 0.0;     ///< n_s
    std::uint64_t step = 0;            ///< step number
    double rotational_energy = 0.0;    ///< rotational part of K (J)
    double shear_force_bottom = 0.0;   ///< F_s on the bottom wall (N)
    double shear_force_top = 0.0;      ///< F_s on the top wall (N)
    double normal_force_bottom = 0.0;  ///< F_n on the bottom wall (N)
    double normal_force_top = 0.0;     ///< F_n on the top wall (N)
    double friction_ratio = 0.0;       ///< F_s/F_n
    double shear_stress = 0.0;         ///< τ = F_s/L_x (N/m)
    double normal_stress = 0.0;        ///< σ = F_n/L_x (N/m)
    double coordination = 0.0;         ///< contacts per bulk particle
    std::uint64_t contacts = 0;        ///< number of contacts

    /// The values in column order (counts exact up to 2^53).
    [[nodiscard]] std::array<double, 19> values() const noexcept {
        return {time, strain, kinetic_energy, k0, shear_force, normal_force, stored_energy, sliding_fraction,
                static_cast<double>(step), rotational_energy, shear_force_bottom, shear_force_top,
                normal_force_bottom, normal_force_top, friction_ratio, shear_stress, normal_stress, coordination,
                static_cast<double>(contacts)};
    }
};

/// One row of events.csv by name (one avalanche); units and meanings in event_columns().
struct EventRow {
    double start_time = 0.0;               ///< s
    double end_time = 0.0;                 ///< s
    double start_strain = 0.0;             ///< γ at the start
    double duration = 0.0;                 ///< s
    double released_energy = 0.0;          ///< E_r (J)
    double peak_kinetic_energy = 0.0;      ///< largest K (J)
    double end_strain = 0.0;               ///< γ at the end
    double stress_drop = 0.0;              ///< Δτ (N/m)
    double stored_energy_drop = 0.0;       ///< ΔE_s (J)
    double sliding_fraction_before = 0.0;  ///< n_s before the start
    std::uint64_t samples = 0;             ///< time-series samples in the event

    /// The values in column order.
    [[nodiscard]] std::array<double, 11> values() const noexcept {
        return {start_time, end_time, start_strain, duration, released_energy, peak_kinetic_energy, end_strain,
                stress_drop, stored_energy_drop, sliding_fraction_before, static_cast<double>(samples)};
    }
};

/// Appends rows of numbers to a CSV file. Not copyable; the file is closed on destruction.
class CsvWriter {
public:
    /// Creates (or truncates) `path` and writes the two header lines. Throws IoError.
    static CsvWriter create(const std::filesystem::path& path, std::vector<Column> columns);

    /// Reopens `path` written by create() with the same columns, truncates it to `at` (a position
    /// taken from position() before a checkpoint) and appends from there. Throws IoError when the
    /// header differs or the file is shorter than `at`.
    static CsvWriter resume(const std::filesystem::path& path, std::vector<Column> columns, CsvPosition at);

    CsvWriter(CsvWriter&& other) noexcept;
    CsvWriter& operator=(CsvWriter&& other) noexcept;
    CsvWriter(const CsvWriter&) = delete;
    CsvWriter& operator=(const CsvWriter&) = delete;
    ~CsvWriter();

    /// Writes one row; `values.size()` must equal the column count (else std::invalid_argument)
    /// and every value must be finite (else IoError naming the file, row and column).
    void write_row(std::span<const double> values);

    /// Flushes and returns the position after the last row (to store in a checkpoint).
    [[nodiscard]] CsvPosition position();

    /// Flushes the stdio buffer and fsyncs the file. Throws IoError.
    void sync();

    /// The column set.
    [[nodiscard]] const std::vector<Column>& columns() const noexcept { return columns_; }
    /// The file.
    [[nodiscard]] const std::filesystem::path& path() const noexcept { return path_; }

private:
    CsvWriter(std::filesystem::path path, std::vector<Column> columns, std::FILE* file, CsvPosition at);
    void flush();

    std::filesystem::path path_;
    std::vector<Column> columns_;
    std::FILE* file_ = nullptr;
    CsvPosition position_;
    std::string line_;  ///< reused row buffer: no allocation per row once warmed up
};

/// The two header lines (names, then "# units") that CsvWriter writes for `columns`.
[[nodiscard]] std::string csv_header(std::span<const Column> columns);

}  // namespace gouge::io
