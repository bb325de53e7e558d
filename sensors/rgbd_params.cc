#include "sensors/rgbd_params.h"

#include <cmath>

#include "engine/rotation.h"
#include "engine/scenario.h"
#include "sensors/frame_rate.h"

namespace vtr {
namespace {

void require_rate(ParamVisitor& v, double rate_hz) {
  if (!v.parsing()) return;
  const double dt_s = v.scenario()->physics.dt_s;
  v.require(divides_physics_rate(rate_hz, dt_s), "rate_hz",
            "must divide the physics rate 1/dt_s = " + std::to_string(1.0 / dt_s) + " Hz");
}

void visit_color(ParamVisitor& v, RgbdColorParams& c) {
  v.custom("resolution", image_resolution_param(c.width, c.height));
  v.number("fov_deg", c.fov_horizontal_deg, "deg", "full horizontal field of view (square pixels)")
      .within(1, 170, false, true);
  v.number("rate_hz", c.rate_hz, "Hz", "colour frame rate; must divide the physics rate 1/dt_s");
  require_rate(v, c.rate_hz);
  v.vector3("xyz_m", c.xyz_m, "m",
            "colour optical centre in the unit's mount frame (origin: the left IR imager)");
  v.number("exposure_s", c.exposure_s, "s", "exposure time").within(1e-7, 1);
  v.number("f_number", c.f_number, "", "aperture f-number").within(0.5, 64);
  v.group("noise", "photon transfer of the colour image; every term can be switched off",
          [&] { visit_camera_noise(v, c.noise); });
  v.group("optics", "the colour camera equation's optics and detector",
          [&] { visit_camera_optics(v, c.optics); });
}

void visit_depth(ParamVisitor& v, RgbdDepthParams& d) {
  v.custom("resolution", image_resolution_param(d.width, d.height));
  v.number("fov_deg", d.fov_horizontal_deg, "deg", "full horizontal field of view (square pixels)")
      .within(1, 170, false, true);
  v.number("rate_hz", d.rate_hz, "Hz", "depth frame rate; must divide the physics rate 1/dt_s");
  require_rate(v, d.rate_hz);
  v.number("baseline_m", d.baseline_m, "m", "left -> right IR imager distance").within(0.001, 1);
  v.number("subpixel_sigma_px", d.subpixel_sigma_px, "px",
           "disparity noise sigma_d: sigma_z = z^2 sigma_d / (f b)")
      .at_least(0);
  v.number("depth_unit_m", d.depth_unit_m, "m", "metres per depth count (depth_scale)")
      .within(1e-6, 0.1);
  v.number("min_m", d.min_m, "m", "nearer measured depths are invalid (0)").above(0);
  v.number("max_m", d.max_m, "m", "farther measured depths are invalid (0)");
  v.require(d.max_m > d.min_m, "max_m", "must exceed min_m");
  v.require(d.max_m / d.depth_unit_m <= 65535.0, "depth_unit_m",
            "max_m / depth_unit_m must fit the 16-bit depth image (<= 65535 counts)");
  v.number("discontinuity_fraction", d.discontinuity_fraction, "",
           "a 4-neighbour's z differing by more than this fraction of z: invalid")
      .above(0);
  v.number("occlusion_tolerance_fraction", d.occlusion_tolerance_fraction, "",
           "the right imager seeing a surface nearer by more than this fraction of z: occluded")
      .above(0);
  v.number("dark_albedo", d.dark_albedo, "", "materials of mean albedo below this give no depth")
      .within(0, 1);
  v.number("specular_max", d.specular_max, "",
           "materials of specular reflectance above this give no depth")
      .within(0, 1);
  v.flag("emitter", d.emitter, "the IR dot projector is on: full fill on textureless surfaces");
  v.integer("texture_block_px", d.texture_block_px, "px",
            "side of the block of the texture test (odd)")
      .within(3, 31);
  v.require(d.texture_block_px % 2 == 1, "texture_block_px", "must be odd");
  v.number("texture_min_contrast", d.texture_min_contrast, "",
           "emitter off: block contrast (sigma / mean of the IR image) below this = textureless")
      .at_least(0);
  v.number("textureless_invalid_probability", d.textureless_invalid_probability, "",
           "emitter off: probability that a textureless pixel is invalid")
      .within(0, 1);
}

}  // namespace

std::vector<std::string> rgbd_preset_names() {
  return {"d435"};
}

RgbdParams rgbd_preset(const std::string& name) {
  RgbdParams p;
  p.preset = name;
  // The struct defaults are the D435; its colour imager (OV2740) has 1.4 um pixels at f/2.0.
  p.color.optics.pixel_pitch_um = 1.4;
  p.color.exposure_s = 0.0001;
  return p;
}

namespace {

// `mount.orbit`: {distance_m, polar_deg, azimuth_deg, roll_deg} or absent; when present it
// replaces xyz_m and rpy_deg (read before it).
CustomParam mount_orbit_param(RgbdParams& p) {
  return {"{distance_m, polar_deg, azimuth_deg, roll_deg} or absent", "m, deg",
          "place the unit on a sphere around the body origin, looking at it: distance_m (> 0) "
          "from the origin, polar_deg from the body +z, azimuth_deg about +z from +x, roll_deg "
          "about the boresight (the unit's up towards the pole); replaces xyz_m and rpy_deg",
          [&p](const ConfigNode& node) {
            if (node.yaml().IsNull()) return;
            node.expect_map();
            MountOrbit o;
            o.distance_m = node.get<double>("distance_m", o.distance_m);
            node.check(std::isfinite(o.distance_m) && o.distance_m > 0.0 && o.distance_m <= 1e4,
                       "distance_m", "must be within (0, 10000] metres");
            o.polar_deg = node.get<double>("polar_deg", o.polar_deg);
            node.check(o.polar_deg >= 0.0 && o.polar_deg <= 180.0, "polar_deg",
                       "must be within [0, 180] degrees");
            o.azimuth_deg = node.get<double>("azimuth_deg", o.azimuth_deg);
            node.check(std::abs(o.azimuth_deg) <= 360.0, "azimuth_deg",
                       "must be within [-360, 360] degrees");
            o.roll_deg = node.get<double>("roll_deg", o.roll_deg);
            node.check(std::abs(o.roll_deg) <= 360.0, "roll_deg",
                       "must be within [-360, 360] degrees");
            node.reject_unknown_keys();
            const SensorMount m = orbit_mount(o);
            const Eigen::Vector3d xyz_m = m.p_BM_m;
            const Eigen::Vector3d rpy_deg = rpy_deg_from_rotation(m.R_BM.toRotationMatrix());
            // xyz_m / rpy_deg are read before the orbit: a value of the user's own (not zero,
            // and not the orbit's, which a resolved scenario repeats) would be dropped silently.
            const auto conflicts = [](const Eigen::Vector3d& given, const Eigen::Vector3d& own) {
              return !given.isZero(0.0) && (given - own).cwiseAbs().maxCoeff() > 1e-9;
            };
            if (conflicts(p.mount_xyz_m, xyz_m) || conflicts(p.mount_rpy_deg, rpy_deg))
              node.fail(
                  "orbit places the unit itself and replaces mount.xyz_m and mount.rpy_deg; "
                  "remove those keys (or set them to [0, 0, 0]), or the orbit");
            p.mount_orbit = o;
            p.mount_xyz_m = xyz_m;
            p.mount_rpy_deg = rpy_deg;
          },
          [&p] {
            YAML::Node n;
            if (!p.mount_orbit) return n;
            n["distance_m"] = p.mount_orbit->distance_m;
            n["polar_deg"] = p.mount_orbit->polar_deg;
            n["azimuth_deg"] = p.mount_orbit->azimuth_deg;
            n["roll_deg"] = p.mount_orbit->roll_deg;
            return n;
          }};
}

}  // namespace

void visit_params(ParamVisitor& v, RgbdParams& p) {
  v.choice("preset", p.preset, rgbd_preset_names(),
           "RGB-D camera whose defaults the other keys start from");
  if (v.parsing()) p = rgbd_preset(p.preset);
  v.group("mount",
          "where the unit rides: the origin is the left IR imager (the depth origin); rpy 0 "
          "looks along the body +x",
          [&] {
            v.entity("entity", p.mount_entity, {}, "body the unit rides on", true);
            v.vector3("xyz_m", p.mount_xyz_m, "m", "left IR imager in the body frame");
            v.vector3("rpy_deg", p.mount_rpy_deg, "deg", "unit roll, pitch, yaw in the body frame");
            v.custom("orbit", mount_orbit_param(p));
          });
  v.number("near_m", p.near_m, "m", "nothing closer is drawn").above(0);
  v.number("far_m", p.far_m, "m", "nothing farther is drawn");
  v.require(p.far_m > p.near_m, "far_m", "must exceed near_m");
  v.group("color", "the colour imager", [&] { visit_color(v, p.color); });
  v.group("depth", "the active-stereo depth imagers and the depth model (rgbd_depth_model.h)",
          [&] { visit_depth(v, p.depth); });
  v.flag("align_depth_to_color", p.align_depth_to_color,
         "also publish and record the depth reprojected into the colour image (rs2::align)");
  v.flag("record", p.record,
         "write frames/<sensor>/ (NNNNNN_color.png, NNNNNN_depth.png 16-bit, meta.json)");
  v.integer("record_every", p.record_every, "frames",
            "with record: write images whose own sequence % this == 0")
      .at_least(1);
}

}  // namespace vtr
