#include "sweepwatch/sweep/sweep.hpp"

#include <map>
#include <random>
#include <set>

#include <gtest/gtest.h>

#include "sweepwatch/human/boundary_curves.hpp"
#include "test_support.hpp"
#include "sequenced_draws.hpp"

namespace sweepwatch {
namespace {

Eigen::Vector3d bilinear(const Eigen::Vector3d& a0, const Eigen::Vector3d& b0, const Eigen::Vector3d& a1, const Eigen::Vector3d& b1,
                         double s, double v) {
  return (1 - v) * ((1 - s) * a0 + s * b0) + v * ((1 - s) * a1 + s * b1);
}

TEST(Sweep, PatchPointsAreLessThanASpacingApartAtEveryInstantWithExactEnds) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-0.5, 0.5);
  auto rnd = [&] { return test::draw3(u, rng); };
  for (int n = 0; n < 50; ++n) {
    const Eigen::Vector3d a0 = rnd(), b0 = rnd(), a1 = rnd(), b1 = rnd();
    const double h = 0.01;
    const PatchGrid g{a0, b0, a1, b1, samples_for(std::max((b0 - a0).norm(), (b1 - a1).norm()), h)};
    for (const double v : {0.0, 0.3, 0.5, 1.0})
      for (std::uint32_t is = 0; is < g.n_s; ++is) {
        const double s = double(is) / (g.n_s - 1);
        const Eigen::Vector3d p = (1 - v) * g.point(is, false) + v * g.point(is, true);
        ASSERT_TRUE(p.isApprox(bilinear(a0, b0, a1, b1, s, v), 1e-12) || p.isZero(1e-12));
        if (is > 0) {
          ASSERT_LT((p - ((1 - v) * g.point(is - 1, false) + v * g.point(is - 1, true))).norm(), h);
        }
      }
    EXPECT_EQ(g.point(0, false), a0);
    EXPECT_EQ(g.point(g.n_s - 1, false), b0);
    EXPECT_EQ(g.point(0, true), a1);
    EXPECT_EQ(g.point(g.n_s - 1, true), b1);
  }
}

TEST(SweptVolume, APathOccupiesEveryVoxelItCrossesExactlyWhileItIsThere) {
  // Brute force: the path sampled at 200,001 instants. Every instant's voxel holds that instant;
  // every traced voxel is one the samples visit (or a corner the path grazes between two of
  // them), and its interval begins and ends within one sample step of the samples' first and
  // last instant there.
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-0.4, 0.4);
  const double h = 0.01;
  for (int trial = 0; trial < 30; ++trial) {
    const Eigen::Vector3d p0 = test::draw3(u, rng);
    const Eigen::Vector3d p1 = trial % 5 == 0 ? p0 + Eigen::Vector3d(0.0, 0.0, u(rng) * 0.1) : test::draw3(u, rng);
    const double t0 = 2.0, t1 = 2.0 + 0.5 * (1.0 + u(rng));
    SweptVolume v(h);
    v.add_path(p0, p1, t0, t1, 7, 0.0);
    constexpr int kSteps = 200000;
    std::map<VoxelKey, std::pair<double, double>> seen;
    for (int k = 0; k <= kSteps; ++k) {
      const double s = double(k) / kSteps;
      const double t = k == kSteps ? t1 : t0 + s * (t1 - t0);
      VoxelKey key = 0;
      ASSERT_TRUE(voxel_of((1 - s) * p0 + s * p1, h, key));
      auto [it, fresh] = seen.try_emplace(key, t, t);
      it->second.second = t;
      const std::uint32_t head = v.first(key);
      ASSERT_NE(head, SweptVolume::kNone) << trial << " " << k;
      ASSERT_LE(v.node(head).interval.t_begin, t + 1e-9);
      ASSERT_GE(v.node(head).interval.t_end, t - 1e-9);
    }
    const double step = (t1 - t0) / kSteps;
    std::size_t grazed = 0;
    v.for_each_voxel([&](VoxelKey key, std::uint32_t head) {
      EXPECT_EQ(v.node(head).next, SweptVolume::kNone);
      EXPECT_EQ(v.node(head).interval.label, 7U);
      const auto it = seen.find(key);
      if (it == seen.end()) {
        ++grazed;
        EXPECT_LE(v.node(head).interval.t_end - v.node(head).interval.t_begin, step);
        return;
      }
      EXPECT_NEAR(v.node(head).interval.t_begin, it->second.first, step + 1e-12);
      EXPECT_NEAR(v.node(head).interval.t_end, it->second.second, step + 1e-12);
    });
    EXPECT_LE(grazed, 2U);
    EXPECT_EQ(v.voxel_count(), seen.size() + grazed);
  }
}

// Records what add_path asks of a narrow phase, and keeps the voxels with an even x.
class EvenX final : public StayFilter {
 public:
  mutable std::map<VoxelKey, std::pair<double, double>> asked;
  [[nodiscard]] bool keep_stay(const Eigen::Vector3i& v, double t_begin, double t_end) const noexcept override {
    asked[pack_voxel(v.x(), v.y(), v.z())] = {t_begin, t_end};
    return v.x() % 2 == 0;
  }
};

TEST(SweptVolume, APathWithSpansAddsTheFullTracesStaysThatReachAKeptSpanBitForBit) {
  // Oracle: the same path traced whole (a straight path enters a voxel once: one stay each).
  // With spans, every stay added is the whole trace's, bit for bit; every stay of the whole trace
  // whose stretched interval lies within a kept span (1e-6 of the window inside it) is added, and
  // none that lies 1e-6 or more outside every kept span. A narrow phase is asked about every stay
  // that reaches a kept span, widened by the merge slack, and decides alone.
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(-0.4, 0.4), unit(0.0, 1.0);
  const double h = 0.01;
  const double slack = 0.1 + SweptVolume::kTouchTolerance_s;
  int reached = 0, dropped = 0, walked_part = 0;
  for (int trial = 0; trial < 400; ++trial) {
    const Eigen::Vector3d p0 = test::draw3(u, rng);
    const Eigen::Vector3d p1 = trial % 7 == 0 ? p0 + Eigen::Vector3d(0.0, 0.0, 0.03 * unit(rng)) : test::draw3(u, rng);
    const double t0 = 1.0, t1 = 1.0 + 0.5 * unit(rng), stretch = trial % 3 == 0 ? 0.0 : 1.0 / 30.0;
    const auto count = 1 + static_cast<std::uint32_t>(rng() % 64);
    const auto high = static_cast<std::uint64_t>(rng());
    PathSpans spans{count, (high << 32) | rng()};
    if (trial % 2 == 0) {  // one run of kept spans
      const auto a = static_cast<std::uint32_t>(rng() % spans.count), b = a + static_cast<std::uint32_t>(rng() % (spans.count - a));
      spans.kept = 0;
      for (std::uint32_t k = a; k <= b; ++k) spans.kept |= std::uint64_t{1} << k;
    }
    SweptVolume whole(h, 0.1), part(h, 0.1), filtered(h, 0.1);
    whole.add_path(p0, p1, t0, t1, 3, stretch);
    part.add_path(p0, p1, t0, t1, 3, stretch, spans);
    EvenX even;
    filtered.add_path(p0, p1, t0, t1, 3, stretch, spans, &even);
    ASSERT_EQ(whole.interval_count(), whole.voxel_count());
    walked_part += part.voxel_count() < whole.voxel_count() ? 1 : 0;
    const double span = t1 - t0;
    whole.for_each_voxel([&](VoxelKey key, std::uint32_t head) {
      const OccupancyInterval& want = whole.node(head).interval;
      const double w0 = (want.t_begin - t0) / span * spans.count, w1 = (want.t_end - t0) / span * spans.count;
      bool inside = false, near = false;
      for (std::uint32_t k = 0; k < spans.count; ++k) {
        if (!((spans.kept >> k) & 1U)) continue;
        const double lo = k == 0 ? -1e9 : k, hi = k + 1 == spans.count ? 1e9 : k + 1;
        inside = inside || (w1 > lo + 1e-6 * spans.count && w0 < hi - 1e-6 * spans.count);
        near = near || (w1 > lo - 1e-6 * spans.count && w0 < hi + 1e-6 * spans.count);
      }
      const std::uint32_t got = part.first(key);
      if (inside) {
        ASSERT_NE(got, SweptVolume::kNone) << "trial " << trial;
      }
      if (!near) {
        ASSERT_EQ(got, SweptVolume::kNone) << "trial " << trial;
      }
      const Eigen::Vector3i v = unpack_voxel(key);
      if (got != SweptVolume::kNone) {
        ++reached;
        const OccupancyInterval& kept = part.node(got).interval;
        ASSERT_EQ(kept.t_begin, want.t_begin);
        ASSERT_EQ(kept.t_end, want.t_end);
        ASSERT_EQ(kept.label, want.label);
        ASSERT_EQ(part.node(got).next, SweptVolume::kNone);
        const auto it = even.asked.find(key);
        ASSERT_NE(it, even.asked.end()) << "trial " << trial;
        ASSERT_EQ(it->second.first, want.t_begin - slack);
        ASSERT_EQ(it->second.second, want.t_end + slack);
        const std::uint32_t f = filtered.first(key);
        ASSERT_EQ(f != SweptVolume::kNone, v.x() % 2 == 0) << "trial " << trial;
        if (f != SweptVolume::kNone) {
          ASSERT_EQ(filtered.node(f).interval.t_begin, want.t_begin);
        }
        dropped += f == SweptVolume::kNone ? 1 : 0;
      } else {
        ASSERT_EQ(filtered.first(key), SweptVolume::kNone);
        ASSERT_EQ(even.asked.count(key), 0U);
      }
    });
    ASSERT_EQ(part.voxel_count(), even.asked.size());
  }
  EXPECT_GT(walked_part, 100);  // spans left out stays often
  EXPECT_GT(reached, 1000);
  EXPECT_GT(dropped, 100);
}

CurveSet square(double x, double size = 0.1) {
  CurveSet c;
  c.points = {{x, 0, 0}, {x, size, 0}, {x, size, size}, {x, 0, size}};
  c.labels = {1, 2, 3, 4};
  c.curves = {{0, 4, true}};
  return c;
}

CurveSet curves_of_walk() {
  CurveSet c = make_human_curve_set();
  EXPECT_EQ(build_human_curves(test::cmu_walk().frames[60], default_adult_profile(), c), CurveStatus::Ok);
  return c;
}

std::set<VoxelKey> keys_of(const SweptVolume& v) {
  std::set<VoxelKey> k;
  v.for_each_voxel([&](VoxelKey key, std::uint32_t) { k.insert(key); });
  return k;
}

TEST(Sweep, StaticPoseSweepsOnlyItsOwnSurface) {
  const SweepOptions no_caps{.interior = false};
  const CurveSet c = curves_of_walk();
  SweptVolume still(0.01);
  const CurveSet poses[2] = {c, c};
  const double times[2] = {1.0, 1.5};
  ASSERT_EQ(sweep_sequence(poses, times, no_caps, still), SweepStatus::Ok);
  SweptVolume single(0.01);
  ASSERT_EQ(sweep_sequence(std::span<const CurveSet>(poses, 1), std::span<const double>(times, 1), no_caps, single), SweepStatus::Ok);
  EXPECT_EQ(keys_of(still), keys_of(single));
  still.for_each_voxel([&](VoxelKey, std::uint32_t head) {
    EXPECT_EQ(still.node(head).next, SweptVolume::kNone);
    EXPECT_EQ(still.node(head).interval.t_begin, 1.0);
    EXPECT_EQ(still.node(head).interval.t_end, 1.5);
  });
}

TEST(Sweep, CoverageOfTheExactRuledSurfaceInSpaceAndTime) {
  // Two real poses 37 ms apart (the paper's frame period), swept at 10 mm: every point of the
  // exact ruled surfaces lies within half a voxel diagonal of an occupied voxel whose interval
  // contains its time.
  const double h = 0.01;
  const Recording& walk = test::cmu_walk();
  CurveSet c0 = make_human_curve_set(), c1 = make_human_curve_set();
  ASSERT_EQ(build_human_curves(walk.frames[100], default_adult_profile(), c0), CurveStatus::Ok);
  ASSERT_EQ(build_human_curves(walk.frames[104], default_adult_profile(), c1), CurveStatus::Ok);
  const double t0 = 10.0, t1 = 10.037;
  SweptVolume v(h);
  ASSERT_EQ(sweep_between(c0, t0, c1, t1, {}, v), SweepStatus::Ok);
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const double half_diagonal = 0.5 * std::sqrt(3.0) * h;
  int checked = 0;
  for (const Curve& curve : c0.curves) {
    for (std::uint32_t k = 0; k < curve.segments(); ++k) {
      const std::uint32_t i = curve.first + k, j = curve.first + (k + 1) % curve.count;
      for (int n = 0; n < 40; ++n) {
        const double s = u(rng), w = u(rng);
        const Eigen::Vector3d p = bilinear(c0.points[i], c0.points[j], c1.points[i], c1.points[j], s, w);
        const double t = t0 + w * (t1 - t0);
        bool covered = false;
        const Eigen::Vector3i base = (p / h).array().floor().cast<int>();
        for (int dx = -1; dx <= 1 && !covered; ++dx)
          for (int dy = -1; dy <= 1 && !covered; ++dy)
            for (int dz = -1; dz <= 1 && !covered; ++dz) {
              const Eigen::Vector3i k3 = base + Eigen::Vector3i(dx, dy, dz);
              const Eigen::Vector3d lo = k3.cast<double>() * h;
              const Eigen::Vector3d nearest = p.cwiseMax(lo).cwiseMin(lo + Eigen::Vector3d::Constant(h));
              if ((nearest - p).norm() > half_diagonal) continue;
              for (auto x = v.first(pack_voxel(k3.x(), k3.y(), k3.z())); x != SweptVolume::kNone; x = v.node(x).next)
                if (v.node(x).interval.t_begin <= t && t <= v.node(x).interval.t_end) covered = true;
            }
        ASSERT_TRUE(covered) << "segment " << i << " s=" << s << " v=" << w;
        ++checked;
      }
    }
  }
  EXPECT_GT(checked, 2000);
}

TEST(Sweep, CapsCloseFirstAndLastPose) {
  SweptVolume capped(0.01), open(0.01);
  const CurveSet poses[2] = {square(0.0), square(0.2)};
  const double times[2] = {0.0, 1.0};
  ASSERT_EQ(sweep_sequence(poses, times, {}, capped), SweepStatus::Ok);
  ASSERT_EQ(sweep_sequence(poses, times, {.interior = false}, open), SweepStatus::Ok);
  // The centre of the first square is covered only with caps, at t = 0.
  const VoxelKey centre = pack_voxel(0, 5, 5);
  EXPECT_EQ(open.first(centre), SweptVolume::kNone);
  ASSERT_NE(capped.first(centre), SweptVolume::kNone);
  EXPECT_EQ(capped.node(capped.first(centre)).interval.t_begin, 0.0);
}

TEST(Sweep, BadInputIsAStatusNotACrash) {
  SweptVolume v(0.01);
  CurveSet bad = square(0.0);
  bad.points[2].y() = std::nan("");
  EXPECT_EQ(sweep_between(square(0.0), 0.0, bad, 1.0, {}, v), SweepStatus::NonFinite);
  EXPECT_EQ(sweep_between(square(0.0), 1.0, square(0.1), 1.0, {}, v), SweepStatus::TimeNotIncreasing);
  CurveSet other = square(0.0);
  other.curves[0].count = 3;
  EXPECT_EQ(sweep_between(square(0.0), 0.0, other, 1.0, {}, v), SweepStatus::LayoutMismatch);
  EXPECT_EQ(sweep_between(square(0.0), 0.0, square(5000.0), 1.0, {}, v), SweepStatus::PatchTooLarge);
  EXPECT_TRUE(v.empty());
}

TEST(SweptVolume, IntervalsMergeOnlyWhenTheyTouch) {
  SweptVolume v(0.01);
  const Eigen::Vector3d p(0.005, 0.005, 0.005);
  v.add(p, 1.0, 2.0, 7);
  v.add(p, 2.0, 3.0, 8);  // touches: merged
  v.add(p, 5.0, 6.0, 9);  // separate
  v.add(p, 0.5, 1.0, 3);  // extends the first backwards: takes its label
  ASSERT_EQ(v.voxel_count(), 1U);
  ASSERT_EQ(v.interval_count(), 2U);
  std::vector<OccupancyInterval> ivs;
  for (auto i = v.first(pack_voxel(0, 0, 0)); i != SweptVolume::kNone; i = v.node(i).next) ivs.push_back(v.node(i).interval);
  std::sort(ivs.begin(), ivs.end(), [](auto& a, auto& b) { return a.t_begin < b.t_begin; });
  EXPECT_EQ(ivs[0].t_begin, 0.5);
  EXPECT_EQ(ivs[0].t_end, 3.0);
  EXPECT_EQ(ivs[0].label, 3U);
  EXPECT_EQ(ivs[1].t_begin, 5.0);
  v.add({std::nan(""), 0, 0}, 0, 1, 0);
  v.add({1e9, 0, 0}, 0, 1, 0);
  EXPECT_EQ(v.rejected_samples(), 2U);
  EXPECT_THROW(SweptVolume(0.001), std::invalid_argument);
  EXPECT_THROW(SweptVolume(0.06), std::invalid_argument);
}

TEST(VoxelGrid, PackUnpackRoundTripAtTheLimits) {
  for (std::int64_t i : {-kVoxelIndexLimit, std::int64_t{-1}, std::int64_t{0}, std::int64_t{1}, kVoxelIndexLimit})
    for (std::int64_t j : {-kVoxelIndexLimit, std::int64_t{0}, kVoxelIndexLimit}) {
      const Eigen::Vector3i back = unpack_voxel(pack_voxel(i, j, -i));
      EXPECT_EQ(back, Eigen::Vector3i(int(i), int(j), int(-i)));
    }
  VoxelKey k = 0;
  EXPECT_TRUE(voxel_of({-0.001, 0.0, 0.0199}, 0.01, k));
  EXPECT_EQ(unpack_voxel(k), Eigen::Vector3i(-1, 0, 1));
  EXPECT_FALSE(voxel_of({std::nan(""), 0, 0}, 0.01, k));
}

}  // namespace
}  // namespace sweepwatch
