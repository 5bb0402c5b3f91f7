// One frame of a run as written to disk: the particle state in id order plus the tray's
// phase. Stored as an H5MD file (de Buyl et al., Comput. Phys. Commun. 185, 1546, 2014)
// so that h5py, VMD and MDAnalysis read it; one file per snapshot, written atomically.
#pragma once

#include <cstdint>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

#include "shakebox/core/box.hpp"

namespace shakebox::io {

struct Snapshot {
  std::int64_t step = 0;
  double time = 0.0;                 // [s]
  core::Box box;
  double tray_displacement = 0.0;    // x offset of floor and side walls, A sin(omega t + phase) [m]
  double tray_velocity = 0.0;        // [m/s]
  std::vector<std::int64_t> id;
  std::vector<double> radius;        // [m]
  std::vector<double> x, y, z;       // [m]
  std::vector<double> vx, vy, vz;    // [m/s]
  std::vector<double> wx, wy, wz;    // [rad/s]

  [[nodiscard]] std::size_t size() const noexcept { return x.size(); }
};

// A snapshot that is missing, truncated or not a shakebox H5MD file.
class SnapshotError : public std::runtime_error {
 public:
  SnapshotError(const std::filesystem::path& file, const std::string& what)
      : std::runtime_error(file.string() + ": " + what), file_(file) {}
  [[nodiscard]] const std::filesystem::path& file() const noexcept { return file_; }

 private:
  std::filesystem::path file_;
};

// H5MD layout: /h5md (version 1.1, author, creator), /particles/all/box (dimension,
// boundary, edges), /particles/all/{position,velocity,angular_velocity}/{step,time,value}
// with value of shape (1, N, 3), /particles/all/id/value (1, N), /particles/all/radius
// (N, fixed in time), /observables/tray_displacement and tray_velocity.
void write_h5md(const std::filesystem::path& file, const Snapshot& snapshot);
[[nodiscard]] Snapshot read_h5md(const std::filesystem::path& file);

// ParaView: one PolyData file per snapshot (points with radius, id, velocity, angular
// velocity) and a .pvd collection that lists them with their times.
void write_vtp(const std::filesystem::path& file, const Snapshot& snapshot);
struct PvdEntry {
  double time;
  std::string file;  // relative to the .pvd
};
void write_pvd(const std::filesystem::path& file, const std::vector<PvdEntry>& entries);

}  // namespace shakebox::io
