#include "sweepwatch/robot/robot_model.hpp"

#include <cmath>
#include <random>
#include <sstream>

#include <gtest/gtest.h>

#include "sweepwatch/core/input_error.hpp"
#include "sweepwatch/robot/joint_trajectory.hpp"
#include "test_support.hpp"

namespace sweepwatch {
namespace {

const char* kMovements[] = {"Movement_No1", "Movement_No2", "Movement_No8_Singularity_Free_1", "Movement_No9_Singularity_Free_NoDist"};

TEST(RobotModel, Ur5ForwardKinematicsMatchesTheControllersLoggedTcp) {
  // Oracle: the real UR5's own TCP log (base frame, no tool), every complete row of every movement.
  const RobotModel ur = ur5();
  std::size_t compared = 0;
  double worst = 0.0;
  for (const char* m : kMovements) {
    std::string dir = "robot/ur5_recorded/";
    dir.append(m).append("/");
    const CsvTable q = read_numeric_csv(test::data_file(dir + "log_q_actual.csv"), 7);
    const CsvTable tcp = read_numeric_csv(test::data_file(dir + "log_tool_vector.csv"), 7);
    // The two logs are sampled together (timestamps agree to well under a period) but may have
    // different lengths: pair rows by nearest time.
    std::size_t j = 0;
    for (const auto& row : q.rows) {
      while (j + 1 < tcp.rows.size() && std::abs(tcp.rows[j + 1][0] - row[0]) < std::abs(tcp.rows[j][0] - row[0])) ++j;
      if (std::abs(tcp.rows[j][0] - row[0]) > 0.002) continue;
      JointVector qv;
      for (int k = 0; k < 6; ++k) qv[k] = row[static_cast<std::size_t>(k + 1)];
      const Eigen::Vector3d p = flange_in_base(ur, qv).translation();
      const Eigen::Vector3d logged(tcp.rows[j][1], tcp.rows[j][2], tcp.rows[j][3]);
      worst = std::max(worst, (p - logged).norm());
      ++compared;
    }
  }
  EXPECT_GT(compared, 8000U);
  EXPECT_LT(worst, 1e-3) << "worst TCP position error " << worst << " m over " << compared << " rows";
  std::cout << "UR5 FK vs controller TCP: worst " << worst * 1e6 << " um over " << compared << " rows\n";
}

TEST(RobotModel, Ur5OrientationMatchesTheLoggedAxisAngle) {
  const RobotModel ur = ur5();
  const CsvTable q = read_numeric_csv(test::data_file("robot/ur5_recorded/Movement_No2/log_q_actual.csv"), 7);
  const CsvTable tcp = read_numeric_csv(test::data_file("robot/ur5_recorded/Movement_No2/log_tool_vector.csv"), 7);
  ASSERT_EQ(q.rows.size(), tcp.rows.size());
  for (std::size_t i = 0; i < q.rows.size(); i += 50) {
    JointVector qv;
    for (int k = 0; k < 6; ++k) qv[k] = q.rows[i][static_cast<std::size_t>(k + 1)];
    const Eigen::Vector3d rv(tcp.rows[i][4], tcp.rows[i][5], tcp.rows[i][6]);
    const Eigen::Matrix3d logged = Eigen::AngleAxisd(rv.norm(), rv.normalized()).toRotationMatrix();
    const Eigen::Matrix3d R = flange_in_base(ur, qv).linear();
    EXPECT_LT(Eigen::AngleAxisd(R.transpose() * logged).angle(), 1e-3) << i;
  }
}

TEST(RobotModel, CutShortLastLineIsReportedNotCrashedOn) {
  const std::string dir = "robot/ur5_recorded/Movement_No9_Singularity_Free_NoDist/";
  std::size_t cut = 0;
  const JointTrajectory tr = read_joint_trajectory_csv(test::data_file(dir + "log_q_actual.csv"), &cut);
  EXPECT_EQ(cut, 2736U);  // "21.880000, 2.084700, -2.199496, -1.647819, 0.14930" (no newline)
  EXPECT_EQ(tr.t.size(), 2735U);
  const CsvTable tcp = read_numeric_csv(test::data_file(dir + "log_tool_vector.csv"), 7);
  EXPECT_TRUE(tcp.last_line_cut_short);
  EXPECT_EQ(tcp.last_line, 2723U);  // seven numbers, the last cut to "-0.70640": still dropped
  EXPECT_EQ(tcp.rows.size(), 2722U);
}

TEST(RobotModel, BaseFrameMovesEverythingRigidly) {
  RobotModel ur = ur5();
  const JointVector q = (JointVector() << 0.3, -1.2, 1.4, -0.5, 1.1, 0.2).finished();
  RobotPose at_origin;
  forward_kinematics(ur, q, at_origin);
  ur.T_world_base = Eigen::Translation3d(1.0, 0.5, 0.8) * Eigen::AngleAxisd(0.9, Eigen::Vector3d::UnitZ());
  RobotPose placed;
  forward_kinematics(ur, q, placed);
  EXPECT_TRUE(placed.flange.isApprox(ur.T_world_base * at_origin.flange, 1e-12));
  EXPECT_TRUE(at_origin.flange.isApprox(flange_in_base(ur, q), 1e-12));
}

TEST(RobotModel, BuiltinsAndUnknownName) {
  EXPECT_EQ(builtin_robot("ur10e").name, "ur10e");
  EXPECT_NEAR(ur10e().tip.translation().z(), 0.11655, 1e-12);
  EXPECT_THROW(builtin_robot("kuka"), std::invalid_argument);
  // Zero-angle UR5: the flange is stretched out along −x of the base (a2 + a3 = −0.817 m).
  const Eigen::Vector3d p = flange_in_base(ur5(), JointVector::Zero()).translation();
  EXPECT_NEAR(p.x(), -0.425 - 0.39225, 1e-12);
}

// A URDF equivalent to a chain model, written from its joint origins (xyz + rpy).
std::string urdf_of(const RobotModel& m) {
  std::ostringstream s;
  s.precision(17);
  s << "<robot name=\"dh_copy\">\n<link name=\"base\"/>\n";
  auto origin = [&s](const Eigen::Isometry3d& T) {
    const Eigen::Vector3d ypr = T.linear().eulerAngles(2, 1, 0);
    s << "<origin xyz=\"" << T.translation().x() << " " << T.translation().y() << " " << T.translation().z() << "\" rpy=\""
      << ypr[2] << " " << ypr[1] << " " << ypr[0] << "\"/>";
  };
  for (std::size_t i = 0; i < kRobotDof; ++i) {
    s << "<link name=\"l" << i << "\"><collision><geometry><cylinder radius=\"" << 0.03 + 0.01 * static_cast<double>(i)
      << "\" length=\"0.1\"/></geometry></collision></link>\n";
    s << "<joint name=\"j" << i << "\" type=\"revolute\"><parent link=\"";
    if (i == 0) {
      s << "base";
    } else {
      s << "l" << i - 1;
    }
    s << "\"/><child link=\"l" << i << "\"/>";
    origin(m.joints[i].origin);
    s << "<axis xyz=\"0 0 1\"/><limit lower=\"-6.28\" upper=\"6.28\" effort=\"1\" velocity=\"1\"/></joint>\n";
  }
  s << "<link name=\"flange\"/><joint name=\"tool\" type=\"fixed\"><parent link=\"l5\"/><child link=\"flange\"/>";
  origin(m.tip);
  s << "</joint>\n</robot>\n";
  return s.str();
}

TEST(RobotModel, UrdfChainAgreesWithDh) {
  test::TempDir dir;
  const RobotModel dh = ur5();
  test::write_file(dir / "ur5.urdf", urdf_of(dh));
  const RobotModel urdf = load_urdf_robot(dir / "ur5.urdf", "base", "flange");
  EXPECT_DOUBLE_EQ(urdf.link_radius_m[0], 0.03);
  EXPECT_DOUBLE_EQ(urdf.link_radius_m[5], 0.08);
  EXPECT_NEAR(urdf.joints[0].upper_rad, 6.28, 1e-12);
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> angle(-M_PI, M_PI);
  for (int n = 0; n < 200; ++n) {
    JointVector q;
    for (int k = 0; k < 6; ++k) q[k] = angle(rng);
    EXPECT_TRUE(flange_in_base(urdf, q).isApprox(flange_in_base(dh, q), 1e-9)) << n;
  }
}

TEST(RobotModel, UrdfErrorsNameTheProblem) {
  test::TempDir dir;
  test::write_file(dir / "ur5.urdf", urdf_of(ur5()));
  auto err = [&](const std::string& base, const std::string& tip) {
    try {
      load_urdf_robot(dir / "ur5.urdf", base, tip);
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_NE(err("base", "nope").find("link nope: no such link"), std::string::npos);
  EXPECT_NE(err("base", "l3").find("4 revolute joints between base and l3, expected 6"), std::string::npos) << err("base", "l3");
  test::write_file(dir / "bad.urdf", "<robot name=\"x\"><link name=\"a\"/>");
  EXPECT_THROW(load_urdf_robot(dir / "bad.urdf", "a", "a"), InputError);
  // urdfdom would take this malformed xyz as a printf format (fuzz_urdf's finding: '%n' crashed it).
  test::write_file(dir / "format.urdf", "<robot name=\"x\">\n<link name=\"a\"/>\n<joint name=\"j\"><origin xyz=\"%n\"/></joint></robot>\n");
  std::string what;
  try {
    (void)load_urdf_robot(dir / "format.urdf", "a", "a");
  } catch (const InputError& e) {
    what = e.what();
  }
  EXPECT_NE(what.find("format.urdf:3"), std::string::npos) << what;
  EXPECT_NE(what.find("'%'"), std::string::npos) << what;
}

TEST(JointTrajectory, InterpolatesLinearlyAndHoldsTheEnds) {
  JointTrajectory tr;
  tr.t = {1.0, 2.0, 4.0};
  tr.q = {JointVector::Zero(), JointVector::Constant(1.0), JointVector::Constant(3.0)};
  EXPECT_TRUE(tr.at(1.5).isApprox(JointVector::Constant(0.5)));
  EXPECT_TRUE(tr.at(3.0).isApprox(JointVector::Constant(2.0)));
  EXPECT_EQ(tr.at(2.0), JointVector::Constant(1.0));
  EXPECT_EQ(tr.at(0.0), JointVector::Zero());
  EXPECT_EQ(tr.at(9.0), JointVector::Constant(3.0));
  EXPECT_DOUBLE_EQ(tr.duration(), 3.0);
  JointTrajectory other = tr;
  other.q[1][3] += 1e-9;
  EXPECT_NE(tr.hash(), other.hash());
}

TEST(JointTrajectory, BadCsvNamesLineAndColumn) {
  test::TempDir dir;
  auto err = [&](const std::string& text) {
    test::write_file(dir / "q.csv", text);
    try {
      read_joint_trajectory_csv(dir / "q.csv");
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  const std::string row0 = "0.0, 1, 2, 3, 4, 5, 6\n";
  EXPECT_NE(err(row0 + "0.008, 1, 2, nan, 4, 5, 6\n").find("q.csv:2: column 4: 'nan' is not a finite number"), std::string::npos)
      << err(row0 + "0.008, 1, 2, nan, 4, 5, 6\n");
  EXPECT_NE(err(row0 + "0.008, 1, 2, 3\n0.016, 1, 2, 3, 4, 5, 6\n").find("q.csv:2: expected 7 values, found 4"), std::string::npos);
  EXPECT_NE(err(row0 + "0.0, 1, 2, 3, 4, 5, 6\n").find("q.csv:2: t: time does not increase"), std::string::npos);
  EXPECT_NE(err("").find("empty"), std::string::npos);
  EXPECT_NE(err(row0 + "0.008, 1, x, 3, 4, 5, 6\n").find("q.csv:2: column 3: 'x' is not a finite number"), std::string::npos);
  std::size_t cut = 0;
  test::write_file(dir / "cut.csv", row0 + "0.008, 1, 2, 3, 4, 5, 6\n0.016, 1, 2, 3, 4, 5, 6\n0.024, 1, 2, 3, 4.2");
  EXPECT_EQ(read_joint_trajectory_csv(dir / "cut.csv", &cut).t.size(), 3U);
  EXPECT_EQ(cut, 4U);
  test::write_file(dir / "full.csv", row0 + "0.008, 1, 2, 3, 4, 5, 6\n");
  EXPECT_EQ(read_joint_trajectory_csv(dir / "full.csv", &cut).t.size(), 2U);
  EXPECT_EQ(cut, 0U);
}

}  // namespace
}  // namespace sweepwatch
