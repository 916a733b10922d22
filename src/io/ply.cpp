#include "sweepwatch/io/ply.hpp"

#include <algorithm>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <string>

#include "sweepwatch/core/input_error.hpp"

namespace sweepwatch {
namespace {

#pragma pack(push, 1)
struct PlyVertex {
  float x, y, z;
  std::uint8_t r, g, b;
  float time;
};
#pragma pack(pop)
static_assert(sizeof(PlyVertex) == 19);

// Time colour map without red (red marks collisions): blue → cyan → green → yellow.
void time_colour(double u, std::uint8_t& r, std::uint8_t& g, std::uint8_t& b) {
  u = std::clamp(u, 0.0, 1.0);
  const double rr = u < 0.66 ? 0.0 : (u - 0.66) / 0.34;
  const double gg = u < 0.33 ? u / 0.33 : 1.0;
  const double bb = u < 0.33 ? 1.0 : (u < 0.66 ? 1.0 - (u - 0.33) / 0.33 : 0.0);
  r = static_cast<std::uint8_t>(std::lround(255.0 * rr * 0.9));
  g = static_cast<std::uint8_t>(std::lround(255.0 * gg));
  b = static_cast<std::uint8_t>(std::lround(255.0 * bb));
}

}  // namespace

void write_sweep_ply(const std::filesystem::path& path, const SweptVolume& volume, const std::vector<VoxelKey>* colliding) {
  std::vector<VoxelKey> red;
  if (colliding != nullptr) {
    red = *colliding;
    std::sort(red.begin(), red.end());
  }
  std::vector<PlyVertex> vertices;
  vertices.reserve(volume.voxel_count());
  const double t0 = volume.t_min();
  const double span = std::max(volume.t_max() - t0, 1e-9);
  volume.for_each_voxel([&](VoxelKey key, std::uint32_t head) {
    double t = volume.node(head).interval.t_begin;
    for (std::uint32_t i = head; i != SweptVolume::kNone; i = volume.node(i).next) t = std::min(t, volume.node(i).interval.t_begin);
    const Eigen::Vector3d c = voxel_center(key, volume.spacing());
    PlyVertex v{static_cast<float>(c.x()), static_cast<float>(c.y()), static_cast<float>(c.z()), 0, 0, 0, static_cast<float>(t)};
    if (std::binary_search(red.begin(), red.end(), key)) {
      v.r = 255;
    } else {
      time_colour((t - t0) / span, v.r, v.g, v.b);
    }
    vertices.push_back(v);
  });
  // Deterministic output: voxels in position order. The fields of the packed vertex are
  // misaligned: they are copied into aligned locals, never bound to a reference (std::tie on
  // them was undefined behaviour, issue 16).
  std::sort(vertices.begin(), vertices.end(), [](const PlyVertex& a, const PlyVertex& b) {
    const float ax = a.x, ay = a.y, az = a.z;
    const float bx = b.x, by = b.y, bz = b.z;
    if (ax != bx) return ax < bx;
    if (ay != by) return ay < by;
    return az < bz;
  });
  std::ofstream out(path, std::ios::binary);
  if (!out) throw InputError(path.string(), 0, "", "cannot open for writing");
  out << "ply\nformat binary_little_endian 1.0\ncomment sweepwatch sweep, grid " << volume.spacing()
      << " m; time = start of the earliest occupancy (s); red = collision\n"
      << "element vertex " << vertices.size() << "\n"
      << "property float x\nproperty float y\nproperty float z\n"
      << "property uchar red\nproperty uchar green\nproperty uchar blue\n"
      << "property float time\nend_header\n";
  out.write(reinterpret_cast<const char*>(vertices.data()), static_cast<std::streamsize>(vertices.size() * sizeof(PlyVertex)));
  if (!out) throw InputError(path.string(), 0, "", "write failed");
}

}  // namespace sweepwatch
