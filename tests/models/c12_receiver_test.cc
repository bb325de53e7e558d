// `model: c12_receiver` (models/c12_receiver.h): its shipped meshes (span 16.16 m as seed 003
// Eq. 5 takes it, length 13.34 m, closed surfaces) and its scripted closure in the tanker's frame,
// checked against the straight-line closed form; and seed 002 Sec. 3.8's three approaches (out and
// back, with stops, with a yaw weave) against theirs.
#include "models/c12_receiver.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "engine/mesh.h"
#include "engine/render/mesh_closure.h"
#include "engine/rotation.h"
#include "engine/world.h"
#include "interfaces/units.h"
#include "models/tanker.h"
#include "tests/test_support.h"

namespace vtr {
namespace c12_receiver_test {

TriangleMesh shipped(const std::string& asset) {
  return load_mesh_file("shipped:models/assets/" + asset, Eigen::Vector3d::Ones(), "test");
}

TEST(C12Receiver, AirframeSpansTheSeedsWingspanAndHasAKingAirsLengthAndHeight) {
  const TriangleMesh airframe = shipped("c12_receiver.gltf");
  EXPECT_TRUE(airframe.load_warnings.empty());
  const Eigen::Vector3f lo = airframe.bounds_min(), hi = airframe.bounds_max();
  EXPECT_NEAR(hi.y() - lo.y(), kC12WingspanM, 0.01);  // seed 003 Eq. 5: 16.16 m
  EXPECT_NEAR(hi.y() + lo.y(), 0.0, 1e-4);            // symmetric about the centreline
  EXPECT_NEAR(hi.x() - lo.x(), kC12LengthM, 0.01);    // 43 ft 9 in
  EXPECT_NEAR(hi.x(), 5.60, 0.01);                    // nose ahead of the IMU (body origin)
  // In flight (gear up): fuselage bottom to fin-and-stabiliser top, 3-4.6 m (4.57 m on its gear).
  EXPECT_GT(hi.z() - lo.z(), 3.0);
  EXPECT_LT(hi.z() - lo.z(), 4.6);
  EXPECT_GT(airframe.triangles.size(), 1000u);
  EXPECT_LT(airframe.triangles.size(), 10000u);
}

TEST(C12Receiver, EveryPartIsAClosedOutwardWoundSurfaceWithinTheSpan) {
  for (const char* asset :
       {"c12_receiver.gltf", "c12_receiver_nacelles.gltf", "c12_receiver_exhausts.gltf"}) {
    const TriangleMesh mesh = shipped(asset);
    const MeshClosure closure = mesh_closure(mesh);
    EXPECT_TRUE(closure.closed) << asset;
    EXPECT_GT(closure.signed_volume_m3, 0.0) << asset;
    EXPECT_LT(mesh.bounds_max().y(), 0.5 * kC12WingspanM + 1e-4) << asset;
    EXPECT_GT(mesh.bounds_min().y(), -0.5 * kC12WingspanM - 1e-4) << asset;
  }
  // The fuselage (about pi * 0.69 * 0.72 m^2 over ~9 m of cabin-equivalent length) dominates the
  // airframe's volume: 10-25 m^3 in all.
  const double v = mesh_closure(shipped("c12_receiver.gltf")).signed_volume_m3;
  EXPECT_GT(v, 10.0);
  EXPECT_LT(v, 25.0);
  // Two nacelles out at +-2.55 m, with spinners ahead of the wing.
  const TriangleMesh nacelles = shipped("c12_receiver_nacelles.gltf");
  EXPECT_NEAR(nacelles.bounds_max().y(), 2.55 + 0.38, 1e-3);
  EXPECT_NEAR(nacelles.bounds_max().x(), 3.45, 1e-3);
}

const char* const kScenario = R"(
name: c12
physics: {dt_s: 0.01}
entities:
  - name: tk
    model: tanker
    pose: {xyz_m: [5, -3, 100]}
    params: {heading_deg: 30}
  - name: c12
    model: c12_receiver
    params: {tanker: tk, start_xyz_m: [-69, 8, -18], contact_xyz_m: [-45, 0, -12],
             closure_speed_mps: 2.0, hold_s: 1.5}
)";

TEST(C12Receiver, HoldsThenClosesOnTheContactOffsetInTheTankersFrameAtTheClosureSpeed) {
  test::SpawnedScenario spawned = test::spawn_text(kScenario);
  World& world = *spawned.world;
  const C12ReceiverParams& p = spawned.scenario.entities[1].params.get<C12ReceiverParams>();
  const Eigen::Vector3d start(-69, 8, -18), contact(-45, 0, -12);
  const double distance = (contact - start).norm();  // |(24, -8, 6)| = 26 m
  const double t_contact = 1.5 + distance / 2.0;
  EXPECT_NEAR(c12_contact_time_s(p), t_contact, 1e-12);

  const std::size_t tanker = world.port<TankerPort>("tk")->body;
  const std::size_t airframe = *world.find_body("c12/airframe");
  EXPECT_EQ(world.body_kind(airframe), BodyKind::kKinematic);
  // The receiver in the tanker's frame: position of its IMU (the body origin) and attitude.
  const auto relative = [&](std::size_t body) {
    return Eigen::Isometry3d(world.state(tanker).pose().inverse() * world.state(body).pose());
  };
  const auto expect_at = [&](const Eigen::Vector3d& offset, const char* when) {
    for (const char* part : {"c12/airframe", "c12/nacelles", "c12/exhausts"}) {
      const Eigen::Isometry3d X_TR = relative(*world.find_body(part));
      EXPECT_NEAR((X_TR.translation() - offset).norm(), 0.0, 1e-6) << when << " " << part;
      EXPECT_NEAR((X_TR.linear() - Eigen::Matrix3d::Identity()).norm(), 0.0, 1e-9)
          << when << " " << part;  // the tanker's attitude throughout
    }
  };
  const auto step_to = [&](double t_s) {
    while (world.time_s() < t_s - 1e-9) world.step();
  };
  expect_at(start, "t = 0");
  step_to(1.5);
  expect_at(start, "end of hold");
  step_to(1.5 + 0.5 * distance / 2.0);
  expect_at(0.5 * (start + contact), "half way");
  const BodyState mid = world.state(airframe);
  EXPECT_NEAR(mid.v_WB_mps.norm(), 2.0, 1e-6);  // the closure speed (the tanker stands still)
  const Eigen::Vector3d direction = world.state(tanker).pose().linear() * (contact - start);
  EXPECT_NEAR(mid.v_WB_mps.normalized().dot(direction.normalized()), 1.0, 1e-9);
  step_to(t_contact);
  expect_at(contact, "contact");
  step_to(t_contact + 3.0);
  expect_at(contact, "held at contact");
  EXPECT_NEAR(world.state(airframe).v_WB_mps.norm(), 0.0, 1e-9);
}

// A tanker at a heading and a C-12 with the given extra params (a YAML flow-mapping body).
std::string approach_scenario(const std::string& params) {
  return R"(
name: c12_approach
physics: {dt_s: 0.01}
entities:
  - name: tk
    model: tanker
    pose: {xyz_m: [5, -3, 100]}
    params: {heading_deg: 30}
  - name: c12
    model: c12_receiver
    params: {tanker: tk, )" +
         params + "}\n";
}

// The receiver relative to the tanker as the world steps.
struct Flight {
  test::SpawnedScenario spawned;
  World& world;
  std::size_t tanker, airframe;
  explicit Flight(const std::string& params)
      : spawned(test::spawn_text(approach_scenario(params))),
        world(*spawned.world),
        tanker(world.port<TankerPort>("tk")->body),
        airframe(*world.find_body("c12/airframe")) {}
  const C12ReceiverParams& params() const {
    return spawned.scenario.entities[1].params.get<C12ReceiverParams>();
  }
  Eigen::Isometry3d relative(std::size_t body) const {
    return Eigen::Isometry3d(world.state(tanker).pose().inverse() * world.state(body).pose());
  }
  Eigen::Vector3d xyz() const { return relative(airframe).translation(); }
  double speed() const { return world.state(airframe).v_WB_mps.norm(); }
  void step_to(double t_s) {
    while (world.time_s() < t_s - 1e-9) world.step();
  }
};

// Where the receiver is `travelled_m` along start -> turn -> start (2 L in all).
Eigen::Vector3d along(const Eigen::Vector3d& start, const Eigen::Vector3d& turn,
                      double travelled_m) {
  const double length = (turn - start).norm();
  const Eigen::Vector3d direction = (turn - start) / length;
  const double s = std::clamp(travelled_m, 0.0, 2 * length);
  return s <= length ? Eigen::Vector3d(start + s * direction)
                     : Eigen::Vector3d(turn - (s - length) * direction);
}

// Distance travelled at t_s: holding until hold_s, then closure_speed_mps, pausing stop_s at
// every travelled distance in `stops` (ascending).
double travelled_at(double t_s, double hold_s, double speed, double stop_s,
                    const std::vector<double>& stops) {
  double t = t_s - hold_s;
  if (t <= 0) return 0.0;
  double at = 0.0;  // travelled so far
  for (const double stop : stops) {
    const double to_stop = (stop - at) / speed;
    if (t <= to_stop) return at + t * speed;
    t -= to_stop;
    at = stop;
    if (t <= stop_s) return at;
    t -= stop_s;
  }
  return at + t * speed;
}

const Eigen::Vector3d kStart(-69, 8, -18), kTurn(-45, 0, -12);  // 26 m apart

TEST(C12Receiver, OutAndBackFliesToTheTurnAndBackToTheStartAtTheClosureSpeed) {
  Flight f(
      "approach: out_and_back, start_xyz_m: [-69, 8, -18], turn_xyz_m: [-45, 0, -12], "
      "contact_xyz_m: [0, 0, 0], closure_speed_mps: 2.0, hold_s: 1.5");
  const double length = 26.0, v = 2.0, hold = 1.5;
  const double t_turn = hold + length / v, t_end = hold + 2 * length / v;  // 14.5 s, 27.5 s
  EXPECT_NEAR(c12_approach_end_time_s(f.params()), t_end, 1e-12);
  // Spot checks: speed x time on each leg.
  const std::vector<std::pair<double, Eigen::Vector3d>> spots = {
      {0.0, kStart},
      {hold, kStart},
      {hold + 5.0, along(kStart, kTurn, 10.0)},
      {t_turn, kTurn},
      {t_turn + 4.0, along(kStart, kTurn, length + 8.0)},
      {t_end, kStart},
      {t_end + 5.0, kStart}};
  for (const auto& [t, xyz] : spots) {
    f.step_to(t);
    EXPECT_NEAR((f.xyz() - xyz).norm(), 0.0, 1e-6) << "t = " << t;
    for (const char* part : {"c12/airframe", "c12/nacelles", "c12/exhausts"}) {
      const Eigen::Isometry3d X_TR = f.relative(*f.world.find_body(part));
      EXPECT_NEAR((X_TR.translation() - xyz).norm(), 0.0, 1e-6) << t << " " << part;
      EXPECT_NEAR((X_TR.linear() - Eigen::Matrix3d::Identity()).norm(), 0.0, 1e-9) << part;
    }
  }
  EXPECT_NEAR(f.speed(), 0.0, 1e-12);  // stays at the start
  // Every step: on the analytic path, never faster than the closure speed.
  Flight g(
      "approach: out_and_back, start_xyz_m: [-69, 8, -18], turn_xyz_m: [-45, 0, -12], "
      "closure_speed_mps: 2.0, hold_s: 1.5");
  double fastest = 0.0;
  while (g.world.time_s() < t_end + 1.0) {
    g.world.step();
    const double t = g.world.time_s();
    const Eigen::Vector3d ref = along(kStart, kTurn, travelled_at(t, hold, v, 0.0, {}));
    ASSERT_NEAR((g.xyz() - ref).norm(), 0.0, 1e-6) << "t = " << t;
    fastest = std::max(fastest, g.speed());
    ASSERT_LE(g.speed(), v + 1e-9) << "t = " << t;
  }
  EXPECT_NEAR(fastest, v, 1e-9);
}

TEST(C12Receiver, StopsPauseAtEveryReferencePointOfBothLegsAndAtTheTurn) {
  // 25 m legs, 10 m spacing: stops 10 and 20 m out, at the turn, and 10 and 20 m back: 5.
  Flight f(
      "approach: stops, start_xyz_m: [-20, 0, -5], turn_xyz_m: [-45, 0, -5], "
      "closure_speed_mps: 1.25, hold_s: 2, stop_s: 5, stop_spacing_m: 10");
  const Eigen::Vector3d start(-20, 0, -5), turn(-45, 0, -5);
  const double length = 25.0, v = 1.25, hold = 2.0, stop_s = 5.0;
  const std::vector<double> stops = {10.0, 20.0, 25.0, 35.0, 45.0};  // travelled distances
  const double t_end = hold + 2 * length / v + stop_s * 5;           // 67 s
  EXPECT_NEAR(c12_approach_end_time_s(f.params()), t_end, 1e-12);
  // Stationary for stop_s at each: arrival at hold + d / v + stop_s x (stops before).
  for (std::size_t k = 0; k < stops.size(); ++k) {
    const double arrive = hold + stops[k] / v + stop_s * static_cast<double>(k);
    const Eigen::Vector3d at = along(start, turn, stops[k]);
    f.step_to(arrive - 1.0);
    EXPECT_NEAR((f.xyz() - along(start, turn, stops[k] - v)).norm(), 0.0, 1e-6) << k;
    EXPECT_NEAR(f.speed(), v, 1e-9) << k;
    for (const double into : {0.0, 0.01, 0.5 * stop_s, stop_s - 0.01, stop_s}) {
      f.step_to(arrive + into);
      EXPECT_NEAR((f.xyz() - at).norm(), 0.0, 1e-6) << k << " +" << into;
      if (into > 0 && into < stop_s) {
        EXPECT_NEAR(f.speed(), 0.0, 1e-12) << k << " +" << into;
      }
    }
    f.step_to(arrive + stop_s + 1.0);
    EXPECT_NEAR((f.xyz() - along(start, turn, stops[k] + v)).norm(), 0.0, 1e-6) << k;
  }
  f.step_to(t_end);
  EXPECT_NEAR((f.xyz() - start).norm(), 0.0, 1e-6);
  // Every step against the analytic schedule, and never faster than the closure speed.
  Flight g(
      "approach: stops, start_xyz_m: [-20, 0, -5], turn_xyz_m: [-45, 0, -5], "
      "closure_speed_mps: 1.25, hold_s: 2, stop_s: 5, stop_spacing_m: 10");
  while (g.world.time_s() < t_end + 2.0) {
    g.world.step();
    const double t = g.world.time_s();
    const Eigen::Vector3d ref = along(start, turn, travelled_at(t, hold, v, stop_s, stops));
    ASSERT_NEAR((g.xyz() - ref).norm(), 0.0, 1e-6) << "t = " << t;
    ASSERT_LE(g.speed(), v + 1e-9) << "t = " << t;
  }
  EXPECT_NEAR(g.speed(), 0.0, 1e-12);
}

TEST(C12Receiver, StopsMergeAReferencePointAtTheLegsEndAndCountTheTurn) {
  C12ReceiverParams p;
  p.approach = "stops";
  p.start_xyz_m = {0, 0, 0};
  p.closure_speed_mps = 0.5;
  p.hold_s = 1.0;
  p.stop_s = 2.0;
  // 20 m legs, 10 m spacing: 20 m is the turn (one stop) and the start (none): 10, 20, 30.
  p.turn_xyz_m = {-20, 0, 0};
  EXPECT_NEAR(c12_approach_end_time_s(p), 1.0 + 80.0 + 2.0 * 3, 1e-12);
  // 0.3 m legs, 0.1 m spacing: 3 x 0.1 = 0.30000000000000004 is merged with the leg's end.
  p.turn_xyz_m = {0.3, 0, 0};
  p.stop_spacing_m = 0.1;
  const std::vector<C12PathCorner> path = c12_approach_path(p);
  EXPECT_NEAR(c12_approach_end_time_s(p), 1.0 + 1.2 + 2.0 * 5, 1e-12);
  ASSERT_EQ(path.size(), 2u + 2 * 5 + 1);  // start, end of hold, 5 stops, back at the start
  for (std::size_t k = 1; k < path.size(); ++k) {
    EXPECT_GT(path[k].t_s, path[k - 1].t_s) << k;
    const double speed =
        (path[k].xyz_m - path[k - 1].xyz_m).norm() / (path[k].t_s - path[k - 1].t_s);
    EXPECT_LE(speed, p.closure_speed_mps + 1e-9) << k;
  }
  EXPECT_EQ(path.back().xyz_m, p.start_xyz_m);
  // A spacing past the leg: the turn is the only stop.
  p.stop_spacing_m = 100.0;
  EXPECT_NEAR(c12_approach_end_time_s(p), 1.0 + 1.2 + 2.0, 1e-12);
  // out_and_back and yawing: no stops; closure: the contact time.
  p.approach = "out_and_back";
  EXPECT_NEAR(c12_approach_end_time_s(p), 1.0 + 1.2, 1e-12);
  p.approach = "yawing";
  EXPECT_NEAR(c12_approach_end_time_s(p), 1.0 + 1.2, 1e-12);
  p.approach = "closure";
  EXPECT_EQ(c12_approach_end_time_s(p), c12_contact_time_s(p));
}

TEST(C12Receiver, YawingWeavesSinusoidallyAboutTheImuOnTheOutAndBackPath) {
  const std::string params =
      "approach: yawing, start_xyz_m: [-69, 8, -18], turn_xyz_m: [-45, 0, -12], "
      "closure_speed_mps: 2.0, hold_s: 1.5, yaw_period_s: 8";
  Flight f(params);
  const double length = 26.0, v = 2.0, hold = 1.5, amplitude = 2.0, period = 8.0;
  EXPECT_EQ(f.params().yaw_amplitude_deg, 2.0);  // the default: seed 002 Sec. 1.3's limit
  const double t_end = hold + 2 * length / v;
  EXPECT_NEAR(c12_approach_end_time_s(f.params()), t_end, 1e-12);
  double largest = 0.0;
  while (f.world.time_s() < t_end + 3.0) {
    f.world.step();
    const double t = f.world.time_s();
    const Eigen::Vector3d ref = along(kStart, kTurn, travelled_at(t, hold, v, 0.0, {}));
    for (const char* part : {"c12/airframe", "c12/nacelles", "c12/exhausts"}) {
      const Eigen::Isometry3d X_TR = f.relative(*f.world.find_body(part));
      // The IMU (body origin) stays on the path: the weave turns about it.
      ASSERT_NEAR((X_TR.translation() - ref).norm(), 0.0, 1e-6) << t << " " << part;
      const Eigen::Matrix3d R = X_TR.linear();
      const double yaw = rad_to_deg(std::atan2(R(1, 0), R(0, 0)));
      ASSERT_NEAR(yaw, amplitude * std::sin(2 * kPi * (t - hold) / period), 1e-6) << t;
      ASSERT_NEAR(R(2, 2), 1.0, 1e-12) << t;  // a pure yaw: no roll or pitch
      ASSERT_LE(std::abs(yaw), amplitude + 1e-9) << t;
      largest = std::max(largest, std::abs(yaw));
    }
    ASSERT_LE(f.speed(), v + 1e-9) << "t = " << t;
  }
  EXPECT_GT(largest, amplitude - 1e-3);
}

TEST(C12Receiver, TheClosureIsTheDefaultAndIgnoresTheOutAndBackParams) {
  const std::string base =
      "start_xyz_m: [-69, 8, -18], contact_xyz_m: [-45, 0, -12], closure_speed_mps: 2.0, "
      "hold_s: 1.5";
  Flight plain(base);
  Flight explicit_closure(base +
                          ", approach: closure, turn_xyz_m: [-69, 8, -18], stop_s: 1, "
                          "stop_spacing_m: 2, yaw_amplitude_deg: 10, yaw_period_s: 3");
  EXPECT_EQ(plain.params().approach, "closure");
  EXPECT_EQ(c12_approach_end_time_s(plain.params()), c12_contact_time_s(plain.params()));
  const double t_end = c12_contact_time_s(plain.params()) + 2.0;
  while (plain.world.time_s() < t_end) {
    plain.world.step();
    explicit_closure.world.step();
    for (const char* part : {"c12/airframe", "c12/nacelles", "c12/exhausts"}) {
      const BodyState a = plain.world.state(*plain.world.find_body(part));
      const BodyState b = explicit_closure.world.state(*explicit_closure.world.find_body(part));
      ASSERT_EQ(a.pose().matrix(), b.pose().matrix()) << part;
      ASSERT_EQ(a.v_WB_mps, b.v_WB_mps) << part;
    }
  }
  // And the closure stays where the straight line ends.
  EXPECT_NEAR((plain.xyz() - kTurn).norm(), 0.0, 1e-6);
}

TEST(C12Receiver, OutAndBackApproachesRejectATurnAtTheStart) {
  for (const char* approach : {"out_and_back", "stops", "yawing"}) {
    const std::string m = test::load_error(approach_scenario(std::string("approach: ") + approach +
                                                             ", start_xyz_m: [-30, 0, -10], "
                                                             "turn_xyz_m: [-30, 0, -10]"));
    EXPECT_NE(m.find("entities.c12.params.turn_xyz_m"), std::string::npos) << approach << ": " << m;
    EXPECT_NE(m.find("must differ from start_xyz_m"), std::string::npos) << m;
  }
  // The closure does not use turn_xyz_m; seed 002 Sec. 1.3's 2 m/s is an assumption, not a bound.
  EXPECT_EQ(test::load_error(approach_scenario(
                "start_xyz_m: [-30, 0, -10], turn_xyz_m: [-30, 0, -10], closure_speed_mps: 3")),
            "");
  EXPECT_EQ(test::load_error(approach_scenario("approach: stops, closure_speed_mps: 3")), "");
  const std::string m = test::load_error(approach_scenario("approach: sideways"));
  EXPECT_NE(m.find("entities.c12.params.approach"), std::string::npos) << m;
}

}  // namespace c12_receiver_test
}  // namespace vtr
