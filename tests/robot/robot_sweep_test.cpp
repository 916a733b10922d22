#include "sweepwatch/robot/robot_sweep.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cstring>
#include <limits>
#include <random>
#include <tuple>
#include <utility>
#include <set>

#include "sweepwatch/collision/segment_distance.hpp"
#include "sweepwatch/core/input_error.hpp"
#include "sweepwatch/io/ply.hpp"
#include "sweepwatch/robot/robot_sweep_cache.hpp"
#include "robot_oracle.hpp"
#include "sanitized_scale.hpp"
#include "test_support.hpp"
#include "sequenced_draws.hpp"

namespace sweepwatch {
namespace {

const JointVector kPose = (JointVector() << 0.4, -1.3, 1.2, -0.6, 1.2, 0.3).finished();

// Tolerances of the solid, as of §3.5's patch samples: a point lies within half a voxel
// diagonal of its voxel's centre, and within one step (a grid spacing) of where the pose that
// stands for its time puts the links (the sub-sample tolerance); between two logged waypoints
// the joints move linearly and the links along a slight curve (well under 1 mm).
constexpr double kHalfDiagonal10mm_m = 0.5 * 1.7320508075688772 * 0.01;
constexpr double kStep10mm_m = 0.01;
constexpr double kBetweenWaypoints_m = 1e-3;
constexpr double kSolidTolerance10mm_m = kHalfDiagonal10mm_m + kStep10mm_m + kBetweenWaypoints_m;

TEST(RobotSolid, EveryPointInsideALinkCapsuleLiesInAVoxelOccupiedThen) {
  // Brute force against the capsules: random times over a real task, random points inside a
  // random link's margin-grown capsule at that time (forward kinematics, segment distance); each
  // must lie in (within half a voxel diagonal of) a voxel whose interval contains the time, and
  // where the tolerance cannot reach the surface, in its own voxel. A surface sweep fails this for every
  // point deeper than a voxel or two under the surface of a link moving slower than ~0.2 m/s.
  const double h = 0.01;
  const RobotModel ur = test::margin_grown_ur5();
  const RobotTask task = test::movement_no1(100.0, 12.0);
  SweptVolume v(h, 0.1);
  ASSERT_EQ(sweep_robot_task(RobotCapsules(ur), task, {}, v), SweepStatus::Ok);
  std::mt19937 rng(12);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  int checked = 0, deep = 0;
  for (int n = 0; n < 3000; ++n) {
    const double tau = task.trajectory.start() + u(rng) * task.trajectory.duration();
    RobotPose pose;
    forward_kinematics(ur, task.trajectory.at(tau), pose);
    const std::size_t body = std::min<std::size_t>(kRobotDof - 1, static_cast<std::size_t>(u(rng) * kRobotDof));
    const auto& path = ur.link_paths[body];
    const std::size_t s = std::min(path.size() - 2, static_cast<std::size_t>(u(rng) * static_cast<double>(path.size() - 1)));
    const double r = ur.link_radius_m[body];
    Eigen::Vector3d offset;
    do offset = (2.0 * test::draw3(u, rng) - Eigen::Vector3d::Ones()) * r;
    while (offset.norm() > r);
    const Eigen::Vector3d p = pose.body[body] * (path[s] + u(rng) * (path[s + 1] - path[s])) + offset;
    const double d = test::distance_to_link_axis(ur, pose, body, p);
    ASSERT_LE(d, r + 1e-12);  // the oracle's own check: p is inside the capsule
    const double t = task.start_time_s + (tau - task.trajectory.start());
    ASSERT_TRUE(test::occupied_near(v, p, t, kSolidTolerance10mm_m))
        << "link " << body + 1 << " at t=" << t << ", " << d << " m from its axis (radius " << r << ")";
    if (d < r - kSolidTolerance10mm_m) {
      ASSERT_TRUE(test::occupied_near(v, p, t, 0.0)) << "link " << body + 1 << " at t=" << t << ", " << d << " m from its axis";
    }
    ++checked;
    deep += d < r - 0.03 ? 1 : 0;
  }
  EXPECT_EQ(checked, 3000);
  EXPECT_GT(deep, 300);
}

TEST(RobotSolid, AHeldPoseFillsItsCapsulesForTheWholeHold) {
  // Every voxel whose centre lies inside a capsule is occupied for the whole hold, in one
  // interval, and no other voxel.
  const double h = 0.01;
  const RobotModel ur = test::margin_grown_ur5();
  RobotTask task;
  task.trajectory.t = {0.0, 0.5, 2.0};
  task.trajectory.q = {kPose, kPose, kPose};
  task.start_time_s = 50.0;
  SweptVolume v(h, 0.1);
  ASSERT_EQ(sweep_robot_task(RobotCapsules(ur), task, {}, v), SweepStatus::Ok);
  RobotPose pose;
  forward_kinematics(ur, kPose, pose);
  v.for_each_voxel([&](VoxelKey key, std::uint32_t head) {
    const OccupancyInterval& iv = v.node(head).interval;
    ASSERT_EQ(v.node(head).next, SweptVolume::kNone);
    ASSERT_EQ(iv.t_begin, 50.0);
    ASSERT_EQ(iv.t_end, 52.0);
    ASSERT_LE(test::distance_to_link_axis(ur, pose, iv.label, voxel_center(key, h)), ur.link_radius_m[iv.label] + 1e-9);
  });
  std::size_t inside = 0;
  for (std::size_t body = 0; body < kRobotDof; ++body) {
    const double r = ur.link_radius_m[body];
    for (std::size_t s = 0; s + 1 < ur.link_paths[body].size(); ++s) {
      const Eigen::Vector3d a = pose.body[body] * ur.link_paths[body][s];
      const Eigen::Vector3d b = pose.body[body] * ur.link_paths[body][s + 1];
      const Eigen::Vector3i lo = ((a.cwiseMin(b).array() - r) / h).floor().cast<int>();
      const Eigen::Vector3i hi = ((a.cwiseMax(b).array() + r) / h).floor().cast<int>();
      for (int x = lo.x(); x <= hi.x(); ++x)
        for (int y = lo.y(); y <= hi.y(); ++y)
          for (int z = lo.z(); z <= hi.z(); ++z) {
            const VoxelKey k = pack_voxel(x, y, z);
            const Eigen::Vector3d c = voxel_center(k, h);
            if (segment_distance(c, c, a, b) > r) continue;
            ++inside;
            const auto head = v.first(k);
            ASSERT_NE(head, SweptVolume::kNone) << "link " << body + 1 << " voxel " << c.transpose();
            ASSERT_EQ(v.node(head).interval.t_begin, 50.0);
            ASSERT_EQ(v.node(head).interval.t_end, 52.0);
          }
    }
  }
  EXPECT_GT(inside, 20000U);
}

TEST(RobotSolid, ASlowlyMovingLinksInteriorIsOccupiedWithoutAGap) {
  // The base turns 0.02 rad in 20 s (the upper arm's far end moves under 1 mm/s), logged at
  // 125 Hz. A voxel whose centre stays inside a link the whole time is occupied in one interval
  // over all of it; one whose centre the link reaches or leaves holds one interval, no gap
  // between a front and a back surface, overlapping the time it is inside.
  const double h = 0.01;
  const RobotModel ur = test::margin_grown_ur5();
  RobotTask task;
  task.start_time_s = 10.0;
  for (int i = 0; i <= 2500; ++i) {
    task.trajectory.t.push_back(0.008 * i);
    JointVector q = kPose;
    q[0] += 0.02 * i / 2500.0;
    task.trajectory.q.push_back(q);
  }
  SweptVolume v(h, 0.1);
  RobotSweepStats stats;
  ASSERT_EQ(sweep_robot_task(RobotCapsules(ur), task, {}, v, &stats), SweepStatus::Ok);
  EXPECT_LT(stats.poses_swept, 10U);  // waypoints that move the robot less than a voxel are skipped
  RobotPose middle;
  forward_kinematics(ur, task.trajectory.at(10.0), middle);
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  int always = 0, partly = 0;
  const int voxels = test::scaled(400, 150);
  for (int n = 0; n < voxels; ++n) {
    const std::size_t body = 1 + n % 2;  // upper arm and forearm, the long links
    const double r = ur.link_radius_m[body];
    VoxelKey key = 0;
    ASSERT_TRUE(voxel_of(middle.body[body] * (0.5 * ur.link_paths[body].back()) + test::draw3(u, rng) * r, h, key));
    const Eigen::Vector3d c = voxel_center(key, h);
    // When the centre is inside, sampled every 4 ms (the oracle).
    double first = -1.0, last = -1.0;
    bool one_span = true;
    for (int step = 0; step <= 5000; ++step) {
      const double tau = 0.004 * step;
      RobotPose pose;
      forward_kinematics(ur, task.trajectory.at(tau), pose);
      if (test::distance_to_link_axis(ur, pose, body, c) > r) continue;
      if (first < 0.0) first = tau;
      one_span = one_span && (last < 0.0 || tau - last < 0.005);
      last = tau;
    }
    if (first < 0.0 || !one_span) continue;
    const auto head = v.first(key);
    ASSERT_NE(head, SweptVolume::kNone);
    ASSERT_EQ(v.node(head).next, SweptVolume::kNone) << "link " << body + 1 << ": a gap while inside during [" << 10.0 + first
                                                     << ", " << 10.0 + last << "] s";
    const OccupancyInterval& iv = v.node(head).interval;
    if (first == 0.0 && last >= 20.0 - 1e-9) {
      ++always;
      EXPECT_EQ(iv.t_begin, 10.0);
      EXPECT_EQ(iv.t_end, 30.0);
    } else {
      ++partly;
      EXPECT_TRUE(iv.t_begin <= 10.0 + last && iv.t_end >= 10.0 + first);
    }
  }
  EXPECT_GT(always, voxels / 4);
  EXPECT_GT(partly, 0);
}

RobotTask real_task(double start) { return test::movement_no1(start, std::numeric_limits<double>::infinity()); }

TEST(RobotSweep, RealTrajectoryTimesAreOnTheMonitorsClock) {
  const double h = 0.02;
  const RobotTask task = real_task(1000.0);
  SweptVolume v(h);
  RobotSweepStats stats;
  ASSERT_EQ(sweep_robot_task(RobotCapsules(ur5()), task, {}, v, &stats), SweepStatus::Ok);
  EXPECT_EQ(stats.waypoints, task.trajectory.t.size());
  EXPECT_LT(stats.poses_swept, stats.waypoints);
  EXPECT_NEAR(v.t_min(), 1000.0, 1e-9);
  EXPECT_NEAR(v.t_max(), 1000.0 + task.trajectory.duration(), 1e-9);
  std::set<std::uint32_t> links;
  v.for_each_voxel([&](VoxelKey, std::uint32_t head) { links.insert(v.node(head).interval.label); });
  EXPECT_EQ(links.size(), kRobotDof);
}

TEST(RobotSweep, TheTileWorkersGiveTheOneThreadVolumeIntervalForInterval) {
  // At 5 mm the real task's box spans several 64-voxel tiles; one, two and five workers. Their
  // caches are the same file, byte for byte (the volume's voxels in the same order too).
  const double h = 0.005;
  const RobotTask task = test::movement_no1(0.0, 3.0);
  const RobotSweepKey key = robot_sweep_key(ur5(), task, h, 0.1);
  test::TempDir dir;
  std::vector<std::string> caches;
  std::vector<std::vector<std::pair<VoxelKey, OccupancyInterval>>> volumes;
  for (const unsigned threads : {1U, 2U, 5U}) {
    SweptVolume v(h, 0.1);
    RobotSweepOptions o;
    o.threads = threads;
    ASSERT_EQ(sweep_robot_task(RobotCapsules(ur5()), task, o, v), SweepStatus::Ok);
    Eigen::Vector3i lo, hi;
    ASSERT_TRUE(v.bounds(lo, hi));
    ASSERT_GT((hi - lo).maxCoeff(), 64) << "one tile: nothing to share among workers";
    save_robot_sweep(dir / "s.bin", key, v);
    caches.push_back(test::read_file(dir / "s.bin"));
    auto& listed = volumes.emplace_back();
    v.for_each_voxel([&](VoxelKey k, std::uint32_t head) {
      for (std::uint32_t n = head; n != SweptVolume::kNone; n = v.node(n).next) listed.emplace_back(k, v.node(n).interval);
    });
    std::sort(listed.begin(), listed.end(), [](const auto& a, const auto& b) {
      return std::tie(a.first, a.second.t_begin, a.second.t_end, a.second.label) < std::tie(b.first, b.second.t_begin, b.second.t_end, b.second.label);
    });
  }
  ASSERT_GT(volumes[0].size(), 10000U);
  ASSERT_GT(caches[0].size(), volumes[0].size() * sizeof(OccupancyInterval));
  for (std::size_t w = 1; w < caches.size(); ++w) EXPECT_TRUE(caches[w] == caches[0]) << "the cache of worker count " << w << " differs";
  for (std::size_t w = 1; w < volumes.size(); ++w) {
    ASSERT_EQ(volumes[w].size(), volumes[0].size());
    for (std::size_t i = 0; i < volumes[0].size(); ++i) {
      ASSERT_EQ(volumes[w][i].first, volumes[0][i].first) << i;
      ASSERT_EQ(volumes[w][i].second.t_begin, volumes[0][i].second.t_begin) << i;
      ASSERT_EQ(volumes[w][i].second.t_end, volumes[0][i].second.t_end) << i;
      ASSERT_EQ(volumes[w][i].second.label, volumes[0][i].second.label) << i;
    }
  }
}

TEST(RobotSweep, ATaskSweptIntoAnEmptyVolumeIsTheOneMergedIntoAFilledOne) {
  // Into an empty volume the tiles' lists are appended as they are; into one holding another
  // task's intervals they are merged. Where the other task left nothing, both give the same
  // intervals (merging the appended lists again changes none of them).
  const double h = 0.01;
  const RobotTask task = test::movement_no1(0.0, 4.0);
  SweptVolume alone(h, 0.1), after(h, 0.1);
  const VoxelKey far = pack_voxel(5000, 5000, 5000);
  after.add_interval(far, {-7.0, -6.0, 0});
  ASSERT_EQ(sweep_robot_task(RobotCapsules(ur5()), task, {}, alone), SweepStatus::Ok);
  ASSERT_EQ(sweep_robot_task(RobotCapsules(ur5()), task, {}, after), SweepStatus::Ok);
  const auto listed = [](const SweptVolume& v, VoxelKey skip) {
    std::vector<std::tuple<VoxelKey, double, double, std::uint32_t>> out;
    v.for_each_voxel([&](VoxelKey k, std::uint32_t head) {
      if (k == skip) return;
      for (std::uint32_t n = head; n != SweptVolume::kNone; n = v.node(n).next)
        out.emplace_back(k, v.node(n).interval.t_begin, v.node(n).interval.t_end, v.node(n).interval.label);
    });
    std::sort(out.begin(), out.end());
    return out;
  };
  const auto a = listed(alone, far), b = listed(after, far);
  ASSERT_GT(a.size(), 10000U);
  EXPECT_EQ(a, b);
  EXPECT_EQ(after.interval_count(), alone.interval_count() + 1);
  // No two intervals of a voxel meet (within the merge gap): the appended lists are merged ones.
  std::size_t multi = 0;
  alone.for_each_voxel([&](VoxelKey, std::uint32_t head) {
    for (std::uint32_t m = head; m != SweptVolume::kNone; m = alone.node(m).next)
      for (std::uint32_t n = alone.node(m).next; n != SweptVolume::kNone; n = alone.node(n).next) {
        ++multi;
        const OccupancyInterval& x = alone.node(m).interval;
        const OccupancyInterval& y = alone.node(n).interval;
        EXPECT_TRUE(x.t_begin > y.t_end + 0.1 || y.t_begin > x.t_end + 0.1);
      }
  });
  EXPECT_GT(multi, 0U) << "no voxel with two intervals: the test would not see a merge";
}

TEST(RobotSweepCache, RoundTripAndRefusals) {
  test::TempDir dir;
  const double h = 0.02;
  const RobotModel ur = ur5();
  const RobotTask task = real_task(0.0);
  SweptVolume v(h);
  ASSERT_EQ(sweep_robot_task(RobotCapsules(ur), task, {}, v), SweepStatus::Ok);
  const RobotSweepKey key = robot_sweep_key(ur, task, h, 0.0);
  save_robot_sweep(dir / "s.bin", key, v);
  const SweptVolume back = load_robot_sweep(dir / "s.bin", key);
  ASSERT_EQ(back.voxel_count(), v.voxel_count());
  ASSERT_EQ(back.interval_count(), v.interval_count());
  v.for_each_voxel([&](VoxelKey k, std::uint32_t head) {
    const auto bh = back.first(k);
    ASSERT_NE(bh, SweptVolume::kNone);
    std::size_t n = 0;
    for (auto i = head; i != SweptVolume::kNone; i = v.node(i).next) ++n;
    std::size_t m = 0;
    for (auto i = bh; i != SweptVolume::kNone; i = back.node(i).next) ++m;
    ASSERT_EQ(n, m);
  });
  auto err = [&](const std::filesystem::path& p, const RobotSweepKey& k) {
    try {
      load_robot_sweep(p, k);
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  RobotSweepKey other_grid = key;
  other_grid.spacing_m = 0.01;
  EXPECT_NE(err(dir / "s.bin", other_grid).find("grid spacing (m) 0.02 vs 0.01"), std::string::npos) << err(dir / "s.bin", other_grid);
  EXPECT_NE(err(dir / "s.bin", robot_sweep_key(ur, task, h, 0.1)).find("merge gap (s) 0 vs 0.1"), std::string::npos);
  RobotTask moved = task;
  moved.trajectory.q[10][0] += 0.01;
  EXPECT_NE(err(dir / "s.bin", robot_sweep_key(ur, moved, h, 0.0)).find("trajectory hash"), std::string::npos);
  RobotModel placed = ur;
  placed.T_world_base.translation().x() += 0.1;
  EXPECT_NE(err(dir / "s.bin", robot_sweep_key(placed, task, h, 0.0)).find("base pose"), std::string::npos);
  const std::string bytes = test::read_file(dir / "s.bin");
  test::write_file(dir / "cut.bin", bytes.substr(0, bytes.size() / 2));
  EXPECT_NE(err(dir / "cut.bin", key).find("corrupt or truncated"), std::string::npos);
  std::string flipped = bytes;
  flipped[bytes.size() / 2] = static_cast<char>(flipped[bytes.size() / 2] ^ 0x10);
  test::write_file(dir / "flip.bin", flipped);
  EXPECT_NE(err(dir / "flip.bin", key).find("corrupt"), std::string::npos);
  test::write_file(dir / "junk.bin", "hello world, not a cache");
  EXPECT_NE(err(dir / "junk.bin", key).find("not a sweepwatch robot sweep cache"), std::string::npos);
  EXPECT_NE(err(dir / "none.bin", key).find("sweep-robot"), std::string::npos);
}

// --- Corrupted caches with a valid checksum, made after README.md's "Robot sweep cache" format
// (not with the code under test): the checksum proves the bytes, not their meaning.

template <typename T>
T get_at(const std::string& b, std::size_t at) {
  T v;
  std::memcpy(&v, b.data() + at, sizeof v);
  return v;
}
template <typename T>
void put_at(std::string& b, std::size_t at, T v) {
  std::memcpy(b.data() + at, &v, sizeof v);
}

// FNV-1a 64 (offset basis 0xcbf29ce484222325, prime 0x100000001b3) of all but the last 8 bytes,
// written into them.
void reseal(std::string& b) {
  std::uint64_t h = 0xcbf29ce484222325ULL;
  for (std::size_t i = 0; i + 8 < b.size(); ++i) {
    h ^= static_cast<unsigned char>(b[i]);
    h *= 0x100000001b3ULL;
  }
  put_at(b, b.size() - 8, h);
}

// Offsets in a cache file: magic 8, u32 version, f64 grid, f64 merge gap, u32 n + name, 6 f64
// radii, u64 geometry hash, u64 trajectory hash, f64 start, then the two u64 counts.
struct CacheLayout {
  std::size_t voxel_count_at = 0;
  std::size_t interval_count_at = 0;
  std::size_t records_at = 0;
};
CacheLayout layout_of(const std::string& b) {
  const std::size_t name_at = 8 + 4 + 8 + 8;
  const auto name_len = get_at<std::uint32_t>(b, name_at);
  CacheLayout l;
  l.voxel_count_at = name_at + 4 + name_len + 6 * 8 + 8 + 8 + 8;
  l.interval_count_at = l.voxel_count_at + 8;
  l.records_at = l.interval_count_at + 8;
  return l;
}

// Where each interval record (f64 t_begin, f64 t_end, u32 link) starts, walking the voxel
// records (u64 key, u32 n, n intervals).
std::vector<std::size_t> interval_offsets(const std::string& b) {
  const CacheLayout l = layout_of(b);
  const auto voxels = get_at<std::uint64_t>(b, l.voxel_count_at);
  std::vector<std::size_t> out;
  std::size_t at = l.records_at;
  for (std::uint64_t v = 0; v < voxels; ++v) {
    const auto n = get_at<std::uint32_t>(b, at + 8);
    at += 12;
    for (std::uint32_t j = 0; j < n; ++j, at += 20) out.push_back(at);
  }
  EXPECT_EQ(at, b.size() - 8);
  return out;
}

class CorruptCache : public ::testing::Test {
 protected:
  void SetUp() override {
    const RobotTask task = real_task(0.0);
    key_ = robot_sweep_key(ur5(), task, kGrid, 0.0);
    span_end_ = task.trajectory.duration();
    static const std::string clean = [&] {  // swept once for all the tests of the suite
      SweptVolume v(kGrid);
      EXPECT_EQ(sweep_robot_task(RobotCapsules(ur5()), task, {}, v), SweepStatus::Ok);
      save_robot_sweep(dir_ / "clean.bin", key_, v);
      return test::read_file(dir_ / "clean.bin");
    }();
    clean_ = clean;
    test::write_file(dir_ / "clean.bin", clean_);
  }
  // The InputError loading `bytes` gives (after resealing them).
  InputError refusal(std::string bytes) {
    reseal(bytes);
    test::write_file(dir_ / "bad.bin", bytes);
    try {
      (void)load_robot_sweep(dir_ / "bad.bin", key_);
    } catch (const InputError& e) {
      return e;
    }
    ADD_FAILURE() << "a corrupt cache with a valid checksum was loaded";
    return {"", 0, "", ""};
  }
  static constexpr double kGrid = 0.02;
  test::TempDir dir_;
  RobotSweepKey key_;
  std::string clean_;
  double span_end_ = 0.0;
};

TEST_F(CorruptCache, TheTestsChecksumIsTheFormatsAndTheCleanCacheLoads) {
  std::string again = clean_;
  reseal(again);
  EXPECT_TRUE(again == clean_);  // the independent checksum agrees with the file's (not printed: megabytes)
  EXPECT_EQ(get_at<std::uint32_t>(clean_, 8), 4U);  // version
  const SweptVolume v = load_robot_sweep(dir_ / "clean.bin", key_);
  EXPECT_EQ(v.voxel_count(), get_at<std::uint64_t>(clean_, layout_of(clean_).voxel_count_at));
}

TEST_F(CorruptCache, AVersion3CacheOfTheShellRobotIsRefused) {
  // Version 3 caches hold the links' surfaces only: their content means something else now.
  std::string b = clean_;
  put_at<std::uint32_t>(b, 8, 3);
  const InputError e = refusal(b);
  EXPECT_EQ(e.field(), "version") << e.what();
  EXPECT_NE(std::string(e.what()).find("cache version 3, this build reads 4"), std::string::npos) << e.what();
}

TEST_F(CorruptCache, HugeCountsAreRefusedBeforeAllocating) {
  const CacheLayout l = layout_of(clean_);
  std::string voxels = clean_;
  put_at<std::uint64_t>(voxels, l.voxel_count_at, std::uint64_t{1} << 60);
  const InputError a = refusal(voxels);
  EXPECT_EQ(a.file(), (dir_ / "bad.bin").string());
  EXPECT_EQ(a.field(), "voxel_count") << a.what();
  std::string intervals = clean_;
  put_at<std::uint64_t>(intervals, l.interval_count_at, std::uint64_t{1} << 40);
  EXPECT_EQ(refusal(intervals).field(), "interval_count") << refusal(intervals).what();
  std::string one_more = clean_;  // off by one, as small as it gets
  put_at<std::uint64_t>(one_more, l.interval_count_at, get_at<std::uint64_t>(clean_, l.interval_count_at) + 1);
  EXPECT_EQ(refusal(one_more).field(), "interval_count");
  std::string zero = clean_;
  put_at<std::uint64_t>(zero, l.voxel_count_at, 0);
  EXPECT_EQ(refusal(zero).field(), "voxel_count");
}

TEST_F(CorruptCache, AnInvertedIntervalIsRefused) {
  std::string b = clean_;
  const std::vector<std::size_t> at = interval_offsets(b);
  std::size_t k = 0;  // the first interval that is not a single instant
  while (k < at.size() && !(get_at<double>(b, at[k]) < get_at<double>(b, at[k] + 8))) ++k;
  ASSERT_LT(k, at.size());
  const double t0 = get_at<double>(b, at[k]);
  put_at(b, at[k], get_at<double>(b, at[k] + 8));
  put_at(b, at[k] + 8, t0);
  const InputError e = refusal(b);
  EXPECT_NE(std::string(e.what()).find("inverted"), std::string::npos) << e.what();
  EXPECT_NE(e.field().find(".intervals["), std::string::npos) << e.what();
}

TEST_F(CorruptCache, IntervalsShiftedOutOfTheScheduleAreRefused) {
  std::string b = clean_;
  for (std::size_t at : interval_offsets(b)) {  // every interval 1,000 s later, as in issue 16
    put_at(b, at, get_at<double>(b, at) + 1000.0);
    put_at(b, at + 8, get_at<double>(b, at + 8) + 1000.0);
  }
  const InputError e = refusal(b);
  EXPECT_EQ(e.field(), "voxel[0].intervals[0]") << e.what();
  EXPECT_NE(std::string(e.what()).find("outside the schedule's [0.000000, " + std::to_string(span_end_) + "] s"), std::string::npos)
      << e.what();
  std::string early = clean_;  // one interval 10 ms before the schedule starts
  const std::size_t first = interval_offsets(early).front();
  put_at(early, first, -0.01);
  EXPECT_NE(std::string(refusal(early).what()).find("outside the schedule"), std::string::npos);
}

TEST_F(CorruptCache, AVoxelBeyondTheRobotsReachIsRefused) {
  std::string b = clean_;
  const std::size_t at = layout_of(b).records_at;  // the first voxel's key
  const Eigen::Vector3i v = unpack_voxel(get_at<VoxelKey>(b, at));
  put_at<VoxelKey>(b, at, pack_voxel(v.x() + static_cast<int>(20.0 / kGrid), v.y(), v.z()));  // 20 m along x
  const InputError e = refusal(b);
  EXPECT_EQ(e.field(), "voxel[0]") << e.what();
  EXPECT_NE(std::string(e.what()).find("beyond its reach"), std::string::npos) << e.what();
  // The UR5 reaches 0.85 m from its shoulder: every voxel of the clean sweep is within the bound,
  // and the bound is under 2 m.
  EXPECT_GT(key_.bounds.reach_m, 0.85);
  EXPECT_LT(key_.bounds.reach_m, 2.0);
}

TEST_F(CorruptCache, ALinkThatDoesNotExistIsRefused) {
  std::string b = clean_;
  put_at<std::uint32_t>(b, interval_offsets(b).front() + 16, 6);  // links are 0..5
  EXPECT_EQ(refusal(b).field(), "voxel[0].intervals[0].link");
}

TEST(RobotSweepCache, AScheduleKeysBoundsSpanEveryTask) {
  RobotTask a = real_task(2.0);
  RobotTask b = real_task(30.0);
  const RobotSweepKey k = robot_sweep_key(ur5(), TaskSchedule{a, b}, 0.02, 0.1);
  EXPECT_DOUBLE_EQ(k.bounds.t_begin_s, 2.0);
  EXPECT_DOUBLE_EQ(k.bounds.t_end_s, 30.0 + b.trajectory.t.back() - b.trajectory.t.front());
}

// Reads the vertices of a binary PLY written by write_sweep_ply (independent parser for the test).
struct PlyRead {
  std::size_t count = 0;
  std::vector<float> times;
  std::vector<std::array<float, 3>> positions;
  std::size_t red = 0;
  bool has_time = false;
};

PlyRead read_ply(const std::filesystem::path& p) {
  const std::string data = test::read_file(p);
  PlyRead r;
  const auto end = data.find("end_header\n");
  EXPECT_NE(end, std::string::npos);
  const std::string header = data.substr(0, end);
  EXPECT_EQ(header.rfind("ply\nformat binary_little_endian 1.0\n", 0), 0U);
  const auto at = header.find("element vertex ");
  r.count = std::stoul(header.substr(at + 15));
  r.has_time = header.find("property float time") != std::string::npos;
  const char* v = data.data() + end + 11;
  EXPECT_EQ(data.size() - (end + 11), r.count * 19);
  for (std::size_t i = 0; i < r.count; ++i, v += 19) {
    float t = 0;
    std::memcpy(&t, v + 15, 4);
    r.times.push_back(t);
    std::array<float, 3> xyz{};
    std::memcpy(xyz.data(), v, 12);
    r.positions.push_back(xyz);
    if (static_cast<unsigned char>(v[12]) == 255 && v[13] == 0 && v[14] == 0) ++r.red;
  }
  return r;
}

TEST(Ply, RoundTripsPointCountAndTimes) {
  test::TempDir dir;
  SweptVolume v(0.01);
  std::vector<float> expected;
  for (int i = 0; i < 300; ++i) {
    v.add_interval(pack_voxel(i % 17, i / 17, 3), {0.25 * i, 0.25 * i + 0.1, 0});
    expected.push_back(static_cast<float>(0.25 * i));
  }
  const std::vector<VoxelKey> colliding = {pack_voxel(1, 0, 3), pack_voxel(2, 0, 3)};
  write_sweep_ply(dir / "s.ply", v, &colliding);
  const PlyRead r = read_ply(dir / "s.ply");
  EXPECT_TRUE(r.has_time);
  EXPECT_EQ(r.count, 300U);
  EXPECT_EQ(r.red, 2U);
  std::vector<float> got = r.times;
  std::sort(got.begin(), got.end());
  EXPECT_EQ(got, expected);
  // Deterministic order: by x, then y, then z (the sort that read misaligned packed fields).
  EXPECT_TRUE(std::is_sorted(r.positions.begin(), r.positions.end()));
  EXPECT_EQ(std::adjacent_find(r.positions.begin(), r.positions.end()), r.positions.end());
}

}  // namespace
}  // namespace sweepwatch
