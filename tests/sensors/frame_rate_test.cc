// The physics-rate rule of sensor frame rates.
#include "sensors/frame_rate.h"

#include <gtest/gtest.h>

namespace vtr {
namespace frame_rate_test {

TEST(FrameRate, WholeNumbersOfStepsDivide) {
  EXPECT_TRUE(divides_physics_rate(30.0, 1.0 / 300.0));  // 10 steps
  EXPECT_TRUE(divides_physics_rate(25.0, 0.002));        // 20 steps
  EXPECT_TRUE(divides_physics_rate(500.0, 0.002));       // every step
  // dt_s written to ten digits: 60 Hz is every step, 30 Hz every second (both within 1e-6).
  EXPECT_TRUE(divides_physics_rate(60.0, 0.0166666667));
  EXPECT_TRUE(divides_physics_rate(30.0, 0.0166666667));
  EXPECT_FALSE(divides_physics_rate(60.0001, 0.0166666667));  // 0.99999833 steps
}

TEST(FrameRate, FractionsFasterRatesAndNonPositiveRatesDoNot) {
  EXPECT_FALSE(divides_physics_rate(30.0, 0.002));    // 16.67 steps
  EXPECT_FALSE(divides_physics_rate(1000.0, 0.002));  // half a step
  EXPECT_FALSE(divides_physics_rate(0.0, 0.002));
  EXPECT_FALSE(divides_physics_rate(-25.0, 0.002));
}

}  // namespace frame_rate_test
}  // namespace vtr
