#include "sweepwatch/live/cell.hpp"

#include <gtest/gtest.h>

#include <limits>

#include "sweepwatch/core/input_error.hpp"
#include "sweepwatch/scenario/scenario.hpp"
#include "test_support.hpp"

namespace sweepwatch {
namespace {

const std::filesystem::path kRepo = SWEEPWATCH_SOURCE_DIR;
const std::filesystem::path kCell = kRepo / "scenarios/cells/task3-stays-in-the-way.cell.yaml";

TEST(Cell, TheBundledCellIsItsScenariosRobotAndMonitor) {
  const Cell c = load_cell(kCell);
  const Scenario s = load_scenario(kRepo / "scenarios/task3-stays-in-the-way-collision.yaml");
  EXPECT_EQ(c.name, "task3-stays-in-the-way-cell");
  ASSERT_EQ(c.cameras.size(), 1U);
  EXPECT_EQ(c.cameras[0].rate_hz, 27.0);
  EXPECT_TRUE(c.cameras[0].T_world_camera.isApprox(Eigen::Isometry3d::Identity()));
  EXPECT_EQ(c.input, (LiveEndpoint{LiveTransport::Udp, UdpEndpoint{0x7F000001, 7400}}));
  ASSERT_EQ(c.outputs.size(), 1U);
  EXPECT_EQ(c.outputs[0].udp.port, 7401);
  EXPECT_FALSE(c.dds_domain().has_value());
  EXPECT_EQ(c.allowed_senders, std::vector<std::uint32_t>{0x7F000001});
  EXPECT_FALSE(c.epoch_s.has_value());
  EXPECT_EQ(c.heartbeat_period_s, 1.0 / 27.0);
  EXPECT_EQ(c.schedule_end_s, 10.0);
  // The same text as the scenario's gives the same settings (one reader for both).
  EXPECT_EQ(c.robot_margin_m, s.robot_margin_m);
  EXPECT_TRUE(c.robot.T_world_base.isApprox(s.robot.T_world_base));
  EXPECT_EQ(c.monitor.stale_timeout_s, s.monitor.stale_timeout_s);
  EXPECT_EQ(c.monitor.reaction.camera_period_s, s.monitor.reaction.camera_period_s);
  EXPECT_EQ(c.monitor.reaction.intrusion_m, s.monitor.reaction.intrusion_m);
  EXPECT_EQ(c.monitor.prediction.mode, s.monitor.prediction.mode);
  EXPECT_EQ(c.monitor.prediction.shift_s, s.monitor.prediction.shift_s);
  // The scenario's task starts at its first frame, time 0, as the cell's: the plans agree.
  for (double t = 0.0; t < 6.0; t += 0.25) EXPECT_EQ(joints_at(c.schedule, t), joints_at(s.schedule, t)) << t;
}

TEST(Cell, TheBundledDdsCellIsTheUdpCellOverDds) {
  const Cell udp = load_cell(kCell);
  const Cell dds = load_cell(kRepo / "scenarios/cells/task3-stays-in-the-way-dds.cell.yaml");
  EXPECT_EQ(dds.input, (LiveEndpoint{LiveTransport::Dds, UdpEndpoint{}, 0}));
  ASSERT_EQ(dds.outputs.size(), 1U);
  EXPECT_EQ(dds.outputs[0], (LiveEndpoint{LiveTransport::Dds, UdpEndpoint{}, 0}));
  EXPECT_EQ(dds.dds.interface_address, 0x7F000001U);
  EXPECT_EQ(dds.dds.peers, std::vector<std::uint32_t>{0x7F000001U});
  EXPECT_EQ(dds.heartbeat_period_s, udp.heartbeat_period_s);
  EXPECT_EQ(dds.schedule_end_s, udp.schedule_end_s);
  EXPECT_EQ(dds.monitor.stale_timeout_s, udp.monitor.stale_timeout_s);
  for (double t = 0.0; t < 10.0; t += 0.25) EXPECT_EQ(joints_at(dds.schedule, t), joints_at(udp.schedule, t)) << t;
}

std::string error_of(const std::string& text) {
  test::TempDir dir;
  test::write_file(dir / "c.yaml", text);
  try {
    (void)load_cell(dir / "c.yaml");
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

const std::string kHead =
    "sweepwatch_cell: 1\n"
    "robot:\n"
    "  tasks:\n"
    "    - hold: [0, 0, 0, 0, 0, 0]\n"
    "      duration: 2\n";
const std::string kCamera = "cameras:\n  - id: 0\n    rate: 30\n";
const std::string kOutputs = "outputs: [udp://127.0.0.1:7401]\n";

TEST(Cell, AMinimalCellTakesTheDefaults) {
  test::TempDir dir;
  test::write_file(dir / "c.yaml", kHead + kCamera + kOutputs);
  const Cell c = load_cell(dir / "c.yaml");
  EXPECT_EQ(c.input, (LiveEndpoint{LiveTransport::Udp, UdpEndpoint{0x7F000001, 7400}}));  // loopback unless the file names another
  EXPECT_EQ(c.dds.interface_address, 0x7F000001U);  // DDS too
  EXPECT_TRUE(c.dds.peers.empty());
  EXPECT_TRUE(c.allowed_senders.empty());
  EXPECT_EQ(c.schedule_end_s, 2.0);
  EXPECT_DOUBLE_EQ(c.monitor.stale_timeout_s, 3.0 / 30.0);
  // One person, as before several could be told apart; people never leave; 5 ms to gather.
  EXPECT_EQ(c.people.max_people, 1U);
  EXPECT_EQ(c.people.leave_distance_m, std::numeric_limits<double>::infinity());
  EXPECT_EQ(c.frame_gather_s, 0.005);
}

// A camera faster than 100 Hz: the gathering's default shrinks to half its period.
TEST(Cell, TheFrameGatherDefaultIsAtMostHalfTheHeartbeat) {
  test::TempDir dir;
  test::write_file(dir / "c.yaml", kHead + "cameras:\n  - id: 0\n    rate: 200\n" + kOutputs);
  EXPECT_DOUBLE_EQ(load_cell(dir / "c.yaml").frame_gather_s, 0.5 / 200.0);
}

// The two walkers' cell: the scenario's people settings (max(4, its two people)), read by the
// same code as the scenario's.
TEST(Cell, TheTwoWalkersCellWatchesThePeopleItsScenarioDoes) {
  const Cell c = load_cell(kRepo / "scenarios/cells/two-walkers-pass-ur5.cell.yaml");
  const Scenario s = load_scenario(kRepo / "scenarios/people/two-walkers-pass-ur5.yaml");
  EXPECT_EQ(c.people.max_people, 4U);
  EXPECT_EQ(c.people.max_people, s.people.max_people);
  EXPECT_EQ(c.people.leave_distance_m, s.people.leave_distance_m);
  EXPECT_EQ(c.monitor.stale_timeout_s, s.monitor.stale_timeout_s);
  EXPECT_TRUE(c.robot.T_world_base.isApprox(s.robot.T_world_base));
  for (double t = 0.0; t < 3.3; t += 0.25) EXPECT_EQ(joints_at(c.schedule, t), joints_at(s.schedule, t)) << t;
  test::TempDir dir;
  test::write_file(dir / "c.yaml", kHead + kCamera + kOutputs + "monitor: {max_people: 3, leave_distance: 2.5}\nframe_gather: 0.01\n");
  const Cell set = load_cell(dir / "c.yaml");
  EXPECT_EQ(set.people.max_people, 3U);
  EXPECT_EQ(set.people.leave_distance_m, 2.5);
  EXPECT_EQ(set.frame_gather_s, 0.01);
  EXPECT_EQ(set.monitor.plausibility, PlausibilityRule::WholeFrame);  // the paper's, by default
  test::write_file(dir / "joints.yaml", kHead + kCamera + kOutputs + "monitor: {plausibility: per-joint}\n");
  EXPECT_EQ(load_cell(dir / "joints.yaml").monitor.plausibility, PlausibilityRule::PerJoint);
}

TEST(Cell, BadCellFilesNameFileLineAndField) {
  const auto expect = [](const std::string& text, const std::string& what) {
    const std::string e = error_of(text);
    EXPECT_NE(e.find(what), std::string::npos) << "got: " << e;
  };
  expect(kHead + kOutputs, "c.yaml:1: cameras: missing");
  expect(kHead + kCamera, "c.yaml:1: outputs: missing");
  expect(kHead + kCamera + "outputs: [udp://127.0.0.1]\n", "c.yaml:9: outputs[0]: expected udp://ADDR:PORT (no port)");
  expect(kHead + kCamera + kOutputs + "input: tcp://127.0.0.1:7400\n", "c.yaml:10: input: expected udp://ADDR:PORT");
  expect(kHead + kCamera + kOutputs + "allow: [localhost]\n", "c.yaml:10: allow[0]: expected an IPv4 address");
  // The allow-list serves a DDS input too (the addresses its participants announce): read alike.
  expect(kHead + kCamera + "input: dds:7\noutputs: [dds:7]\nallow: 127.0.0.1\n", "c.yaml:11: allow: expected a list");
  expect(kHead + kCamera + "input: dds:7\noutputs: [dds:7]\nallow: [127.0.0.1, 127.0.0.256]\n", "c.yaml:11: allow[1]: expected an IPv4 address");
  expect(kHead + "cameras:\n  - id: 0\n    rate: 30\n  - id: 0\n    rate: 30\n" + kOutputs, "c.yaml:9: cameras[1].id: camera 0 listed twice");
  expect(kHead + "cameras:\n  - id: 0\n    rate: 5\n" + kOutputs, "c.yaml:8: cameras[0].rate: must lie in");
  expect(kHead + "cameras:\n  - id: 0\n" + kOutputs, "cameras[0].rate: missing");
  expect(kHead + "cameras:\n  - id: -1\n    rate: 30\n" + kOutputs, "c.yaml:7: cameras[0].id: expected a non-negative integer");
  expect(kHead + kCamera + kOutputs + "robot_state_timeout: 5\n", "c.yaml:10: robot_state_timeout: must lie in");
  expect(kHead + kCamera + kOutputs + "clock: {epoch: soon}\n", "c.yaml:10: clock.epoch: expected a number");
  expect(kHead + kCamera + kOutputs + "monitor: {stale_timeout: 0.5}\n", "monitor.stale_timeout: must be at most");
  expect("sweepwatch_cell: 2\n", "c.yaml:1: sweepwatch_cell: unsupported version");
  expect("sweepwatch_cell: 1\n" + kCamera + kOutputs, "robot: missing");
  // DDS endpoints and their network.
  expect(kHead + kCamera + "outputs: [dds:233]\n", "c.yaml:9: outputs[0]: expected dds or dds:DOMAIN with DOMAIN in 0-232");
  expect(kHead + kCamera + "outputs: [dds7]\n", "c.yaml:9: outputs[0]: expected dds or dds:DOMAIN");
  expect(kHead + kCamera + "input: dds:3\noutputs: [dds:4]\n", "c.yaml:10: outputs[0]: a cell uses one DDS domain (dds:3 already)");
  expect(kHead + kCamera + kOutputs + "dds: {interface: lo}\n", "c.yaml:10: dds.interface: expected an IPv4 address");
  expect(kHead + kCamera + kOutputs + "dds: {peers: [10.0.0.1, x]}\n", "c.yaml:10: dds.peers[1]: expected an IPv4 address");
  // Several cameras: fused by the joint estimator, which knows them by ids 0 to 15.
  const std::string two = "cameras:\n  - id: 0\n    rate: 30\n  - id: 1\n    rate: 30\n";
  expect(kHead + two + kOutputs, "c.yaml:7: cameras: several cameras are fused by the joint estimator: set monitor.prediction: estimator");
  expect(kHead + "monitor: {prediction: estimator}\ncameras:\n  - id: 0\n    rate: 30\n  - id: 16\n    rate: 30\n" + kOutputs,
         "c.yaml:10: cameras[1].id: the joint estimator takes camera ids 0 to 15");
  expect(kHead + "cameras:\n  - id: 0\n    rate: 30\n    noise: {limb: 0.9}\n" + kOutputs, "c.yaml:9: cameras[0].noise.limb: must be > 0 and <= 0.5 m");
  // Several people.
  expect(kHead + kCamera + kOutputs + "monitor: {max_people: 0}\n", "c.yaml:10: monitor.max_people: must lie in");
  expect(kHead + kCamera + kOutputs + "monitor: {max_people: 9}\n", "c.yaml:10: monitor.max_people: must lie in");
  expect(kHead + kCamera + kOutputs + "monitor: {max_people: 2.5}\n", "c.yaml:10: monitor.max_people: expected a whole number");
  expect(kHead + kCamera + kOutputs + "monitor: {max_people: two}\n", "c.yaml:10: monitor.max_people: expected a number");
  expect(kHead + kCamera + kOutputs + "monitor: {leave_distance: 0}\n", "c.yaml:10: monitor.leave_distance: must be > 0");
  expect(kHead + kCamera + kOutputs + "monitor: {leave_distance: -1}\n", "c.yaml:10: monitor.leave_distance: must be > 0");
  expect(kHead + kCamera + kOutputs + "monitor: {plausibility: per-limb}\n", "c.yaml:10: monitor.plausibility: expected whole-frame or per-joint");
  expect(kHead + kCamera + kOutputs + "frame_gather: 0.05\n", "c.yaml:10: frame_gather: must lie in");
  expect(kHead + "cameras:\n  - id: 0\n    rate: 200\n" + kOutputs + "frame_gather: 0.004\n",
         "c.yaml:10: frame_gather: must be at most half the fastest camera's period");
  // The viewer: run --viewer's ranges (sweepwatch/net/viewer_options.hpp), an IPv4 address.
  expect(kHead + kCamera + kOutputs + "viewer: 8765\n", "c.yaml:10: viewer: expected a mapping");
  expect(kHead + kCamera + kOutputs + "viewer: {host: localhost}\n", "c.yaml:10: viewer.host: expected an IPv4 address");
  expect(kHead + kCamera + kOutputs + "viewer: {port: 65536}\n", "c.yaml:10: viewer.port: must lie in [0, 65535]");
  expect(kHead + kCamera + kOutputs + "viewer: {port: 80.5}\n", "c.yaml:10: viewer.port: expected a whole number");
  expect(kHead + kCamera + kOutputs + "viewer:\n  port: 0\n  read_timeout: 0\n", "c.yaml:12: viewer.read_timeout: must lie in [0.05, 300] s");
  expect(kHead + kCamera + kOutputs + "viewer: {write_timeout: 301}\n", "c.yaml:10: viewer.write_timeout: must lie in");
  expect(kHead + kCamera + kOutputs + "viewer: {idle_timeout: .nan}\n", "c.yaml:10: viewer.idle_timeout: not finite");
  expect(kHead + kCamera + kOutputs + "viewer: {max_per_client: 0}\n", "c.yaml:10: viewer.max_per_client: must lie in [1, 256]");
  expect(kHead + kCamera + kOutputs + "viewer: {threads: 1}\n", "c.yaml:10: viewer.threads: must lie in [2, 256]");
}

// No `viewer` section: no viewer; an empty one: the defaults (127.0.0.1, as the sockets); each
// key as written.
TEST(Cell, TheViewerIsServedOnlyWhenTheCellNamesIt) {
  test::TempDir dir;
  const auto cell = [&](const std::string& tail) {
    test::write_file(dir / "c.yaml", kHead + kCamera + kOutputs + tail);
    return load_cell(dir / "c.yaml");
  };
  EXPECT_FALSE(cell("").viewer.has_value());
  EXPECT_FALSE(load_cell(kCell).viewer.has_value());
  const Cell defaults = cell("viewer: {}\n");
  ASSERT_TRUE(defaults.viewer.has_value());
  EXPECT_EQ(defaults.viewer->host, "127.0.0.1");
  EXPECT_EQ(defaults.viewer->port, 8765);
  EXPECT_EQ(defaults.viewer->threads, 64);
  EXPECT_TRUE(cell("viewer:\n").viewer.has_value());
  const Cell named = cell("viewer: {host: 0.0.0.0, port: 0, read_timeout: 1.5, write_timeout: 2, idle_timeout: 3, max_per_client: 4, threads: 5}\n");
  ASSERT_TRUE(named.viewer.has_value());
  EXPECT_EQ(named.viewer->host, "0.0.0.0");
  EXPECT_EQ(named.viewer->port, 0);
  EXPECT_EQ(named.viewer->read_timeout_s, 1.5);
  EXPECT_EQ(named.viewer->write_timeout_s, 2.0);
  EXPECT_EQ(named.viewer->idle_timeout_s, 3.0);
  EXPECT_EQ(named.viewer->max_connections_per_client, 4);
  EXPECT_EQ(named.viewer->threads, 5);
}

TEST(Cell, TheTwoCameraCellIsItsScenariosCamerasFusedByTheEstimator) {
  const Cell c = load_cell(kRepo / "scenarios/cells/task3-two-cameras.cell.yaml");
  const Scenario s = load_scenario(kRepo / "scenarios/cells/task3-stays-in-the-way-two-cameras.yaml");
  ASSERT_EQ(c.cameras.size(), 2U);
  ASSERT_EQ(s.cameras.size(), 2U);
  EXPECT_EQ(c.monitor.prediction.mode, PredictionMode::Estimator);
  ASSERT_EQ(c.monitor.estimator.cameras.size(), 2U);
  for (std::uint32_t id = 0; id < 2; ++id) {
    EXPECT_EQ(c.cameras[id].id, id);
    EXPECT_EQ(c.cameras[id].rate_hz, s.cameras[id].rate_hz);
    // The estimator weighs each camera by the noise its tracker has (the simulator's, in the scenario).
    const PerJointClass& cell_sigma = c.monitor.estimator.cameras[id].sigma_m;
    const PerJointClass& run_sigma = s.monitor.estimator.cameras[id].sigma_m;
    EXPECT_EQ(cell_sigma.torso, run_sigma.torso);
    EXPECT_EQ(cell_sigma.limb, run_sigma.limb);
    EXPECT_EQ(cell_sigma.extremity, run_sigma.extremity);
  }
  EXPECT_EQ(c.monitor.stale_timeout_s, s.monitor.stale_timeout_s);
  EXPECT_EQ(c.monitor.prediction.shift_s, s.monitor.prediction.shift_s);
  EXPECT_EQ(c.heartbeat_period_s, 1.0 / 27.0);
  for (double t = 0.0; t < 6.0; t += 0.25) EXPECT_EQ(joints_at(c.schedule, t), joints_at(s.schedule, t)) << t;
}

TEST(Cell, EachCamerasNoiseGoesToTheEstimatorUnderItsId) {
  test::TempDir dir;
  test::write_file(dir / "c.yaml", kHead +
                                       "monitor: {prediction: estimator}\n"
                                       "cameras:\n  - id: 3\n    rate: 30\n    noise: {torso: 0.01, limb: 0.02, extremity: 0.03}\n"
                                       "  - id: 1\n    rate: 15\n" +
                                       kOutputs);
  const Cell c = load_cell(dir / "c.yaml");
  ASSERT_EQ(c.monitor.estimator.cameras.size(), 4U);
  EXPECT_EQ(c.monitor.estimator.cameras[3].sigma_m.torso, 0.01);
  EXPECT_EQ(c.monitor.estimator.cameras[3].sigma_m.limb, 0.02);
  EXPECT_EQ(c.monitor.estimator.cameras[3].sigma_m.extremity, 0.03);
  EXPECT_EQ(c.monitor.estimator.cameras[1].sigma_m.limb, CameraNoise{}.sigma_m.limb);  // not given: the simulator's default
  EXPECT_DOUBLE_EQ(c.monitor.stale_timeout_s, 3.0 / 15.0);  // three periods of the slowest
  EXPECT_EQ(c.heartbeat_period_s, 1.0 / 30.0);              // one of the fastest
}

TEST(Cell, ADdsCellNamesItsDomainAndNetwork) {
  test::TempDir dir;
  test::write_file(dir / "c.yaml", kHead + kCamera +
                                       "input: dds:7\noutputs: [dds:7, udp://127.0.0.1:7401]\n"
                                       "dds: {interface: 10.0.0.2, peers: [10.0.0.1, 10.0.0.3]}\n");
  const Cell c = load_cell(dir / "c.yaml");
  EXPECT_EQ(c.input.transport, LiveTransport::Dds);
  EXPECT_EQ(c.input.dds_domain, 7U);
  ASSERT_EQ(c.outputs.size(), 2U);
  EXPECT_EQ(c.outputs[0], (LiveEndpoint{LiveTransport::Dds, UdpEndpoint{}, 7}));
  EXPECT_EQ(c.outputs[1].transport, LiveTransport::Udp);
  EXPECT_EQ(c.dds_domain(), 7U);
  EXPECT_EQ(c.dds.interface_address, 0x0A000002U);
  EXPECT_EQ(c.dds.peers, (std::vector<std::uint32_t>{0x0A000001U, 0x0A000003U}));
  test::write_file(dir / "d.yaml", kHead + kCamera + "outputs: [dds]\n");
  EXPECT_EQ(load_cell(dir / "d.yaml").dds_domain(), 0U);  // dds alone: domain 0
}

TEST(Cell, ACameraThatLooksDownIsPlacedByRollPitchYaw) {
  test::TempDir dir;
  test::write_file(dir / "c.yaml", kHead + "cameras:\n  - id: 3\n    rate: 30\n    T_world_camera: {xyz: [1, 2, 3], rpy_deg: [0, 90, 0]}\n" + kOutputs);
  const Cell c = load_cell(dir / "c.yaml");
  const CellCamera* cam = c.camera(3);
  ASSERT_NE(cam, nullptr);
  EXPECT_EQ(c.camera(0), nullptr);
  // Pitch 90° about y takes the camera's z axis to the world's +x: a point 1 m in front of it.
  EXPECT_TRUE((cam->T_world_camera * Eigen::Vector3d(0, 0, 1)).isApprox(Eigen::Vector3d(2, 2, 3), 1e-12));
}

}  // namespace
}  // namespace sweepwatch
