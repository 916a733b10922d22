#pragma once
// Helpers of the tests: where the real recordings are, temporary folders, file writing.

#include <unistd.h>

#include <atomic>
#include <filesystem>
#include <fstream>
#include <string>

#include <gtest/gtest.h>

#include "sweepwatch/io/bvh.hpp"
#include "sweepwatch/sim/tracker_simulator.hpp"
#include "sweepwatch/skeleton/skeleton_frame.hpp"

namespace sweepwatch::test {

/// The shared clock's time of the first robot state in the live monitor's tests.
inline constexpr double kEpoch = 1766570000.0;

/// A file of the repository's data/ (the real recordings, data/README.md). Fails the test when it
/// is absent: tests that need real data must not pass without it.
inline std::filesystem::path data_file(const std::string& relative) {
  const std::filesystem::path p = std::filesystem::path(SWEEPWATCH_DATA_DIR) / relative;
  EXPECT_TRUE(std::filesystem::exists(p)) << "real data missing: " << p;
  return p;
}

/// A fresh, empty folder under the system temp dir, removed when the object dies.
class TempDir {
 public:
  TempDir() {
    static std::atomic<int> counter{0};
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    path_ = std::filesystem::temp_directory_path() /
            ("sweepwatch-test-" + std::string(info ? info->name() : "x") + "-" + std::to_string(::getpid()) + "-" +
             std::to_string(counter++));
    std::filesystem::remove_all(path_);
    std::filesystem::create_directories(path_);
  }
  ~TempDir() { std::filesystem::remove_all(path_); }
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;
  [[nodiscard]] std::filesystem::path operator/(const std::string& name) const { return path_ / name; }
  [[nodiscard]] const std::filesystem::path& path() const { return path_; }

 private:
  std::filesystem::path path_;
};

inline void write_file(const std::filesystem::path& p, const std::string& content) {
  std::ofstream out(p, std::ios::binary);
  out << content;
}

inline std::string read_file(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

/// The real CMU walk (07_01), all 18 joints, in metres, Z up.
// A scenario file's text: the CMU walk at 27 Hz beside a UR5 holding still for 2 s, with
// `human_extra` spliced in as the human section's last lines and `monitor_block` at the end.
inline std::string walk_beside_still_ur5(const std::string& human_extra, const std::string& monitor_block) {
  return "sweepwatch_scenario: 1\n"
         "human:\n"
         "  source: " + data_file("mocap/cmu/07_01.bvh").string() + "\n"
         "  camera_rate: 27\n"
         + human_extra +
         "robot:\n"
         "  model: ur5\n"
         "  base: {xyz: [1.5, 0.0, 0.8]}\n"
         "  tasks:\n"
         "    - hold: [0, -1.57, 0, -1.57, 0, 0]\n"
         "      duration: 2\n"
         + monitor_block;
}

inline const Recording& cmu_walk() {
  static const Recording r = read_bvh(data_file("mocap/cmu/07_01.bvh"));
  return r;
}

/// A simulated camera with Gaussian noise only (no occlusion, dropout or wild points), its noise
/// `scale` times the simulator's default, its first frame `offset_s` after the clip's start.
inline TrackerModel plain_camera(std::uint32_t id, double scale, std::uint64_t seed, double offset_s = 0.0) {
  TrackerModel m;
  m.camera_id = id;
  m.seed = seed;
  m.start_offset_s = offset_s;
  m.occlusion = false;
  m.dropout_probability = 0.0;
  m.noise_torso_m *= scale;
  m.noise_limb_m *= scale;
  m.noise_extremity_m *= scale;
  return m;
}

}  // namespace sweepwatch::test
