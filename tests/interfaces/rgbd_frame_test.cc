// The RGB-D frame's helpers (interfaces/rgbd_frame.h): depth counts to metres and the
// rs2_deproject_pixel_to_point back-projection, against hand computation.
#include "interfaces/rgbd_frame.h"

#include <gtest/gtest.h>

namespace vtr {
namespace rgbd_frame_test {

TEST(RgbdFrame, DepthCountsScaleByTheDepthUnit) {
  RgbdFrame frame;
  frame.depth.width = 3;
  frame.depth.height = 2;
  frame.depth.bit_depth = 16;
  frame.depth.pixels16 = {0, 1, 2, 1500, 65535, 7};
  frame.depth_unit_m = 0.001;
  EXPECT_DOUBLE_EQ(depth_m_at(frame, 0, 0), 0.0);
  EXPECT_DOUBLE_EQ(depth_m_at(frame, 1, 0), 1.5);
  EXPECT_DOUBLE_EQ(depth_m_at(frame, 1, 1), 65.535);
  frame.depth_unit_m = 0.0001;
  EXPECT_DOUBLE_EQ(depth_m_at(frame, 1, 2), 0.0007);
}

TEST(RgbdFrame, DeprojectionIsTheInversePinhole) {
  RgbdIntrinsics in;
  in.width = 640;
  in.height = 480;
  in.K << 600.0, 0.0, 319.5, 0.0, 610.0, 239.5, 0.0, 0.0, 1.0;
  // (u - cx) / fx * z = (419.5 - 319.5) / 600 * 3 = 0.5; (v - cy) / fy * z = -61 / 610 * 3 = -0.3.
  const Eigen::Vector3d p = deproject_pixel(in, 419.5, 178.5, 3.0);
  EXPECT_DOUBLE_EQ(p.x(), 0.5);
  EXPECT_NEAR(p.y(), -0.3, 1e-15);
  EXPECT_DOUBLE_EQ(p.z(), 3.0);
  // Reprojection gives the pixel back.
  EXPECT_NEAR(in.K(0, 0) * p.x() / p.z() + in.K(0, 2), 419.5, 1e-12);
  EXPECT_NEAR(in.K(1, 1) * p.y() / p.z() + in.K(1, 2), 178.5, 1e-12);
  // The principal point lies on the axis.
  EXPECT_EQ(deproject_pixel(in, 319.5, 239.5, 2.0), Eigen::Vector3d(0, 0, 2.0));
}

}  // namespace rgbd_frame_test
}  // namespace vtr
