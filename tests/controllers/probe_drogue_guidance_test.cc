// The receiver guidance against a still drogue, with the receiver following its commands exactly.
#include "controllers/probe_drogue_guidance.h"

#include <gtest/gtest.h>

namespace vtr {
namespace {

TEST(ProbeDrogueGuidance, AsternThenPrecontactThenClosureAtTheSetRateThenContact) {
  ProbeDrogueGuidanceParams p;
  ProbeDrogueGuidance guidance(p);
  const Eigen::Vector3d drogue(0, 0, 0);
  ReceiverNavigation nav;
  nav.p_probe_tip_N_m = Eigen::Vector3d(-10, 1.0, -0.5);
  const double dt = 0.04;
  std::optional<double> closure_s, contact_s;
  for (int k = 0; k < 2000 && guidance.phase() != RefuellingPhase::kDone; ++k) {
    DrogueFix fix{k * dt, true, drogue};
    const RefuellingPhase before = guidance.phase();
    const Eigen::Vector3d v = guidance.update(fix, nav);
    if (guidance.phase() == RefuellingPhase::kClosure && before == RefuellingPhase::kAstern) {
      closure_s = k * dt;
      // Closure starts at the pre-contact station, on the drogue axis.
      EXPECT_NEAR(drogue.x() - nav.p_probe_tip_N_m.x(), p.precontact_distance_m,
                  p.station_tolerance_m);
      EXPECT_LT(nav.p_probe_tip_N_m.tail<2>().norm(), p.station_tolerance_m);
    }
    if (guidance.phase() == RefuellingPhase::kClosure) {
      EXPECT_NEAR(v.x(), p.closure_speed_mps, 1e-12);
    }
    if (guidance.phase() == RefuellingPhase::kContact && !contact_s) contact_s = k * dt;
    nav.p_probe_tip_N_m += v * dt;
  }
  ASSERT_TRUE(closure_s && contact_s);
  EXPECT_NEAR(*contact_s - *closure_s, p.precontact_distance_m / p.closure_speed_mps, 0.3);
  EXPECT_EQ(guidance.phase(), RefuellingPhase::kDone);
  EXPECT_LT(nav.p_probe_tip_N_m.tail<2>().norm(), 0.01);
}

TEST(ProbeDrogueGuidance, HoldsTheReferenceVelocityUntilTheFirstFix) {
  ProbeDrogueGuidance guidance(ProbeDrogueGuidanceParams{});
  ReceiverNavigation nav;
  nav.reference_velocity_N_mps = Eigen::Vector3d(0.5, 0, 0);
  EXPECT_EQ(guidance.update(DrogueFix{0.0, false, {}}, nav), nav.reference_velocity_N_mps);
  EXPECT_FALSE(guidance.drogue_estimate_N_m());
}

}  // namespace
}  // namespace vtr
