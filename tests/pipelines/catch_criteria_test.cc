// AARD catch criteria (seed 000 Sec. 3.6, Fig. 16) on analytic probe paths.
#include <gtest/gtest.h>

#include <cmath>

#include "pipelines/catch_criteria.h"

namespace vtr {
namespace {

// A drogue at (5, 2, 1) whose axis (+x of its frame) points along world -y.
Eigen::Isometry3d drogue_pose() {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear() = Eigen::AngleAxisd(-M_PI / 2, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  X.translation() = Eigen::Vector3d(5, 2, 1);
  return X;
}

// Probe moving along +y at 0.5 m/s from 3 m in front of the drogue, offset (dx, dz) from the axis;
// `swerve` adds a lateral excursion while 0.2 < along < 0.4 m.
CatchJudge fly(double dx, double dz, double duration_s, double swerve = 0.0) {
  CatchJudge judge({0.2413, 0.6096});
  const Eigen::Isometry3d X = drogue_pose();
  for (int k = 0; k * 0.01 <= duration_s + 1e-9; ++k) {
    const double t = k * 0.01;
    const double along = 3.0 - 0.5 * t;
    const double extra = (along > 0.2 && along < 0.4) ? swerve : 0.0;
    judge.update(t, Eigen::Vector3d(5 + dx + extra, 2 - along, 1 + dz), X);
  }
  return judge;
}

TEST(CatchCriteria, OnAxisWithinTheCaptureRadiusIsACapture) {
  const CatchJudge j = fly(0.06, -0.08, 10);
  EXPECT_EQ(j.outcome(), "captured");
  EXPECT_NEAR(*j.miss_distance_m(), 0.1, 1e-9);
  EXPECT_NEAR(*j.time_to_capture_s(), 6.0, 1e-9);  // 3 m at 0.5 m/s
}

TEST(CatchCriteria, CrossingOutsideTheCaptureRadiusIsAMiss) {
  const CatchJudge j = fly(0.3, 0.0, 10);
  EXPECT_EQ(j.outcome(), "missed");
  EXPECT_NEAR(*j.miss_distance_m(), 0.3, 1e-9);
  EXPECT_FALSE(j.time_to_capture_s().has_value());
}

TEST(CatchCriteria, LeavingTheTubeWhileClosingIsAMissEvenIfTheCrossingIsCentred) {
  const CatchJudge j = fly(0.0, 0.0, 10, 0.3);
  EXPECT_TRUE(j.left_tube());
  EXPECT_NEAR(*j.miss_distance_m(), 0.0, 1e-9);
  EXPECT_EQ(j.outcome(), "missed");
}

TEST(CatchCriteria, NoCrossingIsATimeout) {
  const CatchJudge j = fly(0.0, 0.0, 5);  // stops 0.5 m short
  EXPECT_EQ(j.outcome(), "timeout");
  EXPECT_FALSE(j.miss_distance_m().has_value());
  EXPECT_NEAR(j.along_m(), 0.5, 1e-9);
}

TEST(CatchCriteria, DefaultCaptureRadiusIsFourInchesInsideThe27InchRing) {
  EXPECT_NEAR(CatchCriteriaParams{}.capture_radius_m, 13.5 * 0.0254 - 4 * 0.0254, 1e-12);
}

}  // namespace
}  // namespace vtr
