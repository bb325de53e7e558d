// The ground test's per-frame flight code (onboard/ground_test_flight.h) against the estimator and
// the guidance called by hand, as the in-process pipeline called them before it moved here.
#include <gtest/gtest.h>

#include <cmath>

#include "onboard/ground_test_flight.h"

namespace vtr {
namespace ground_test_flight_test {

// A 128x128 frame with a bright ring of radius 9-11 px around (cu, cv) at `range`.
FlashLidarFrame ring_frame(double cu, double cv, float range, double stamp_s) {
  FlashLidarFrame f;
  f.width = f.height = 128;
  f.stamp_s = stamp_s;
  const double fx = 64 / std::tan(15 * M_PI / 180);
  f.K = {fx, 0, 64, 0, fx, 64, 0, 0, 1};
  f.range_m.assign(f.size(), 20.f);
  f.intensity_counts.assign(f.size(), 40);
  f.flags.assign(f.size(), kLidarValid);
  for (int r = 0; r < 128; ++r) {
    for (int c = 0; c < 128; ++c) {
      const double d = std::hypot(c + 0.5 - cu, r + 0.5 - cv);
      if (d >= 9.0 && d <= 11.0) {
        f.range_m[f.index(r, c)] = range;
        f.intensity_counts[f.index(r, c)] = 4000;
      }
    }
  }
  return f;
}

void expect_same_command(const GroundRobotCommand& a, const GroundRobotCommand& b) {
  EXPECT_EQ(a.base_speed_mps, b.base_speed_mps);
  EXPECT_EQ(a.base_yaw_rate_radps, b.base_yaw_rate_radps);
  EXPECT_EQ(a.turret_angle_rad, b.turret_angle_rad);
  EXPECT_EQ(a.lift_height_m, b.lift_height_m);
}

TEST(GroundTestFlight, IsTheEstimatorThenTheGuidanceWithTheFrameTimeStep) {
  const DrogueCentreParams perception;
  GroundTestGuidanceParams guidance;
  guidance.tracking = true;  // the filter makes the time step visible in the command
  const double period = 0.04;
  GroundTestFlight flight(perception, guidance, period);
  GroundTestGuidance reference(guidance);
  GroundRobotFeedback feedback;
  // Stamps 0, 0.04, 0.12 (a missed frame), 0.12 again (a repeated stamp: the 1 us floor).
  const double stamps[] = {0.0, 0.04, 0.12, 0.12};
  const double steps[] = {period, 0.04, 0.08, 1e-6};
  for (int k = 0; k < 4; ++k) {
    const FlashLidarFrame frame = ring_frame(60.0 + k, 70.0 - k, 18.f - k, stamps[k]);
    feedback.stamp_s = stamps[k];
    feedback.odometry_x_m = 0.1 * k;
    const bool perceiving = reference.perceiving();
    const ApproachPhase phase = reference.phase();
    const GroundTestFlightStep step = flight.on_frame(frame, feedback);
    EXPECT_EQ(step.perceiving, perceiving);
    EXPECT_EQ(step.phase, phase);
    const DrogueCentreEstimate e = estimate_drogue_centre(frame, perception);
    ASSERT_TRUE(e.valid);
    EXPECT_EQ(step.estimate.centre_px, e.centre_px);
    EXPECT_EQ(step.estimate.mean_range_m, e.mean_range_m);
    DrogueObservation obs;
    obs.stamp_s = stamps[k];
    obs.valid = true;
    obs.p_S_m = e.centre_S_m;
    obs.range_m = e.mean_range_m;
    expect_same_command(step.command, reference.update(obs, feedback, steps[k]));
    EXPECT_EQ(flight.guidance().phase(), reference.phase());
  }
}

TEST(GroundTestFlight, AFrameWithoutTheRingIsAnInvalidObservation) {
  GroundTestFlight flight({}, {}, 0.1);
  GroundTestGuidance reference({});
  FlashLidarFrame empty = ring_frame(64, 64, 10.f, 0.0);
  std::fill(empty.intensity_counts.begin(), empty.intensity_counts.end(), 10);
  const GroundTestFlightStep step = flight.on_frame(empty, {});
  EXPECT_FALSE(step.estimate.valid);
  DrogueObservation obs;  // invalid, stamp 0
  expect_same_command(step.command, reference.update(obs, {}, 0.1));
}

}  // namespace ground_test_flight_test
}  // namespace vtr
