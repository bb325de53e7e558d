// The D435 depth model (sensors/rgbd_depth_model.h) on synthetic renders built from analytic
// geometry: sigma_z against z^2 (fitted exponent and constant), the occlusion shadow of a step
// on the correct side and of the analytic width, quantisation, range limits, dark and specular
// materials, the emitter-off fill drop on textureless surfaces, determinism, and rs2::align of
// planes against the analytic reprojection.
#include "sensors/rgbd_depth_model.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <vector>

namespace vtr {
namespace rgbd_depth_model_test {

constexpr double kPiD = 3.14159265358979323846;

// A depth camera of width x height pixels with the D435's 87 deg horizontal field of view.
PinholeCamera depth_camera(int width, int height) {
  return pinhole_from_fov(width, height, 87.0 * kPiD / 180.0);
}

// A render of the scene "z(u) for column centre u = c + 0.5" (fronto-parallel pieces), object 1,
// material 0, with a grey radiance (the passive image) from radiance(c, r).
template <class DepthOfColumn, class Radiance>
IdealRangeImage synthetic(const PinholeCamera& camera, DepthOfColumn z_of_u, Radiance radiance) {
  IdealRangeImage image;
  image.resize(camera.width, camera.height, kRangeSensorChannels | kRenderDepth | kRenderColor);
  for (int r = 0; r < camera.height; ++r) {
    for (int c = 0; c < camera.width; ++c) {
      const std::size_t i = static_cast<std::size_t>(r) * camera.width + c;
      const double z = z_of_u(c + 0.5);
      image.depth_z_m[i] = static_cast<float>(z);
      image.object_id[i] = z > 0 ? 1 : 0;
      image.material_index[i] = 0;
      for (int k = 0; k < 3; ++k) image.color_rgb[3 * i + k] = static_cast<float>(radiance(c, r));
    }
  }
  return image;
}

IdealRangeImage plane(const PinholeCamera& camera, double z_m) {
  return synthetic(
      camera, [z_m](double) { return z_m; }, [](int, int) { return 10.0; });
}

RgbdDepthParams quiet_params() {
  RgbdDepthParams p;
  p.subpixel_sigma_px = 0.0;
  return p;
}

const std::vector<DepthMaterial> kGrey = {{0.5, 0.0}};

TEST(RgbdDepthModel, SigmaGrowsWithTheSquareOfRangeWithTheStereoConstant) {
  const PinholeCamera camera = depth_camera(320, 240);
  RgbdDepthParams p;
  p.depth_unit_m = 1e-4;  // 0.1 mm counts: quantisation (0.03 mm rms) does not bias sigma
  p.max_m = 6.0;
  std::vector<double> log_z, log_sigma;
  for (const double z : {0.3, 0.5, 0.8, 1.2, 2.0, 3.0, 5.0}) {
    const IdealRangeImage left = plane(camera, z), right = plane(camera, z);
    RandomStream stream(7, "sigma/" + std::to_string(z));
    std::vector<std::uint16_t> depth;
    d435_depth_image(left, right, camera, p, kGrey, stream, depth);
    double sum = 0, sum_sq = 0;
    std::size_t count = 0;
    for (const std::uint16_t d : depth) {
      if (d == 0) continue;
      const double e = d * p.depth_unit_m - z;
      sum += e;
      sum_sq += e * e;
      ++count;
    }
    ASSERT_GT(count, 60000u) << z;
    const double mean = sum / count;
    const double sigma = z * z * p.subpixel_sigma_px / (camera.fx * p.baseline_m);
    EXPECT_NEAR(mean, 0.0, 5.0 * sigma / std::sqrt(static_cast<double>(count)) + 1e-4);
    log_z.push_back(std::log(z));
    log_sigma.push_back(std::log(std::sqrt(sum_sq / count - mean * mean)));
  }
  // Least-squares line log sigma = a + k log z.
  const double n = static_cast<double>(log_z.size());
  double sx = 0, sy = 0, sxx = 0, sxy = 0;
  for (std::size_t i = 0; i < log_z.size(); ++i) {
    sx += log_z[i], sy += log_sigma[i], sxx += log_z[i] * log_z[i], sxy += log_z[i] * log_sigma[i];
  }
  const double k = (n * sxy - sx * sy) / (n * sxx - sx * sx);
  const double a = (sy - k * sx) / n;
  const double expected_constant = p.subpixel_sigma_px / (camera.fx * p.baseline_m);
  EXPECT_NEAR(k, 2.0, 0.02);                                // issue 20 item 7: 2 +- 0.1
  EXPECT_NEAR(std::exp(a) / expected_constant, 1.0, 0.02);  // issue: within 10 %
  std::printf("sigma_z fit: exponent %.4f, constant %.5f 1/m (sigma_d / (f b) = %.5f)\n", k,
              std::exp(a), expected_constant);
}

// A step: the near plane z_near covers left-image column centres u >= u_edge, the far plane
// z_far the rest. The right imager, b to the right, sees the near plane's edge at
// u_edge - f b / z_near and the far plane at u - f b / z_far: its image is built from the same
// geometry, independently of the model.
TEST(RgbdDepthModel, ShadowBandLiesLeftOfTheNearEdgeWithTheAnalyticWidth) {
  const PinholeCamera camera = depth_camera(424, 240);
  RgbdDepthParams p = quiet_params();
  p.discontinuity_fraction = 100.0;  // the shadow alone
  const double z_near = 0.8, z_far = 2.5, u_edge = 250.0;
  const double fb = camera.fx * p.baseline_m;
  const IdealRangeImage left = synthetic(
      camera, [&](double u) { return u >= u_edge ? z_near : z_far; },
      [](int, int) { return 10.0; });
  const IdealRangeImage right = synthetic(
      camera, [&](double u) { return u >= u_edge - fb / z_near ? z_near : z_far; },
      [](int, int) { return 10.0; });
  RandomStream stream(1, "shadow");
  std::vector<std::uint16_t> depth;
  std::vector<std::uint8_t> reasons;
  d435_depth_image(left, right, camera, p, kGrey, stream, depth, &reasons);
  const double width_expected = fb * (1.0 / z_near - 1.0 / z_far);
  const int border = static_cast<int>(std::ceil(fb / z_far));  // no right partner at all
  for (int r = 0; r < camera.height; r += 37) {
    int first = -1, last = -1, count = 0;
    for (int c = border + 1; c < camera.width; ++c) {
      if (reasons[static_cast<std::size_t>(r) * camera.width + c] != kDepthShadow) continue;
      if (first < 0) first = c;
      last = c;
      ++count;
    }
    ASSERT_GT(count, 0) << "row " << r;
    EXPECT_EQ(last - first + 1, count) << "one band";
    EXPECT_LT(last + 0.5, u_edge) << "the band is left of the near edge";
    EXPECT_EQ(last, static_cast<int>(u_edge) - 1) << "and touches it";
    EXPECT_NEAR(count, width_expected, 1.0) << "row " << r;
  }
  // The left border: the leftmost f b / z_far columns of the far plane have no right partner.
  int border_count = 0;
  for (int c = 0; c < camera.width; ++c) border_count += reasons[c] == kDepthShadow ? 1 : 0;
  EXPECT_NEAR(border_count - width_expected, fb / z_far, 1.0);
}

TEST(RgbdDepthModel, QuantisesToTheDepthUnit) {
  const PinholeCamera camera = depth_camera(64, 48);
  RgbdDepthParams p = quiet_params();
  for (const auto& [z, counts] :
       std::vector<std::pair<double, int>>{{1.23456, 1235}, {2.0004, 2000}, {0.7499, 750}}) {
    RandomStream stream(1, "q");
    std::vector<std::uint16_t> depth;
    d435_depth_image(plane(camera, z), plane(camera, z), camera, p, kGrey, stream, depth);
    std::size_t valid = 0;
    for (const std::uint16_t d : depth) {
      if (d == 0) continue;
      EXPECT_EQ(d, counts) << z;
      ++valid;
    }
    EXPECT_GT(valid, depth.size() / 2);
  }
  // A 5 mm unit: 1.23456 m -> 247 counts.
  p.depth_unit_m = 0.005;
  RandomStream stream(1, "q5");
  std::vector<std::uint16_t> depth;
  d435_depth_image(plane(camera, 1.23456), plane(camera, 1.23456), camera, p, kGrey, stream, depth);
  EXPECT_EQ(depth[depth.size() - 1], 247);
}

TEST(RgbdDepthModel, BeyondRangeAndTooNearAreZero) {
  const PinholeCamera camera = depth_camera(64, 48);
  const RgbdDepthParams p = quiet_params();  // min 0.2 m, max 10 m
  for (const double z : {10.5, 0.15}) {
    RandomStream stream(1, "range");
    std::vector<std::uint16_t> depth;
    std::vector<std::uint8_t> reasons;
    d435_depth_image(plane(camera, z), plane(camera, z), camera, p, kGrey, stream, depth, &reasons);
    const std::size_t last = depth.size() - 1;  // far from the left border
    EXPECT_EQ(depth[last], 0) << z;
    EXPECT_EQ(reasons[last], kDepthOutOfRange) << z;
  }
  RandomStream stream(1, "range");
  std::vector<std::uint16_t> depth;
  d435_depth_image(plane(camera, 9.9), plane(camera, 9.9), camera, p, kGrey, stream, depth);
  EXPECT_EQ(depth[depth.size() - 1], 9900);
}

TEST(RgbdDepthModel, DarkAndSpecularMaterialsGiveNoDepth) {
  const PinholeCamera camera = depth_camera(64, 48);
  const RgbdDepthParams p = quiet_params();  // dark below 0.03, specular above 0.5
  const std::vector<std::pair<DepthMaterial, std::uint8_t>> cases = {
      {{0.02, 0.0}, kDepthDark}, {{0.5, 0.8}, kDepthSpecular}, {{0.04, 0.4}, kDepthValid}};
  for (const auto& [material, reason] : cases) {
    RandomStream stream(1, "dark");
    std::vector<std::uint16_t> depth;
    std::vector<std::uint8_t> reasons;
    d435_depth_image(plane(camera, 1.0), plane(camera, 1.0), camera, p, {material}, stream, depth,
                     &reasons);
    const std::size_t last = depth.size() - 1;
    EXPECT_EQ(reasons[last], reason);
    EXPECT_EQ(depth[last], reason == kDepthValid ? 1000 : 0);
  }
}

TEST(RgbdDepthModel, DiscontinuitiesAreInvalidOnBothSides) {
  const PinholeCamera camera = depth_camera(64, 48);
  const RgbdDepthParams p = quiet_params();  // 5 %
  // The far plane on the left, the near one on the right: no shadow falls on the far side's edge.
  const IdealRangeImage left = synthetic(
      camera, [](double u) { return u >= 40.0 ? 1.0 : 1.2; }, [](int, int) { return 10.0; });
  RandomStream stream(1, "disc");
  std::vector<std::uint16_t> depth;
  std::vector<std::uint8_t> reasons;
  d435_depth_image(left, left, camera, p, kGrey, stream, depth, &reasons);
  const std::size_t row = 20 * 64;
  EXPECT_EQ(reasons[row + 39], kDepthDiscontinuity);  // far side of the edge (and shadowed)
  EXPECT_EQ(reasons[row + 40], kDepthDiscontinuity);  // near side
  EXPECT_EQ(reasons[row + 41], kDepthValid);
}

TEST(RgbdDepthModel, EmitterOffLosesFillOnTexturelessSurfacesOnly) {
  const PinholeCamera camera = depth_camera(128, 96);
  RgbdDepthParams p = quiet_params();
  const auto fill = [&](const IdealRangeImage& left) {
    RandomStream stream(3, "fill");
    std::vector<std::uint16_t> depth;
    d435_depth_image(left, left, camera, p, kGrey, stream, depth);
    // Columns beyond the left border band (f b / z = 5.8 px at 1 m).
    std::size_t valid = 0, total = 0;
    for (int r = 0; r < camera.height; ++r)
      for (int c = 16; c < camera.width; ++c, ++total)
        valid += depth[static_cast<std::size_t>(r) * camera.width + c] != 0 ? 1 : 0;
    return static_cast<double>(valid) / static_cast<double>(total);
  };
  const IdealRangeImage plain = plane(camera, 1.0);
  // A checker of 2-pixel squares, radiance 10 and 4: block contrast ~0.43, far above 0.02.
  const IdealRangeImage textured = synthetic(
      camera, [](double) { return 1.0; },
      [](int c, int r) { return ((c / 2 + r / 2) % 2) != 0 ? 10.0 : 4.0; });
  p.emitter = true;
  EXPECT_DOUBLE_EQ(fill(plain), 1.0);
  EXPECT_DOUBLE_EQ(fill(textured), 1.0);
  p.emitter = false;
  const double n = 96.0 * 112.0;
  // Each textureless pixel survives with probability 1 - 0.9: fill 0.1 +- 4 binomial sigma.
  EXPECT_NEAR(fill(plain), 0.1, 4.0 * std::sqrt(0.1 * 0.9 / n));
  EXPECT_DOUBLE_EQ(fill(textured), 1.0);
  p.textureless_invalid_probability = 0.5;
  EXPECT_NEAR(fill(plain), 0.5, 4.0 * std::sqrt(0.25 / n));
}

TEST(RgbdDepthModel, SameStreamSameBytes) {
  const PinholeCamera camera = depth_camera(64, 48);
  RgbdDepthParams p;
  p.emitter = false;
  p.textureless_invalid_probability = 0.5;
  const IdealRangeImage image = plane(camera, 2.0);
  std::vector<std::uint16_t> a, b, c;
  RandomStream sa(42, "d"), sb(42, "d"), sc(43, "d");
  d435_depth_image(image, image, camera, p, kGrey, sa, a);
  d435_depth_image(image, image, camera, p, kGrey, sb, b);
  d435_depth_image(image, image, camera, p, kGrey, sc, c);
  EXPECT_EQ(a, b);
  EXPECT_NE(a, c);
}

RgbdIntrinsics intrinsics(int w, int h, double f) {
  RgbdIntrinsics in{w, h, Eigen::Matrix3d::Identity()};
  in.K(0, 0) = in.K(1, 1) = f;
  in.K(0, 2) = (w - 1) / 2.0;
  in.K(1, 2) = (h - 1) / 2.0;
  return in;
}

TEST(RgbdDepthModel, AlignedDepthOfAFrontoParallelPlaneIsItsDepthAtColourPixels) {
  // A colour camera wider than the depth one (106 x 74 deg against 87 x 71 deg), so that its
  // border sees no depth.
  const RgbdIntrinsics d = intrinsics(160, 120, 84.0), c = intrinsics(320, 180, 120.0);
  const Eigen::Vector3d T(0.015, 0, 0);  // X_color = X_depth + T (the D435's)
  const double z = 2.0;
  const std::vector<std::uint16_t> depth(160 * 120, 2000);
  std::vector<std::uint16_t> aligned;
  align_depth_to_color(depth, d, c, Eigen::Matrix3d::Identity(), T, 0.001, aligned);
  ASSERT_EQ(aligned.size(), 320u * 180u);
  int checked_inside = 0, checked_outside = 0;
  for (int v = 0; v < 180; ++v) {
    for (int u = 0; u < 320; ++u) {
      // The plane point seen at colour pixel (u, v), in depth pixels.
      const double x_c = (u - c.K(0, 2)) / c.K(0, 0) * z, y_c = (v - c.K(1, 2)) / c.K(1, 1) * z;
      const double u_d = d.K(0, 0) * (x_c - T.x()) / z + d.K(0, 2);
      const double v_d = d.K(1, 1) * y_c / z + d.K(1, 2);
      const std::uint16_t got = aligned[static_cast<std::size_t>(v) * 320 + u];
      // rs2::align drops a depth pixel whose splat crosses the colour image's border, so the
      // outermost colour pixels are not asserted on.
      const bool colour_border = u < 2 || v < 2 || u > 317 || v > 177;
      if (u_d > 1.0 && u_d < 158.0 && v_d > 1.0 && v_d < 118.0 && !colour_border) {
        EXPECT_EQ(got, 2000) << u << ", " << v;
        ++checked_inside;
      } else if (u_d < -2.0 || u_d > 161.0 || v_d < -2.0 || v_d > 121.0) {
        EXPECT_EQ(got, 0) << u << ", " << v;
        ++checked_outside;
      }
    }
  }
  EXPECT_GT(checked_inside, 25000);
  EXPECT_GT(checked_outside, 1000);
}

TEST(RgbdDepthModel, AlignedDepthKeepsTheNearestWhereSurfacesOverlap) {
  const RgbdIntrinsics d = intrinsics(160, 120, 84.0), c = d;
  const Eigen::Vector3d T(0.1, 0, 0);
  // Columns 60..79 at 1 m, the rest at 3 m. In the colour image the near block moves by
  // f T / 1 = 8.4 px (colour columns 68..88), the far plane by 2.8 px (..62 and 82..): colour
  // columns 82..88 get both.
  std::vector<std::uint16_t> depth(160 * 120, 3000);
  for (int v = 0; v < 120; ++v)
    for (int u = 60; u < 80; ++u) depth[static_cast<std::size_t>(v) * 160 + u] = 1000;
  std::vector<std::uint16_t> aligned;
  align_depth_to_color(depth, d, c, Eigen::Matrix3d::Identity(), T, 0.001, aligned);
  for (int u = 68; u <= 88; ++u) EXPECT_EQ(aligned[60 * 160 + u], 1000) << u;
  EXPECT_EQ(aligned[60 * 160 + 90], 3000);
  EXPECT_EQ(aligned[60 * 160 + 40], 3000);
  // Between the far plane's splats and the near block's on the block's left: colour columns
  // 63..67 come from no depth pixel (the colour camera sees there what the depth one cannot).
  for (int u = 63; u <= 67; ++u) EXPECT_EQ(aligned[60 * 160 + u], 0) << u;
  EXPECT_EQ(aligned[60 * 160 + 62], 3000);
}

}  // namespace rgbd_depth_model_test
}  // namespace vtr
