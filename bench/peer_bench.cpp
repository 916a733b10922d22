// Peers on identical work: the same human sweeps (the CMU walk, two camera frames 33 ms apart,
// swept with caps on the 10 mm grid: bench_support's frame_sweeps), the same robot (the real
// UR5's Movement_No1, 35.8 s), and the same question — does the human meet the robot in space and
// time within the sweep's window, and when first? Each peer's verdict is compared with
// sweepwatch's for every frame it checks (counters agree / peer_only / sweepwatch_only).
//
//   Peer/sweepwatch  CollisionChecker::check with the robot bit mask (the monitor's path).
//   Peer/nanoflann   a KD-tree (built once, offline, like sweepwatch's robot sweep) over the robot
//                    voxels' centres; per human voxel a radius search for the same voxel, then the
//                    time check on its intervals. Must agree exactly.
//   Peer/fcl_octree  FCL 0.7: the human cloud as an OctoMap octree at the grid resolution (built
//                    per frame, timed: the human changes every frame) against the robot's links as
//                    FCL capsules at the trajectory's sampled times in the window — the usual
//                    time-sliced interference check.
//   Peer/brute_force every human voxel against every robot voxel of the window's time slice.

#include <memory>
#include <unordered_set>

#include <fcl/geometry/octree/octree.h>
#include <fcl/geometry/shape/capsule.h>
#include <fcl/narrowphase/collision.h>
#include <nanoflann.hpp>
#include <octomap/OcTree.h>

#include "bench_support.hpp"
#include "sweepwatch/collision/collision_check.hpp"
#include "sweepwatch/scenario/replay.hpp"

namespace sweepwatch::bench {
namespace {

struct Answer {
  bool collision = false;
  double time = 0.0;
};

// sweepwatch's answers, the reference every peer is compared with.
const std::vector<Answer>& reference() {
  static const std::vector<Answer> answers = [] {
    CollisionChecker checker(kGrid, {});
    checker.prepare(robot_sweep());
    std::vector<Answer> out;
    for (const FrameSweep& f : frame_sweeps()) {
      CollisionResult r;
      require_ok(checker.check(f.volume, robot_sweep(), r), "check");
      out.push_back({r.collision, r.time});
    }
    return out;
  }();
  return answers;
}

// Agreement of a peer's verdicts with sweepwatch's, published as counters. Every peer checks whole
// passes over the same frames (brute force: every 8th), so its mean is over the same work.
struct Agreement {
  std::size_t agree = 0, peer_only = 0, sweepwatch_only = 0, frames_with_contact = 0;
  void add(std::size_t frame, bool peer) {
    const bool ours = reference()[frame].collision;
    frames_with_contact += ours ? 1 : 0;
    if (peer == ours) {
      ++agree;
    } else if (peer) {
      ++peer_only;
    } else {
      ++sweepwatch_only;
    }
  }
  void publish(benchmark::State& state) const {
    state.counters["agree"] = static_cast<double>(agree);
    state.counters["peer_only"] = static_cast<double>(peer_only);
    state.counters["sweepwatch_only"] = static_cast<double>(sweepwatch_only);
    state.counters["contact_frames"] = static_cast<double>(frames_with_contact);
  }
};

// Earliest common time of two interval lists, or +inf.
double earliest_overlap(const SweptVolume& a, std::uint32_t ia, const SweptVolume& b, std::uint32_t ib) {
  double best = std::numeric_limits<double>::infinity();
  for (auto i = ia; i != SweptVolume::kNone; i = a.node(i).next)
    for (auto j = ib; j != SweptVolume::kNone; j = b.node(j).next) {
      const OccupancyInterval& x = a.node(i).interval;
      const OccupancyInterval& y = b.node(j).interval;
      if (x.t_begin <= y.t_end && y.t_begin <= x.t_end) best = std::min(best, std::max(x.t_begin, y.t_begin));
    }
  return best;
}

void BM_PeerSweepwatch(benchmark::State& state) {
  const std::vector<FrameSweep>& frames = frame_sweeps();
  CollisionChecker checker(kGrid, {});
  checker.prepare(robot_sweep());
  Latency lat;
  Agreement agreement;
  for (auto _ : state) {
    for (std::size_t k = 0; k < frames.size(); ++k) {
      CollisionResult r;
      lat.start();
      const CheckStatus checked = checker.check(frames[k].volume, robot_sweep(), r);
      lat.stop();
      if (!ok_or_skip(state, checked, "check")) return;
      agreement.add(k, r.collision);
    }
  }
  lat.publish(state);
  agreement.publish(state);
}
BENCHMARK(BM_PeerSweepwatch)->Name("Peer/sweepwatch")->Unit(benchmark::kMillisecond)->Iterations(20);

// The robot's voxels as a nanoflann point cloud (adaptor: no copy of the sweep's intervals).
struct RobotCloud {
  std::vector<Eigen::Vector3f> centres;
  std::vector<std::uint32_t> heads;  // first interval of each voxel in robot_sweep()
  [[nodiscard]] std::size_t kdtree_get_point_count() const { return centres.size(); }
  [[nodiscard]] float kdtree_get_pt(std::size_t i, std::size_t dim) const { return centres[i][static_cast<Eigen::Index>(dim)]; }
  template <class Box>
  bool kdtree_get_bbox(Box&) const {
    return false;
  }
};
using RobotTree = nanoflann::KDTreeSingleIndexAdaptor<nanoflann::L2_Simple_Adaptor<float, RobotCloud>, RobotCloud, 3>;

void BM_PeerNanoflann(benchmark::State& state) {
  static RobotCloud cloud;
  static std::unique_ptr<RobotTree> tree;
  static double build_ms = 0.0;
  if (!tree) {
    const SweptVolume& robot = robot_sweep();
    robot.for_each_voxel([&](VoxelKey k, std::uint32_t head) {
      cloud.centres.push_back(voxel_center(k, kGrid).cast<float>());
      cloud.heads.push_back(head);
    });
    const auto t0 = std::chrono::steady_clock::now();
    tree = std::make_unique<RobotTree>(3, cloud, nanoflann::KDTreeSingleIndexAdaptorParams(16));
    tree->buildIndex();
    build_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  }
  const std::vector<FrameSweep>& frames = frame_sweeps();
  const auto radius_sq = static_cast<float>(0.25 * kGrid * kGrid);  // only the voxel's own centre (neighbours are h away)
  std::vector<std::pair<std::uint32_t, float>> matches;
  matches.reserve(64);
  const nanoflann::SearchParams params(32, 0.0F, false);
  Latency lat;
  Agreement agreement;
  double worst_time_error = 0.0;
  for (auto _ : state) {
    for (std::size_t k = 0; k < frames.size(); ++k) {
      const SweptVolume& human = frames[k].volume;
      double earliest = std::numeric_limits<double>::infinity();
      lat.start();
      human.for_each_voxel([&](VoxelKey key, std::uint32_t head) {
        const Eigen::Vector3f q = voxel_center(key, kGrid).cast<float>();
        matches.clear();
        tree->radiusSearch(q.data(), radius_sq, matches, params);
        for (const auto& [index, d2] : matches) earliest = std::min(earliest, earliest_overlap(human, head, robot_sweep(), cloud.heads[index]));
      });
      lat.stop();
      const bool hit = std::isfinite(earliest);
      agreement.add(k, hit);
      if (hit && reference()[k].collision) worst_time_error = std::max(worst_time_error, std::abs(earliest - reference()[k].time));
    }
  }
  lat.publish(state);
  agreement.publish(state);
  state.counters["tree_build_ms"] = build_ms;
  state.counters["worst_time_error_s"] = worst_time_error;
}
BENCHMARK(BM_PeerNanoflann)->Name("Peer/nanoflann")->Unit(benchmark::kMillisecond)->Iterations(3);

// The UR5's links as FCL capsules (one per straight piece of a link path, at the link's radius).
struct LinkPiece {
  std::size_t body = 0;
  Eigen::Vector3d a, b;  // in the body's frame
  std::shared_ptr<fcl::Capsuled> capsule;
};

std::vector<LinkPiece> capsules(const RobotModel& m) {
  std::vector<LinkPiece> out;
  for (std::size_t b = 0; b < kRobotDof; ++b)
    for (std::size_t p = 0; p + 1 < m.link_paths[b].size(); ++p) {
      const Eigen::Vector3d& a = m.link_paths[b][p];
      const Eigen::Vector3d& c = m.link_paths[b][p + 1];
      out.push_back({b, a, c, std::make_shared<fcl::Capsuled>(m.link_radius_m[b], (c - a).norm())});
    }
  return out;
}

void BM_PeerFclOctree(benchmark::State& state) {
  const RobotModel model = ur5();
  const std::vector<LinkPiece> pieces = capsules(model);
  const RobotTask task = ur5_task();
  const TaskSchedule schedule{task};
  const double clock0 = task.start_time_s - task.trajectory.start();  // monitor = clock0 + trajectory time
  const std::vector<FrameSweep>& frames = frame_sweeps();
  Latency lat, build;
  Agreement agreement;
  std::size_t slices = 0, octree_nodes = 0, checked = 0;
  RobotPose pose;
  for (auto _ : state) {
    for (std::size_t k = 0; k < frames.size(); ++k, ++checked) {
      const FrameSweep& f = frames[k];
      lat.start();
      build.start();
      auto tree = std::make_shared<octomap::OcTree>(kGrid);
      f.volume.for_each_voxel([&](VoxelKey key, std::uint32_t) {
        const Eigen::Vector3d c = voxel_center(key, kGrid);
        tree->updateNode(octomap::point3d(static_cast<float>(c.x()), static_cast<float>(c.y()), static_cast<float>(c.z())), true, true);
      });
      tree->updateInnerOccupancy();
      fcl::CollisionObjectd human(std::make_shared<fcl::OcTreed>(tree), fcl::Transform3d::Identity());
      build.stop();
      // The robot at its sampled times in the window (the window's start, then every logged waypoint).
      std::vector<double> times{f.t0};
      for (double t : task.trajectory.t)
        if (clock0 + t > f.t0 && clock0 + t <= f.t1) times.push_back(clock0 + t);
      bool hit = false;
      for (double t : times) {
        forward_kinematics(model, joints_at(schedule, t), pose);
        for (const LinkPiece& p : pieces) {
          const Eigen::Vector3d a = pose.body[p.body] * p.a;
          const Eigen::Vector3d b = pose.body[p.body] * p.b;
          fcl::Transform3d T = fcl::Transform3d::Identity();
          T.linear() = Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d::UnitZ(), b - a).toRotationMatrix();
          T.translation() = 0.5 * (a + b);
          const fcl::CollisionObjectd link(p.capsule, T);
          fcl::CollisionRequestd request;
          fcl::CollisionResultd result;
          fcl::collide(&human, &link, request, result);
          if (result.isCollision()) {
            hit = true;
            break;
          }
        }
        ++slices;
        if (hit) break;
      }
      lat.stop();
      octree_nodes += tree->size();
      agreement.add(k, hit);
    }
  }
  lat.publish(state);
  build.publish(state, "octree_build_");
  agreement.publish(state);
  state.counters["slices_per_frame"] = static_cast<double>(slices) / static_cast<double>(checked);
  state.counters["octree_nodes"] = static_cast<double>(octree_nodes) / static_cast<double>(checked);
}
BENCHMARK(BM_PeerFclOctree)->Name("Peer/fcl_octree")->Unit(benchmark::kMillisecond)->Iterations(2);

// Small cases: the robot sweep cut to the window (± 0.2 s), every pair compared.
void BM_PeerBruteForce(benchmark::State& state) {
  const std::vector<FrameSweep>& frames = frame_sweeps();
  struct Case {
    std::vector<std::pair<VoxelKey, std::uint32_t>> human, robot;  // voxel, first interval
    SweptVolume robot_slice;
  };
  static std::vector<Case> cases = [&] {
    std::vector<Case> out;
    for (std::size_t k = 0; k < frames.size(); k += 8) {
      Case c{{}, {}, slice_in_time(robot_sweep(), frames[k].t0 - 0.2, frames[k].t1 + 0.2)};
      frames[k].volume.for_each_voxel([&](VoxelKey key, std::uint32_t head) { c.human.emplace_back(key, head); });
      c.robot_slice.for_each_voxel([&](VoxelKey key, std::uint32_t head) { c.robot.emplace_back(key, head); });
      out.push_back(std::move(c));
    }
    return out;
  }();
  Latency lat;
  Agreement agreement;
  std::size_t pairs = 0, checked = 0;
  for (auto _ : state) {
    for (std::size_t n = 0; n < cases.size(); ++n, ++checked) {
      const Case& c = cases[n];
      double earliest = std::numeric_limits<double>::infinity();
      lat.start();
      for (const auto& [hk, hh] : c.human)
        for (const auto& [rk, rh] : c.robot)
          if (hk == rk) earliest = std::min(earliest, earliest_overlap(frames[8 * n].volume, hh, c.robot_slice, rh));
      lat.stop();
      pairs += c.human.size() * c.robot.size();
      agreement.add(8 * n, std::isfinite(earliest));
    }
  }
  lat.publish(state);
  agreement.publish(state);
  state.counters["pairs"] = static_cast<double>(pairs) / static_cast<double>(checked);
}
BENCHMARK(BM_PeerBruteForce)->Name("Peer/brute_force")->Unit(benchmark::kMillisecond)->Iterations(1);

}  // namespace
}  // namespace sweepwatch::bench
