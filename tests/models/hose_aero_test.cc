// The hose and drogue force laws (issue 6, RflySimAAR Ch. 10) and the ISA air they use, against
// hand-computed values and the US Standard Atmosphere 1976 tables.
#include "models/hose_aero.h"

#include <gtest/gtest.h>

#include <cmath>

#include "engine/atmosphere.h"

namespace vtr {
namespace {

TEST(HoseAero, NormalDragCoefficientFollowsEachReynoldsBand) {
  EXPECT_NEAR(hose_normal_drag_coefficient(0.5), 17.4231, 1e-4);    // 10 Re^-0.801
  EXPECT_NEAR(hose_normal_drag_coefficient(100.0), 1.52546, 1e-5);  // 10 Re^-0.4083
  EXPECT_DOUBLE_EQ(hose_normal_drag_coefficient(1e5), 1.2);
  EXPECT_NEAR(hose_normal_drag_coefficient(1e6), 0.276167, 1e-6);  // 0.002128 Re^0.3522
  EXPECT_DOUBLE_EQ(hose_normal_drag_coefficient(1e7), 0.45);
}

TEST(HoseAero, SkinFrictionCoefficientFollowsBothReynoldsBands) {
  EXPECT_NEAR(hose_skin_friction_coefficient(1000.0), 0.0463983, 1e-7);  // 4.6409 Re^-0.6667
  EXPECT_NEAR(hose_skin_friction_coefficient(1e5), 0.00680798, 1e-8);    // 0.0464 Re^-0.1667
}

TEST(HoseAero, CrossFlowLinkFeelsOnlyNormalDrag) {
  HoseLinkAero link;
  link.radius_m = 0.0336;
  link.length_m = 1.5;
  link.air_density_kgpm3 = 0.9;
  link.fixed_normal_cd = 1.1;
  // Axis along z, air-relative velocity along x: rho r l C_d v^2 against the motion.
  const Eigen::Vector3d f =
      hose_link_aero_force(link, Eigen::Vector3d(50, 0, 0), Eigen::Vector3d::UnitZ());
  EXPECT_NEAR(f.x(), -0.9 * 0.0336 * 1.5 * 1.1 * 2500, 1e-9);
  EXPECT_NEAR(f.y(), 0.0, 1e-12);
  EXPECT_NEAR(f.z(), 0.0, 1e-12);
}

TEST(HoseAero, InclinedLinkAddsSkinFrictionAlongItsAxis) {
  HoseLinkAero link;
  link.radius_m = 0.0336;
  link.length_m = 1.0;
  link.air_density_kgpm3 = 0.9091;
  link.kinematic_viscosity_m2ps = 1.863e-5;
  const Eigen::Vector3d axis(std::cos(0.3), 0, -std::sin(0.3));
  const Eigen::Vector3d v(120, 0, 0);
  const Eigen::Vector3d f = hose_link_aero_force(link, v, axis);
  const double v_axial = v.dot(axis), v_normal = 120 * std::sin(0.3);
  const double re_f = M_PI * 0.0336 * 120 / (1.863e-5 * std::sin(0.3));
  const double cf = 0.0464 * std::pow(re_f, -0.1667);
  const double re_d = 2 * 0.0336 * 120 / 1.863e-5;
  const double cd = 0.002128 * std::pow(re_d, 0.3522);
  EXPECT_NEAR(f.dot(axis), -0.9091 * M_PI * 0.0336 * cf * v_axial * v_axial, 1e-9);
  const Eigen::Vector3d normal_dir = (v - v_axial * axis).normalized();
  EXPECT_NEAR(f.dot(normal_dir), -0.9091 * 0.0336 * cd * v_normal * v_normal, 1e-9);
}

TEST(HoseAero, DrogueDragIsHalfRhoVSquaredAreaCd) {
  const Eigen::Vector3d f = drogue_drag_force(0.9091, 0.61, 0.8, Eigen::Vector3d(120, 0, 0));
  EXPECT_NEAR(f.x(), -0.5 * 0.9091 * 14400 * M_PI * 0.61 * 0.61 / 4 * 0.8, 1e-9);
  EXPECT_NEAR(f.x(), -1530.0, 2.0);
}

TEST(Atmosphere, MatchesTheStandardAtmosphereTables) {
  const AirProperties sea = isa_air(0.0);
  EXPECT_NEAR(sea.density_kgpm3, 1.2250, 1e-4);
  EXPECT_NEAR(sea.dynamic_viscosity_pas, 1.7894e-5, 1e-8);
  const AirProperties h3 = isa_air(3000.0);  // T 268.65 K, p 70.11 kPa, rho 0.9091 kg/m^3
  EXPECT_NEAR(h3.temperature_k, 268.65, 1e-9);
  EXPECT_NEAR(h3.pressure_pa, 70109.0, 15.0);
  EXPECT_NEAR(h3.density_kgpm3, 0.9091, 5e-4);
  EXPECT_NEAR(h3.kinematic_viscosity_m2ps, 1.863e-5, 0.01e-5);
  const AirProperties h11 = isa_air(11000.0);
  EXPECT_NEAR(h11.temperature_k, 216.65, 1e-9);
  EXPECT_NEAR(h11.density_kgpm3, 0.3639, 5e-4);
  // Altitudes are geopotential: the 1976 table gives 0.19367 kg/m^3 at H = 15 km.
  EXPECT_NEAR(isa_air(15000.0).density_kgpm3, 0.19367, 1e-4);
}

}  // namespace
}  // namespace vtr
