// The check-driven sweep (docs/DESIGN.md 6.3): the checker's broad phase refuses a patch only
// where no robot voxel can be within the margin at an overlapping time, and a sweep through it
// answers the check exactly as the full sweep does. Oracles: brute force over the real UR5's
// swept volume, interval by interval.

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <vector>

#include <gtest/gtest.h>

#include "brute_force_check.hpp"
#include "robot_oracle.hpp"
#include "sanitized_scale.hpp"
#include "sweepwatch/collision/collision_check.hpp"
#include "sweepwatch/robot/robot_sweep.hpp"
#include "sweepwatch/sweep/sweep.hpp"
#include "sequenced_draws.hpp"

namespace sweepwatch {
namespace {

constexpr double kGrid = 0.01;

struct Fixture {
  SweptVolume robot{kGrid, 0.1};
  RobotModel model = test::margin_grown_ur5();
  RobotTask task = test::movement_no1(0.0, 6.0);
  Fixture() {
    if (sweep_robot_task(RobotCapsules(model), task, {}, robot) != SweepStatus::Ok) throw std::runtime_error("robot sweep");
  }
};

const Fixture& fixture() {
  static const Fixture f;
  return f;
}

// Brute force: whether some robot interval lies within the margin of a voxel of [lo, hi] (voxel
// indices) and within the time tolerance of [t0, t1].
bool robot_meets_box(const SweptVolume& robot, const Eigen::Vector3i& lo, const Eigen::Vector3i& hi, double t0, double t1,
                     const CollisionOptions& o) {
  const double h = robot.spacing();
  bool met = false;
  robot.for_each_voxel([&](VoxelKey k, std::uint32_t head) {
    if (met) return;
    const Eigen::Vector3i v = unpack_voxel(k);
    // Distance in voxel units from v to the nearest voxel of the box.
    const Eigen::Vector3i d = (lo - v).cwiseMax(v - hi).cwiseMax(0);
    if (d.cast<double>().norm() * h > o.safety_margin_m + 1e-9 * h) return;
    for (std::uint32_t n = head; n != SweptVolume::kNone; n = robot.node(n).next) {
      const OccupancyInterval& iv = robot.node(n).interval;
      if (iv.t_begin <= t1 + o.time_tolerance_s && t0 <= iv.t_end + o.time_tolerance_s) met = true;
    }
  });
  return met;
}

TEST(CheckDrivenSweep, TheBroadPhaseRefusesOnlyBoxesTheRobotCannotMeet) {
  const Fixture& f = fixture();
  std::mt19937 rng(15);
  for (const CollisionOptions o : {CollisionOptions{0.0, 0.0}, CollisionOptions{0.03, 0.05}}) {
    CollisionChecker checker(kGrid, o);
    checker.prepare(f.robot);
    Eigen::Vector3i rlo, rhi;
    ASSERT_TRUE(f.robot.bounds(rlo, rhi));
    const Eigen::Vector3d centre = 0.5 * (rlo + rhi).cast<double>() * kGrid;
    std::uniform_real_distribution<double> offset(-0.6, 0.6), size(0.0, 0.25), when(-1.0, 7.0), span(0.0, 0.6);
    int refused = 0, kept_near = 0, trials = 0;
    for (const int n = test::scaled(400, 100); trials < n; ++trials) {
      const Eigen::Vector3d lo = centre + test::draw3(offset, rng);
      SpaceTimeBox b{lo, lo + test::draw3(size, rng), when(rng), 0.0};
      b.t_end = b.t_begin + span(rng);
      VoxelKey a = 0, c = 0;
      ASSERT_TRUE(voxel_of(b.lo, kGrid, a) && voxel_of(b.hi, kGrid, c));
      const bool meets = robot_meets_box(f.robot, unpack_voxel(a), unpack_voxel(c), b.t_begin, b.t_end, o);
      if (!checker.keep(b)) {
        ++refused;
        ASSERT_FALSE(meets) << "trial " << trials;
      } else if (meets) {
        ++kept_near;
      }
    }
    // Both answers occur: the test can fail either way.
    EXPECT_GT(refused, trials / 5);
    EXPECT_GT(kept_near, trials / 40);
  }
}

// Brute force for one voxel: whether a robot interval lies in a voxel within the margin of v
// and within the time tolerance of [t0, t1] (every voxel of that ball looked up).
bool robot_meets_voxel(const SweptVolume& robot, const Eigen::Vector3i& v, double t0, double t1, const CollisionOptions& o) {
  const double h = robot.spacing();
  const int r = static_cast<int>(std::ceil(o.safety_margin_m / h));
  for (int dx = -r; dx <= r; ++dx)
    for (int dy = -r; dy <= r; ++dy)
      for (int dz = -r; dz <= r; ++dz) {
        if (Eigen::Vector3d(dx, dy, dz).norm() * h > o.safety_margin_m + 1e-9 * h) continue;
        for (std::uint32_t n = robot.first(pack_voxel(v.x() + dx, v.y() + dy, v.z() + dz)); n != SweptVolume::kNone; n = robot.node(n).next) {
          const OccupancyInterval& iv = robot.node(n).interval;
          if (iv.t_begin <= t1 + o.time_tolerance_s && t0 <= iv.t_end + o.time_tolerance_s) return true;
        }
      }
  return false;
}

std::vector<Eigen::Vector3i> voxels_of(const SweptVolume& v) {
  std::vector<Eigen::Vector3i> out;
  v.for_each_voxel([&](VoxelKey k, std::uint32_t) { out.push_back(unpack_voxel(k)); });
  return out;
}

TEST(CheckDrivenSweep, TheNarrowPhaseRefusesOnlyStaysTheRobotCannotMeet) {
  // Brute force, voxel by voxel: a stay the checker drops has no robot interval within the margin
  // of its voxel and within the time tolerance of its times. Voxels up to 4 voxels from random
  // robot voxels, at random times over the task.
  const Fixture& f = fixture();
  const std::vector<Eigen::Vector3i> robot_voxels = voxels_of(f.robot);
  std::mt19937 rng(16);
  std::uniform_int_distribution<std::size_t> pick(0, robot_voxels.size() - 1);
  std::uniform_int_distribution<int> offset(-4, 4);
  std::uniform_real_distribution<double> when(-0.5, 6.5), span(0.0, 0.2);
  for (const CollisionOptions o : {CollisionOptions{0.0, 0.0}, CollisionOptions{0.03, 0.05}}) {
    CollisionChecker checker(kGrid, o);
    checker.prepare(f.robot);
    ASSERT_EQ(checker.stay_filter(), &checker);
    int dropped = 0, dropped_for_times = 0, kept_near = 0;
    for (int trial = 0; trial < 4000; ++trial) {
      const Eigen::Vector3i robot_voxel = robot_voxels[pick(rng)];
      const Eigen::Vector3i v = robot_voxel + test::draw3(offset, rng);
      const double t0 = when(rng), t1 = t0 + span(rng);
      const bool meets = robot_meets_voxel(f.robot, v, t0, t1, o);
      const bool kept = checker.keep_stay(v, t0, t1);
      if (!checker.robot_ever_near(v)) {
        ASSERT_FALSE(robot_meets_voxel(f.robot, v, -1e9, 1e9, o)) << "trial " << trial;
      } else if (!kept) {
        ++dropped_for_times;
      }
      if (!kept) {
        ++dropped;
        ASSERT_FALSE(meets) << "trial " << trial;
      } else if (meets) {
        ++kept_near;
      }
    }
    // Both answers occur, and stays are dropped for their times, not only for their place.
    EXPECT_GT(dropped, 1000);
    EXPECT_GT(dropped_for_times, 1000);
    EXPECT_GT(kept_near, 300);
  }
}

// A closed hand-sized loop (4–8 points on an ellipse) around c, tilted at random.
CurveSet random_loop(std::mt19937& rng, const Eigen::Vector3d& c, std::uint32_t label) {
  std::uniform_int_distribution<int> points(4, 8);
  std::uniform_real_distribution<double> radius(0.02, 0.12), angle(0.0, 6.283185307179586);
  const Eigen::Vector3d axis = (test::draw3(angle, rng) - Eigen::Vector3d::Constant(3.0)).normalized();
  const Eigen::Vector3d u = axis.unitOrthogonal(), w = axis.cross(u);
  const double r1 = radius(rng), r2 = radius(rng);
  CurveSet s;
  const int n = points(rng);
  for (int k = 0; k < n; ++k) {
    const double a = 6.283185307179586 * k / n;
    s.points.push_back(c + r1 * std::cos(a) * u + r2 * std::sin(a) * w);
    s.labels.push_back(label + static_cast<std::uint32_t>(k));
  }
  s.curves = {{0, static_cast<std::uint32_t>(n), true}};
  return s;
}

// A random loop's half-second window near the moving arm: at a random time of the task, around
// a link's end (jittered up to `jitter_m` per axis), moving up to 0.3 m per axis.
struct LoopWindow {
  CurveSet from, to;
  double t0 = 0.0;
};
LoopWindow random_window_near_the_arm(std::mt19937& rng, double jitter_m) {
  const Fixture& f = fixture();
  std::uniform_real_distribution<double> when(0.2, 5.3), jitter(-jitter_m, jitter_m), step(-0.3, 0.3);
  std::uniform_int_distribution<int> link(1, 5);
  LoopWindow w;
  w.t0 = when(rng);
  RobotPose pose;
  forward_kinematics(f.model, f.task.trajectory.at(f.task.trajectory.start() + w.t0), pose);
  const auto body = static_cast<std::size_t>(link(rng));
  const Eigen::Vector3d near = pose.body[body] * f.model.link_paths[body].back() + test::draw3(jitter, rng);
  w.from = random_loop(rng, near, 100);
  w.to = w.from;
  const Eigen::Vector3d move = test::draw3(step, rng);
  for (Eigen::Vector3d& p : w.to.points) p += move;
  return w;
}

TEST(CheckDrivenSweep, AnswersTheCheckAsTheFullSweepDoesNearTheMovingArm) {
  // Random loops swept over half a second near the real UR5's moving links: through the broad
  // phase and without it, the checks agree on contact, time, voxel, robot link and the set of
  // colliding voxels (brute force on each); only the human label may differ at a voxel that a
  // refused patch shared (the monitor replays that voxel: Monitor tests).
  const Fixture& f = fixture();
  const CollisionOptions o{0.0, 0.0};
  CollisionChecker checker(kGrid, o);
  checker.prepare(f.robot);
  std::mt19937 rng(7);
  int contacts = 0, skipped_some = 0;
  const int trials = test::scaled(60, 10);
  for (int trial = 0; trial < trials; ++trial) {
    const auto [from, to, t0] = random_window_near_the_arm(rng, 0.25);
    SweptVolume full(kGrid), culled(kGrid);
    ASSERT_EQ(sweep_window(from, t0, to, t0 + 0.5, {}, full), SweepStatus::Ok);
    ASSERT_EQ(sweep_window(from, t0, to, t0 + 0.5, {}, culled, &checker), SweepStatus::Ok);
    ASSERT_LE(culled.samples(), full.samples());
    if (culled.samples() < full.samples()) ++skipped_some;
    // The full sweep's answer by brute force on every sixth trial (the costly part: the loops are
    // swept as solids; the checker is held to brute force on the others' full sweeps by
    // CollisionCheck.*), else by the checker.
    CollisionResult want;
    if (trial % 6 == 0) {
      want = test::brute_force(full, f.robot, o);
    } else {
      ASSERT_EQ(checker.check(full, f.robot, want), CheckStatus::Ok);
    }
    const CollisionResult got_brute = test::brute_force(culled, f.robot, o);
    CollisionResult got;
    ASSERT_EQ(checker.check(culled, f.robot, got), CheckStatus::Ok);
    for (const CollisionResult* r : {&got_brute, static_cast<const CollisionResult*>(&got)}) {
      ASSERT_EQ(r->collision, want.collision) << "trial " << trial;
      ASSERT_EQ(r->colliding_voxels, want.colliding_voxels) << "trial " << trial;
      if (!want.collision) continue;
      ASSERT_EQ(r->time, want.time) << "trial " << trial;
      ASSERT_EQ(r->human_voxel, want.human_voxel) << "trial " << trial;
      ASSERT_EQ(r->robot_label, want.robot_label) << "trial " << trial;
    }
    contacts += want.collision ? 1 : 0;
  }
  EXPECT_GT(contacts, trials / 6);
  EXPECT_LT(contacts, trials * 11 / 12);
  EXPECT_GT(skipped_some, trials / 6);  // the broad phase did refuse patches
}

// Whether every interval of `part` lies within one of `whole`'s at the same voxel.
bool pieces_of(const SweptVolume& part, const SweptVolume& whole) {
  bool inside = true;
  part.for_each_voxel([&](VoxelKey k, std::uint32_t head) {
    for (std::uint32_t n = head; n != SweptVolume::kNone && inside; n = part.node(n).next) {
      const OccupancyInterval& p = part.node(n).interval;
      bool found = false;
      for (std::uint32_t m = whole.first(k); m != SweptVolume::kNone && !found; m = whole.node(m).next)
        found = whole.node(m).interval.t_begin <= p.t_begin && p.t_end <= whole.node(m).interval.t_end;
      inside = found;
    }
  });
  return inside;
}

// Whether two checks name the same contact: whether there is one, and its time, voxel and link.
::testing::AssertionResult same_contact(const CollisionResult& got, const CollisionResult& want) {
  if (got.collision != want.collision) return ::testing::AssertionFailure() << "contact " << got.collision << ", want " << want.collision;
  if (!want.collision) return ::testing::AssertionSuccess();
  if (got.time != want.time) return ::testing::AssertionFailure() << "time " << got.time << ", want " << want.time;
  if (got.human_voxel != want.human_voxel) return ::testing::AssertionFailure() << "voxel " << got.human_voxel << ", want " << want.human_voxel;
  if (got.robot_label != want.robot_label) return ::testing::AssertionFailure() << "link " << got.robot_label << ", want " << want.robot_label;
  return ::testing::AssertionSuccess();
}

TEST(CheckDrivenSweep, ItsIntervalsArePiecesOfTheFullSweepsAndAnswerAsThemWithAMarginAndTolerance) {
  // Random loops swept over half a second near the real UR5's moving links, with a 3 cm margin and
  // a 0.05 s tolerance and without: every interval of the check-driven volume (the broad phase's
  // tiles and spans, the narrow phase's stays) lies within one of the full sweep's, and the check
  // answers as on the full sweep (contact, time, voxel, link, colliding voxels; brute force on
  // every fourth trial).
  const Fixture& f = fixture();
  std::mt19937 rng(11);
  const int trials = test::scaled(32, 12);
  for (const CollisionOptions o : {CollisionOptions{0.0, 0.0}, CollisionOptions{0.03, 0.05}}) {
    CollisionChecker checker(kGrid, o);
    checker.prepare(f.robot);
    int contacts = 0, fewer = 0;
    for (int trial = 0; trial < trials; ++trial) {
      const auto [from, to, t0] = random_window_near_the_arm(rng, 0.2);
      SweptVolume full(kGrid), culled(kGrid);
      ASSERT_EQ(sweep_window(from, t0, to, t0 + 0.5, {}, full), SweepStatus::Ok);
      ASSERT_EQ(sweep_window(from, t0, to, t0 + 0.5, {}, culled, &checker), SweepStatus::Ok);
      ASSERT_TRUE(pieces_of(culled, full)) << "trial " << trial << ", margin " << o.safety_margin_m;
      if (culled.samples() < full.samples()) ++fewer;
      CollisionResult want, got;
      if (trial % 4 == 0) {
        want = test::brute_force(full, f.robot, o);
      } else {
        ASSERT_EQ(checker.check(full, f.robot, want), CheckStatus::Ok);
      }
      ASSERT_EQ(checker.check(culled, f.robot, got), CheckStatus::Ok);
      ASSERT_TRUE(same_contact(got, want)) << "trial " << trial << ", margin " << o.safety_margin_m;
      ASSERT_EQ(got.colliding_voxels, want.colliding_voxels) << "trial " << trial << ", margin " << o.safety_margin_m;
      contacts += want.collision ? 1 : 0;
    }
    EXPECT_GT(contacts, trials / 6) << "margin " << o.safety_margin_m;
    EXPECT_LT(contacts, trials) << "margin " << o.safety_margin_m;
    EXPECT_GT(fewer, trials / 6) << "the check-driven sweep did leave stays out";
  }
}

// Voxels of `human` whose own intervals meet the robot's in that voxel first at exactly `t` (no
// margin, no tolerance): the ties of a contact at t.
int voxels_meeting_first_at(const SweptVolume& human, const SweptVolume& robot, double t) {
  int ties = 0;
  human.for_each_voxel([&](VoxelKey k, std::uint32_t head) {
    double first = std::numeric_limits<double>::infinity();
    for (std::uint32_t n = head; n != SweptVolume::kNone; n = human.node(n).next)
      for (std::uint32_t r = robot.first(k); r != SweptVolume::kNone; r = robot.node(r).next) {
        const OccupancyInterval &hi = human.node(n).interval, &ri = robot.node(r).interval;
        if (hi.t_begin <= ri.t_end && ri.t_begin <= hi.t_end) first = std::min(first, std::max(hi.t_begin, ri.t_begin));
      }
    ties += first == t ? 1 : 0;
  });
  return ties;
}

TEST(CheckDrivenSweep, CutAtTheEarliestContactItAnswersAsWithoutTheCut) {
  // SweptVolume::cut_at_earliest_contact (docs/DESIGN.md 6.3, "Earliest contact first"): random
  // loops swept over half a second near the real UR5's moving links, pressed against them (a
  // contact at the window's start, tied in many voxels) and approaching from up to 25 cm, with a
  // 3 cm margin and a 0.05 s tolerance and without. The cut sweep's check names the contact, its
  // time, voxel, link and body part as the uncut check-driven sweep's does (itself the full
  // sweep's answer: the tests above), its intervals are pieces of the uncut one's, and its
  // contact bound is never before the contact. It fails if the cut drops a stay that ties with
  // the earliest contact or holds it. Cut with the window's start as its first instant as well
  // (docs/DESIGN.md 6.3, "The least voxel at the first instant"; the loops' labels reversed, so
  // that the order the wedges are traced in does not pick the smallest label at a voxel): the same
  // answer again, the least voxel reported not before the contact's, fewer stays than the cut
  // alone.
  const SweptVolume& robot = fixture().robot;
  std::mt19937 rng(19);
  for (const double margin : {0.0, 0.03}) {
    const CollisionOptions o{margin, margin > 0.0 ? 0.05 : 0.0};
    const int trials = test::scaled(40, 12);
    int contacts = 0, cut_some = 0, tied = 0, at_start = 0, fewer = 0;
    CollisionChecker checker(kGrid, o);
    checker.prepare(robot);
    for (int trial = 0; trial < trials; ++trial) {
      auto [from, to, t0] = random_window_near_the_arm(rng, trial % 2 == 0 ? 0.04 : 0.25);
      std::reverse(from.labels.begin(), from.labels.end());
      SweptVolume uncut(kGrid), cut(kGrid), least(kGrid);
      ASSERT_EQ(sweep_window(from, t0, to, t0 + 0.5, {}, uncut, &checker), SweepStatus::Ok);
      cut.cut_at_earliest_contact();
      ASSERT_EQ(sweep_window(from, t0, to, t0 + 0.5, {}, cut, &checker), SweepStatus::Ok);
      least.cut_at_earliest_contact(std::numeric_limits<double>::infinity(), t0);
      ASSERT_EQ(sweep_window(from, t0, to, t0 + 0.5, {}, least, &checker), SweepStatus::Ok);
      ASSERT_TRUE(pieces_of(cut, uncut)) << "trial " << trial << ", margin " << o.safety_margin_m;
      ASSERT_TRUE(pieces_of(least, uncut)) << "trial " << trial << ", margin " << o.safety_margin_m;
      if (cut.samples() < uncut.samples()) ++cut_some;
      CollisionResult want, got, got_least;
      ASSERT_EQ(checker.check(uncut, robot, want), CheckStatus::Ok);
      ASSERT_EQ(checker.check(cut, robot, got), CheckStatus::Ok);
      ASSERT_EQ(checker.check(least, robot, got_least), CheckStatus::Ok);
      ASSERT_TRUE(same_contact(got, want)) << "trial " << trial << ", margin " << o.safety_margin_m;
      ASSERT_TRUE(same_contact(got_least, want)) << "least voxel: trial " << trial << ", margin " << o.safety_margin_m;
      if (!want.collision) {
        ASSERT_EQ(cut.samples(), uncut.samples()) << "trial " << trial << ": no contact, nothing to cut at";
        continue;
      }
      ++contacts;
      ASSERT_EQ(got.human_label, want.human_label) << "trial " << trial << ", margin " << o.safety_margin_m;
      ASSERT_EQ(got_least.human_label, want.human_label) << "least voxel: trial " << trial << ", margin " << o.safety_margin_m;
      ASSERT_LE(want.time, cut.contact_bound()) << "trial " << trial << ", margin " << o.safety_margin_m;
      if (o.safety_margin_m == 0.0 && voxels_meeting_first_at(uncut, robot, want.time) > 1) ++tied;
      if (Eigen::Vector3i voxel; least.least_contact_voxel(voxel)) {
        ++at_start;
        ASSERT_EQ(want.time, t0) << "trial " << trial << ": a least voxel, so the contact is at the window's start";
        ASSERT_LE(want.human_voxel, pack_voxel(voxel.x(), voxel.y(), voxel.z())) << "trial " << trial << ", margin " << o.safety_margin_m;
        if (least.samples() < cut.samples()) ++fewer;
      }
    }
    EXPECT_GT(contacts, trials / 3) << "margin " << o.safety_margin_m;
    EXPECT_GT(cut_some, trials / 4) << "margin " << o.safety_margin_m;
    EXPECT_GT(at_start, trials / 4) << "margin " << o.safety_margin_m;
    EXPECT_GT(fewer, at_start / 2) << "margin " << o.safety_margin_m;
    if (o.safety_margin_m == 0.0) {
      EXPECT_GT(tied, trials / 6) << "contacts tied in several voxels";
    }
  }
}

// The checker as a sweep filter, without its contact_time: a volume cut at a known time stays cut there.
class WithoutContactTimes final : public SweepFilter, public StayFilter {
 public:
  explicit WithoutContactTimes(const CollisionChecker& checker) : checker_(checker) {}
  [[nodiscard]] bool keep(const SpaceTimeBox& box) const noexcept override { return checker_.keep(box); }
  [[nodiscard]] std::uint32_t tile_samples() const noexcept override { return checker_.tile_samples(); }
  [[nodiscard]] const StayFilter* stay_filter() const noexcept override { return this; }
  [[nodiscard]] bool keep_stay(const Eigen::Vector3i& voxel, double t_begin, double t_end) const noexcept override {
    return checker_.keep_stay(voxel, t_begin, t_end);
  }
  [[nodiscard]] const NearRobotMask* near_robot_mask() const noexcept override { return checker_.near_robot_mask(); }

 private:
  const CollisionChecker& checker_;
};

// The beginning of the first interval of `uncut` that begins by `cut_at` and that no interval of
// `cut` at its voxel covers (with its label, when one begins there too), NaN when there is none;
// `early` counts the intervals that begin by `cut_at`. Only voxels up to `up_to` (the check's
// voxel order) are looked at.
double first_uncovered_beginning(const SweptVolume& uncut, const SweptVolume& cut, double cut_at, std::size_t& early,
                                 VoxelKey up_to = std::numeric_limits<VoxelKey>::max()) {
  double lost = std::numeric_limits<double>::quiet_NaN();
  uncut.for_each_voxel([&](VoxelKey k, std::uint32_t head) {
    if (k > up_to) return;
    for (std::uint32_t n = head; n != SweptVolume::kNone && std::isnan(lost); n = uncut.node(n).next) {
      const OccupancyInterval& u = uncut.node(n).interval;
      if (u.t_begin > cut_at) continue;
      ++early;
      bool covered = false;
      for (std::uint32_t m = cut.first(k); m != SweptVolume::kNone && !covered; m = cut.node(m).next) {
        const OccupancyInterval& c = cut.node(m).interval;
        covered = c.t_begin <= u.t_begin && u.t_begin <= c.t_end && (c.t_begin < u.t_begin || c.label == u.label);
      }
      if (!covered) lost = u.t_begin;
    }
  });
  return lost;
}

TEST(CheckDrivenSweep, CutAtATimeItHoldsEveryBeginningBeforeIt) {
  // What the cut's exactness rests on (docs/DESIGN.md 6.3, "Earliest contact first"): cut at a
  // random time B of the window, the check-driven volume still holds, at every voxel, an interval
  // covering the beginning of each of the uncut one's intervals that begins by B — with its label
  // when it begins there — and its intervals are pieces of the full sweep's. It fails if the cut,
  // the walk's end or the broad phase's spans past the cut drop a stay that begins before it.
  const Fixture& f = fixture();
  std::mt19937 rng(23);
  std::uniform_real_distribution<double> when(0.0, 0.5);
  const int trials = test::scaled(32, 12);
  const CollisionOptions o{0.0, 0.0};
  CollisionChecker checker(kGrid, o);
  checker.prepare(f.robot);
  const WithoutContactTimes filter(checker);
  std::size_t early = 0, cut_some = 0;
  for (int trial = 0; trial < trials; ++trial) {
    const auto [from, to, t0] = random_window_near_the_arm(rng, trial % 2 == 0 ? 0.04 : 0.25);
    const double cut_at = t0 + when(rng);
    SweptVolume full(kGrid), uncut(kGrid), cut(kGrid);
    ASSERT_EQ(sweep_window(from, t0, to, t0 + 0.5, {}, full), SweepStatus::Ok);
    ASSERT_EQ(sweep_window(from, t0, to, t0 + 0.5, {}, uncut, &filter), SweepStatus::Ok);
    cut.cut_at_earliest_contact(cut_at);
    ASSERT_EQ(sweep_window(from, t0, to, t0 + 0.5, {}, cut, &filter), SweepStatus::Ok);
    ASSERT_EQ(cut.contact_bound(), cut_at);
    ASSERT_TRUE(pieces_of(cut, full)) << "trial " << trial;
    if (cut.samples() < uncut.samples()) ++cut_some;
    const double lost = first_uncovered_beginning(uncut, cut, cut_at, early);
    ASSERT_TRUE(std::isnan(lost)) << "trial " << trial << ": an interval beginning at " << lost - t0 << " s, cut at " << cut_at - t0 << " s";
  }
  EXPECT_GT(early, static_cast<std::size_t>(trials) * 10);
  // A quarter at least: the sanitized part's 12 trials cut 4 (under clang's draws), the whole 32 more.
  EXPECT_GT(cut_some, static_cast<std::size_t>(trials / 4));
}

// A filter that keeps whatever reaches time `arrival` or later, anywhere: a robot arriving then.
class ArrivesAt final : public SweepFilter, public StayFilter {
 public:
  explicit ArrivesAt(double arrival) : arrival_(arrival) {}
  [[nodiscard]] bool keep(const SpaceTimeBox& box) const noexcept override { return box.t_end >= arrival_; }
  [[nodiscard]] std::uint32_t tile_samples() const noexcept override { return CollisionChecker::kBroadPhaseTileSamples; }
  [[nodiscard]] const StayFilter* stay_filter() const noexcept override { return this; }
  [[nodiscard]] bool keep_stay(const Eigen::Vector3i&, double, double t_end) const noexcept override { return t_end >= arrival_; }

 private:
  double arrival_;
};

TEST(CheckDrivenSweep, CutJustBeforeTheRobotArrivesItHoldsTheStaysThatBeganBefore) {
  // The broad phase's spans past the cut (docs/DESIGN.md 6.3, "Earliest contact first"): random
  // loops moving across the window, a filter that keeps only what reaches time X (a robot arriving
  // then), the volume cut just before X. A stay that began by the cut and lasts into X is kept
  // although no span of its tile that begins by the cut is: the cut volume must cover the
  // beginning of every uncut interval that begins by the cut.
  std::mt19937 rng(29);
  std::uniform_real_distribution<double> where(-0.5, 0.5), when(0.1, 0.4), before(0.001, 0.02);
  const int trials = test::scaled(40, 12);
  std::size_t early = 0;
  for (int trial = 0; trial < trials; ++trial) {
    const Eigen::Vector3d centre = test::draw3(where, rng) + Eigen::Vector3d(0.0, 0.0, 1.0);
    CurveSet from = random_loop(rng, centre, 100);
    CurveSet to = from;
    const Eigen::Vector3d move = test::draw3(where, rng);
    for (Eigen::Vector3d& p : to.points) p += move;
    const double arrival = when(rng), cut_at = arrival - before(rng);
    const ArrivesAt filter(arrival);
    SweptVolume uncut(kGrid), cut(kGrid);
    ASSERT_EQ(sweep_window(from, 0.0, to, 0.5, {}, uncut, &filter), SweepStatus::Ok);
    cut.cut_at_earliest_contact(cut_at);
    ASSERT_EQ(sweep_window(from, 0.0, to, 0.5, {}, cut, &filter), SweepStatus::Ok);
    ASSERT_TRUE(pieces_of(cut, uncut)) << "trial " << trial;
    const double lost = first_uncovered_beginning(uncut, cut, cut_at, early);
    ASSERT_TRUE(std::isnan(lost)) << "trial " << trial << ": an interval beginning at " << lost << " s, cut at " << cut_at << " s";
  }
  EXPECT_GT(early, static_cast<std::size_t>(trials) * 10);
}

// Keeps every box and stay; a stay that begins at `first` in voxel `at` meets the robot then
// (contact_time `first`), one in voxel `later` only 10 ms after (contact_time first + 0.01), none
// other does: the least voxel at the first instant is `at` once the sweep reaches a stay there.
class MeetsAtTheStartIn final : public SweepFilter, public StayFilter {
 public:
  MeetsAtTheStartIn(double first, const Eigen::Vector3i& at, const Eigen::Vector3i& later) : first_(first), at_(at), later_(later) {}
  [[nodiscard]] bool keep(const SpaceTimeBox&) const noexcept override { return true; }
  [[nodiscard]] std::uint32_t tile_samples() const noexcept override { return CollisionChecker::kBroadPhaseTileSamples; }
  [[nodiscard]] const StayFilter* stay_filter() const noexcept override { return this; }
  [[nodiscard]] bool keep_stay(const Eigen::Vector3i&, double, double) const noexcept override { return true; }
  [[nodiscard]] double contact_time(const Eigen::Vector3i& voxel, double t_begin, double) const noexcept override {
    if (t_begin > first_) return std::numeric_limits<double>::infinity();
    return voxel == at_ ? first_ : voxel == later_ ? first_ + 0.01 : std::numeric_limits<double>::infinity();
  }

 private:
  double first_;
  Eigen::Vector3i at_, later_;
};

TEST(CheckDrivenSweep, CutAtTheLeastVoxelItHoldsEveryBeginningAtTheStartUpToIt) {
  // What the least-voxel cut's exactness rests on (docs/DESIGN.md 6.3, "The least voxel at the
  // first instant"): random loops moving up to 0.5 m across a half-second window, a filter by
  // which a stay beginning at the window's start meets the robot in one voxel, drawn from those
  // the loop occupies then. Cut at the window's start, the volume reports that voxel and still
  // covers, at every voxel not after it, the beginning of each of the full sweep's intervals that
  // begins by the cut (with its label), and adds fewer stays than without the least voxel; a
  // voxel that meets the robot only after the start does not become the least. It fails if the cut
  // drops the least voxel's own stays, ends a walk whose x can still fall, or takes a contact
  // after the start for one at it.
  std::mt19937 rng(37);
  std::uniform_real_distribution<double> where(-0.5, 0.5), step(-0.5, 0.5), unit(0.0, 1.0);
  const int trials = test::scaled(60, 16);
  std::size_t early = 0, fewer = 0;
  for (int trial = 0; trial < trials; ++trial) {
    const Eigen::Vector3d centre = test::draw3(where, rng) + Eigen::Vector3d(0.0, 0.0, 1.0);
    CurveSet from = random_loop(rng, centre, 100);
    std::reverse(from.labels.begin(), from.labels.end());  // the first wedge traced has the largest label: ties by label matter
    CurveSet to = from;
    const Eigen::Vector3d move = test::draw3(step, rng);
    for (Eigen::Vector3d& p : to.points) p += move;
    const double t0 = 2.0;
    SweptVolume full(kGrid), least(kGrid), cut(kGrid);
    ASSERT_EQ(sweep_window(from, t0, to, t0 + 0.5, {}, full), SweepStatus::Ok);
    std::vector<VoxelKey> at_start;
    full.for_each_voxel([&](VoxelKey k, std::uint32_t head) {
      bool begins_at_start = false;
      for (std::uint32_t n = head; n != SweptVolume::kNone; n = full.node(n).next) begins_at_start |= full.node(n).interval.t_begin == t0;
      if (begins_at_start) at_start.push_back(k);
    });
    ASSERT_FALSE(at_start.empty());
    std::sort(at_start.begin(), at_start.end());  // the check's voxel order
    const std::size_t pick = std::min(at_start.size() - 1, static_cast<std::size_t>(unit(rng) * static_cast<double>(at_start.size())));
    const VoxelKey meets = at_start[pick];
    const MeetsAtTheStartIn filter(t0, unpack_voxel(meets), unpack_voxel(at_start[pick / 2]));  // `later` before `meets` (or it)
    least.cut_at_earliest_contact(t0, t0);
    ASSERT_EQ(sweep_window(from, t0, to, t0 + 0.5, {}, least, &filter), SweepStatus::Ok);
    cut.cut_at_earliest_contact(t0);
    ASSERT_EQ(sweep_window(from, t0, to, t0 + 0.5, {}, cut, &filter), SweepStatus::Ok);
    ASSERT_TRUE(pieces_of(least, full)) << "trial " << trial;
    Eigen::Vector3i reported;
    ASSERT_TRUE(least.least_contact_voxel(reported)) << "trial " << trial;
    ASSERT_EQ(pack_voxel(reported.x(), reported.y(), reported.z()), meets) << "trial " << trial;
    if (least.samples() < cut.samples()) ++fewer;
    // Every interval of the full sweep that begins by the cut, in a voxel not after the least one.
    const double lost = first_uncovered_beginning(full, least, t0 + least.merge_slack(), early, meets);
    ASSERT_TRUE(std::isnan(lost)) << "trial " << trial << ": an interval beginning at " << lost - t0 << " s lost";
  }
  EXPECT_GT(early, static_cast<std::size_t>(trials) * 10);
  EXPECT_GT(fewer, static_cast<std::size_t>(trials / 2));
}

// The checker's narrow phase asked per stay through the virtual keep_stay (its mask index
// computed from the voxel afresh each time), as before add_path read the mask in line.
class AskedPerStay final : public StayFilter {
 public:
  explicit AskedPerStay(const CollisionChecker& checker) : checker_(checker) {}
  [[nodiscard]] bool keep_stay(const Eigen::Vector3i& voxel, double t_begin, double t_end) const noexcept override {
    return checker_.keep_stay(voxel, t_begin, t_end);
  }

 private:
  const CollisionChecker& checker_;
};

// Whether two volumes hold the same voxels with the same interval lists, in the same order.
bool same_volume(const SweptVolume& a, const SweptVolume& b) {
  if (a.voxel_count() != b.voxel_count() || a.interval_count() != b.interval_count() || a.samples() != b.samples()) return false;
  bool same = true;
  a.for_each_voxel([&](VoxelKey k, std::uint32_t head) {
    std::uint32_t m = b.first(k);
    for (std::uint32_t n = head; n != SweptVolume::kNone && same; n = a.node(n).next, m = b.node(m).next) {
      if (m == SweptVolume::kNone) {
        same = false;
        break;
      }
      const OccupancyInterval &x = a.node(n).interval, &y = b.node(m).interval;
      same = x.t_begin == y.t_begin && x.t_end == y.t_end && x.label == y.label;
    }
    same = same && m == SweptVolume::kNone;
  });
  return same;
}

TEST(CheckDrivenSweep, TheInLineNarrowPhaseAddsExactlyTheStaysKeepStayKeeps) {
  // add_path reads the checker's NearRobotMask itself, its mask index stepped along the walk
  // (docs/DESIGN.md 6.3). Against the same paths with keep_stay asked of every stay: random paths
  // near and through the real UR5's sweep (some along an axis, some starting outside the mask's
  // box and crossing into it, some with gaps between kept spans), with a 3 cm margin and a 0.05 s
  // tolerance and without, each volume equal interval for interval.
  const Fixture& f = fixture();
  const std::vector<Eigen::Vector3i> robot_voxels = voxels_of(f.robot);
  std::mt19937 rng(15);
  std::uniform_int_distribution<std::size_t> pick(0, robot_voxels.size() - 1);
  std::uniform_real_distribution<double> jitter(-0.06, 0.06), far(-0.6, 0.6), when(-0.5, 6.0), length(0.0, 1.0), unit(0.0, 1.0);
  std::uniform_int_distribution<int> axis(0, 2), kind(0, 3);
  std::uniform_int_distribution<std::uint32_t> span_count(1, 64);
  const int trials = test::scaled(6000, 1500);
  for (const CollisionOptions o : {CollisionOptions{0.0, 0.0}, CollisionOptions{0.03, 0.05}}) {
    CollisionChecker checker(kGrid, o);
    checker.prepare(f.robot);
    ASSERT_NE(checker.near_robot_mask(), nullptr);
    const AskedPerStay per_stay(checker);
    ASSERT_EQ(per_stay.near_robot_mask(), nullptr);
    std::size_t kept = 0, refused = 0, started_outside = 0;
    const NearRobotMask& mask = *checker.near_robot_mask();
    for (int trial = 0; trial < trials; ++trial) {
      const Eigen::Vector3i r = robot_voxels[pick(rng)];
      const Eigen::Vector3d near = voxel_center(pack_voxel(r.x(), r.y(), r.z()), kGrid);
      const int k = kind(rng);
      const Eigen::Vector3d p0 = near + (k == 3 ? test::draw3(far, rng) : test::draw3(jitter, rng));
      const Eigen::Vector3d direction = test::draw3(jitter, rng).normalized();
      Eigen::Vector3d d = direction * length(rng);
      if (k == 0) {
        const int along = axis(rng);
        d = Eigen::Vector3d::Unit(along) * (length(rng) - 0.5);
      }
      const Eigen::Vector3d p1 = k == 3 ? near : p0 + d;
      const double t0 = when(rng), t1 = t0 + 0.5 * unit(rng);
      PathSpans spans{};
      if (kind(rng) == 0) spans = {span_count(rng), std::uniform_int_distribution<std::uint64_t>()(rng)};
      SweptVolume in_line(kGrid), asked(kGrid);
      in_line.add_path(p0, p1, t0, t1, 7, 0.02, spans, &checker);
      asked.add_path(p0, p1, t0, t1, 7, 0.02, spans, &per_stay);
      ASSERT_TRUE(same_volume(in_line, asked)) << "trial " << trial << ", margin " << o.safety_margin_m;
      SweptVolume all(kGrid);
      all.add_path(p0, p1, t0, t1, 7, 0.02, spans);
      kept += in_line.samples();
      refused += all.samples() - in_line.samples();
      VoxelKey first = 0;
      ASSERT_TRUE(voxel_of(p0, kGrid, first));
      const Eigen::Vector3i m = unpack_voxel(first) - mask.origin;
      const bool outside = (m.array() < 0).any() || (m.array() >= mask.size.array()).any();
      started_outside += outside && in_line.samples() > 0 ? 1U : 0U;  // crossed into the box and kept some
    }
    // Both answers occur often, and paths from outside the mask's box cross into it.
    EXPECT_GT(kept, static_cast<std::size_t>(trials)) << "margin " << o.safety_margin_m;
    EXPECT_GT(refused, static_cast<std::size_t>(trials)) << "margin " << o.safety_margin_m;
    EXPECT_GT(started_outside, 0U) << "margin " << o.safety_margin_m;
  }
}

TEST(CheckDrivenSweep, WithoutAPreparedRobotEverythingIsKept) {
  const CollisionChecker checker(kGrid, {});
  EXPECT_TRUE(checker.keep({Eigen::Vector3d::Zero(), Eigen::Vector3d::Ones(), 0.0, 1.0}));
}

TEST(CheckDrivenSweep, AnEmptyRobotSweepHasNothingToMeet) {
  const SweptVolume empty(kGrid, 0.1);
  CollisionChecker checker(kGrid, {0.05, 0.05});
  checker.prepare(empty);
  EXPECT_FALSE(checker.keep({Eigen::Vector3d::Zero(), Eigen::Vector3d::Ones(), 0.0, 1.0}));
  EXPECT_FALSE(checker.keep_stay(Eigen::Vector3i::Zero(), 0.0, 1.0));
  EXPECT_FALSE(checker.robot_ever_near(Eigen::Vector3i::Zero()));
  EXPECT_FALSE(checker.robot_within(Eigen::Vector3d::Zero(), 1.0));
  // Prepared for another spacing, it cannot judge, and keeps everything.
  const SweptVolume other(2 * kGrid, 0.1);
  checker.prepare(other);
  EXPECT_TRUE(checker.keep({Eigen::Vector3d::Zero(), Eigen::Vector3d::Ones(), 0.0, 1.0}));
}

}  // namespace
}  // namespace sweepwatch
