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
};

/// The .vtp document of a particle frame. Throws std::invalid_argument on inconsistent sizes.
[[nodiscard]] std::string vtp_particles(const ParticleFrame& frame, VtkEncoding encoding);
/// The .vtp document of a contact frame. Throws std::invalid_argument on inconsistent sizes.
[[nodiscard]] std::string vtp_contacts(const ContactFrame& frame, VtkEncoding encoding);

/// Writes vtp_particles() to `path` atomically. Throws IoError.
void write_particles(const std::filesystem::path& path, const ParticleFrame& frame, VtkEncoding encoding);
/// Writes vtp_contacts() to `path` atomically. Throws IoError.
void write_contacts(const std::filesystem::path& path, const ContactFrame& frame, VtkEncoding encoding);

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
