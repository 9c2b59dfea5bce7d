#pragma once
/// @file
/// VTK XML PolyData (.vtp) snapshots of particles and of the contact force network, and the
/// .pvd collection that indexes them in time (ParaView opens the .pvd). Inputs are plain spans,
/// so any particle store can feed them. Files are written atomically.

#include <gouge/geometry/vec.hpp>

#include <cstdint>
#include <filesystem>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace gouge::io {

/// Encoding of the data arrays of a VTK XML file.
enum class VtkEncoding { binary, ascii };

/// One frame of particles. `offsets` has n + 1 entries; polygon i is
/// `vertices[offsets[i] .. offsets[i+1])`, counter-clockwise, in world coordinates. Every other
/// span either has n entries (written as cell data under the name given) or is empty (omitted).
struct ParticleFrame {
  std::span<const Vec2> vertices{};                ///< all polygon vertices, concatenated (m)
  std::span<const std::uint32_t> offsets{};        ///< n + 1 offsets into vertices, from 0
  std::span<const Vec2> velocity{};                ///< "velocity" (m/s)
  std::span<const double> angular_velocity{};      ///< "angular_velocity" ω (rad/s)
  std::span<const double> rotation{};              ///< "rotation": orientation angle (rad)
  std::span<const double> accumulated_rotation{};  ///< "accumulated_rotation" since the start (rad)
  std::span<const Vec2> force{};                   ///< "force": total contact force (N)
  std::span<const double> torque{};                ///< "torque" (N m)
  std::span<const std::int32_t> kind{};            ///< "kind": 0 bulk, 1 bottom wall, 2 top wall
  std::span<const std::int64_t> id{};              ///< "id": stable particle index
};

/// One frame of contacts, each drawn as a line `from → to` (e.g. the two centroids, taken with
/// the minimum image in periodic x). Other spans have one entry per contact or are empty.
struct ContactFrame {
  std::span<const Vec2> from{};                 ///< first end of each line (m)
  std::span<const Vec2> to{};                   ///< second end (m)
  std::span<const Vec2> point{};                ///< "point": where the force acts (m)
  std::span<const Vec2> normal{};               ///< "normal": unit normal, from i into j
  std::span<const double> normal_force{};       ///< "normal_force" f_n (N)
  std::span<const double> tangential_force{};   ///< "tangential_force" f_t (N)
  std::span<const double> deformation{};        ///< "deformation" δ = a/|S| (m)
  std::span<const double> tangential_spring{};  ///< "tangential_spring" ξ (m)
  std::span<const std::uint8_t> sliding{};      ///< "sliding": 1 at the Coulomb limit
  std::span<const std::int64_t> particle_i{};   ///< "particle_i": id of the first particle
  std::span<const std::int64_t> particle_j{};   ///< "particle_j": id of the second particle
  std::span<const double> normal_strain{};      ///< "normal_strain": elastic strain δ/|l| (-), l = to − from
  std::span<const double> tangential_strain{};  ///< "tangential_strain": ξ/|l| (-)
};

/// The .vtp document of a particle frame. Throws std::invalid_argument on inconsistent sizes.
[[nodiscard]] std::string vtp_particles(const ParticleFrame& frame, VtkEncoding encoding);
/// The .vtp document of a contact frame. Throws std::invalid_argument on inconsistent sizes.
[[nodiscard]] std::string vtp_contacts(const ContactFrame& frame, VtkEncoding encoding);

/// Writes vtp_particles() to `path` atomically. Throws IoError.
void write_particles(const std::filesystem::path& path, const ParticleFrame& frame, VtkEncoding encoding);
/// Writes vtp_contacts() to `path` atomically. Throws IoError.
void write_contacts(const std::filesystem::path& path, const ContactFrame& frame, VtkEncoding encoding);

/// One data array of a .vtp file read back, as doubles (components interleaved).
struct VtpArray {
  std::string name;            ///< the Name attribute (empty for the points)
  int components = 1;          ///< NumberOfComponents
  std::vector<double> values;  ///< tuples × components values (integers converted exactly up to 2⁵³)
};

/// A .vtp file read back by read_vtp(): the points, the polygon and line cells and the cell data.
struct VtpData {
  std::string source;                          ///< the file, for messages
  std::vector<Vec2> points;                    ///< x, y of every point (z dropped)
  std::vector<std::size_t> poly_connectivity;  ///< point indices of the polygons, concatenated
  std::vector<std::size_t> poly_offsets;       ///< end of each polygon in poly_connectivity
  std::vector<std::size_t> line_connectivity;  ///< point indices of the lines, concatenated
  std::vector<std::size_t> line_offsets;       ///< end of each line in line_connectivity
  std::vector<VtpArray> cell_data;             ///< the cell arrays, in file order

  /// Number of cells (polygons + lines).
  [[nodiscard]] std::size_t cells() const noexcept { return poly_offsets.size() + line_offsets.size(); }
  /// The cell array `name`, or nullptr.
  [[nodiscard]] const VtpArray* find(std::string_view name) const noexcept;
  /// The cell array `name` with `components` components per cell; throws IoError naming the file,
  /// the array and the arrays it has.
  [[nodiscard]] const VtpArray& cell_array(std::string_view name, int components = 1) const;
  /// The points of polygon `k` (k < poly_offsets.size()).
  [[nodiscard]] std::vector<Vec2> polygon(std::size_t k) const;
};

/// Reads a .vtp file as vtp_particles() and vtp_contacts() write it (ASCII or appended raw data,
/// UInt64 or UInt32 headers, little-endian, uncompressed; Float32/64, Int8–64, UInt8–64 arrays) and
/// checks that offsets, connectivity and cell arrays are consistent. Throws IoError naming the
/// file and what is wrong (not a PolyData file, a compressed or base64 file, truncated data, an
/// index out of range, a cell array of the wrong length).
[[nodiscard]] VtpData read_vtp(const std::filesystem::path& path);

/// One dataset of a .pvd collection.
struct PvdEntry {
  double time = 0.0;  ///< "timestep" attribute (s)
  int part = 0;       ///< "part": 0 particles, 1 contacts by convention
  std::string file;   ///< path relative to the .pvd

  /// Archive visitation (see archive.hpp).
  template <class Archive>
  void serialize(Archive& ar) {
    ar(time, part, file);
  }
  /// Field-wise equality.
  friend bool operator==(const PvdEntry&, const PvdEntry&) = default;
};

/// A .pvd collection file, rewritten atomically on every change.
class PvdIndex {
 public:
  /// An empty collection at `path` (nothing written until add()).
  explicit PvdIndex(std::filesystem::path path);

  /// Reads the collection at `path` written by this class (to resume a run). Throws IoError
  /// naming the file and line when it is not such a file.
  static PvdIndex load(const std::filesystem::path& path);

  /// A collection holding exactly `entries` (e.g. those stored in a checkpoint), written at once.
  /// Throws IoError.
  static PvdIndex restore(std::filesystem::path path, std::vector<PvdEntry> entries);

  /// Appends a dataset and rewrites the file. Throws IoError.
  void add(PvdEntry entry);

  /// Drops the datasets later than `time` (written after the checkpoint a run resumes from) and
  /// rewrites the file.
  void drop_after(double time);

  /// The datasets in order.
  [[nodiscard]] const std::vector<PvdEntry>& entries() const noexcept { return entries_; }

  /// The file text.
  [[nodiscard]] std::string text() const;

 private:
  void write() const;

  std::filesystem::path path_;
  std::vector<PvdEntry> entries_;
};

}  // namespace gouge::io
