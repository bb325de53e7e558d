// The airborne probe-and-drogue flight code (onboard/probe_drogue_flight.h) against the estimator,
// the pose and the guidance called by hand, as the in-process pipeline called them before.
#include <gtest/gtest.h>

#include <cmath>

#include "onboard/probe_drogue_flight.h"

namespace vtr {
namespace probe_drogue_flight_test {

// A 128x32 frame (the Peregrine's) with a bright ring of radius 5-7 px around (cu, cv).
FlashLidarFrame ring_frame(double cu, double cv, float range, double stamp_s) {
  FlashLidarFrame f;
  f.width = 128;
  f.height = 32;
  f.stamp_s = stamp_s;
  const double fx = 64 / std::tan(7.5 * M_PI / 180);
  f.K = {fx, 0, 64, 0, fx, 16, 0, 0, 1};
  f.range_m.assign(f.size(), 40.f);
  f.intensity_counts.assign(f.size(), 30);
  f.flags.assign(f.size(), kLidarValid);
  for (int r = 0; r < f.height; ++r) {
    for (int c = 0; c < f.width; ++c) {
      const double d = std::hypot(c + 0.5 - cu, r + 0.5 - cv);
      if (d >= 5.0 && d <= 7.0) {
        f.range_m[f.index(r, c)] = range;
        f.intensity_counts[f.index(r, c)] = 4000;
      }
    }
  }
  return f;
}

TEST(ProbeDrogueFlight, IsTheEstimatorInNThenTheGuidance) {
  const DrogueCentreParams perception;
  const ProbeDrogueGuidanceParams guidance;
  ProbeDrogueFlight flight(perception, guidance);
  ProbeDrogueGuidance reference(guidance);
  // The LiDAR looks along the receiver's +x (optical z forward = body x), 2 m ahead of the tip.
  Eigen::Isometry3d X_NS = Eigen::Isometry3d::Identity();
  X_NS.linear() << 0, 0, 1, -1, 0, 0, 0, -1, 0;
  X_NS.translation() << 100.0, -2.0, -3000.0;
  ReceiverNavigation nav;
  nav.p_probe_tip_N_m = {101.5, -2.0, -3000.2};
  nav.v_N_mps = {150.0, 0.1, 0.0};
  nav.track_axis_N = {1, 0, 0};
  for (int k = 0; k < 5; ++k) {
    const FlashLidarFrame frame = ring_frame(62.0 + k, 15.0, 12.f - 0.2f * k, 0.04 * k);
    nav.p_probe_tip_N_m.x() += 0.1;
    const RefuellingPhase phase = reference.phase();
    const ProbeDrogueFlightStep step = flight.on_frame(frame, X_NS, nav);
    EXPECT_EQ(step.phase, phase);
    const DrogueCentreEstimate e = estimate_drogue_centre(frame, perception);
    ASSERT_TRUE(e.valid);
    EXPECT_EQ(step.estimate.centre_px, e.centre_px);
    // The fix is the optical-frame centre carried into N: the ring's centre lies ahead (+x in N).
    const Eigen::Vector3d p_N = X_NS * e.centre_S_m;
    EXPECT_EQ(step.p_N_m, p_N);
    EXPECT_NEAR(step.p_N_m.x(), 100.0 + e.centre_S_m.z(), 1e-9);
    DrogueFix fix;
    fix.stamp_s = frame.stamp_s;
    fix.valid = true;
    fix.p_N_m = p_N;
    EXPECT_EQ(step.velocity_command_N_mps, reference.update(fix, nav));
    EXPECT_EQ(flight.guidance().phase(), reference.phase());
  }
}

}  // namespace probe_drogue_flight_test
}  // namespace vtr
