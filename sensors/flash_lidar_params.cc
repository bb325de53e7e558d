#include "sensors/flash_lidar_params.h"

#include <cmath>

#include "engine/scenario.h"
#include "engine/scenario_writer.h"
#include "interfaces/units.h"
#include "sensors/frame_rate.h"

namespace vtr {
namespace {

double vertical_fov_for_square_pixels(double fov_h_deg, int width, int height) {
  const double half_h = fov_h_deg * kPi / 360.0;
  return 2.0 * std::atan(std::tan(half_h) * height / width) * 180.0 / kPi;
}

void visit_laser(ParamVisitor& v, LidarLaserParams& l) {
  v.number("pulse_energy", l.pulse_energy, "", "E, relative pulse energy (seed 000 Fig. 14c: 1 %)")
      .above(0);
  v.number("gain", l.gain, "", "g, receiver gain / sensitivity setting").above(0);
  v.number("nd_transmission", l.nd_transmission, "",
           "ND filter transmission (seed 000 Fig. 5c: 1e-4)")
      .within(0, 1, true, false);
  v.number("radiometric_constant_counts_m2", l.radiometric_constant_counts_m2, "counts m^2",
           "K: counts of a rho = 1 diffuse plate at 1 m, normal incidence")
      .above(0);
  v.number("detection_threshold", l.detection_threshold_counts, "counts",
           "V_th: weaker returns are not reported")
      .above(0);
  v.number("saturation_level", l.saturation_level_counts, "counts",
           "amplitude at which a pixel saturates (12-bit ADC)");
  v.require(
      l.saturation_level_counts > l.detection_threshold_counts && l.saturation_level_counts <= 4095,
      "saturation_level", "must exceed detection_threshold and be at most 4095 (12-bit)");
  v.number("retro_gain", l.retro_gain, "", "peak f(theta) of retro-reflective material").above(0);
  v.number("retro_acceptance_deg", l.retro_acceptance_deg, "deg",
           "incidence angle where the retro lobe falls to 1/e")
      .above(0);
}

void visit_noise(ParamVisitor& v, LidarNoiseParams& n) {
  v.flag("enabled", n.enabled, "false: the ideal frame (threshold and clipping only)");
  v.number("range_sigma_m", n.range_sigma_m, "m", "a of the range sigma = a + b r").at_least(0);
  v.number("range_sigma_per_m", n.range_sigma_per_m, "m/m", "b of the range sigma = a + b r")
      .at_least(0);
  v.group("range_walk", "leading-edge range walk (c/2) t_rise (V_th / A)", [&] {
    v.flag("enabled", n.range_walk_enabled, "apply the range walk");
    v.number("rise_time_s", n.rise_time_s, "s", "pulse rise time").at_least(0);
  });
  v.number("quantization_m", n.quantization_m, "m",
           "range quantum (2^-6 ft, seed 002 Table 1); 0 = off")
      .at_least(0);
  v.number("dead_pixel_fraction", n.dead_pixel_fraction, "", "fixed dead pixels (seed 000 Fig. 17)")
      .within(0, 1);
  v.number("hot_pixel_fraction", n.hot_pixel_fraction, "",
           "fixed hot pixels that report random returns")
      .within(0, 1);
  v.number("gain_nonuniformity", n.gain_nonuniformity, "", "per-pixel gain spread (relative sigma)")
      .within(0, 0.5, false, true);
  v.number("dropout_probability", n.dropout_probability, "",
           "per pixel and frame chance of losing a return")
      .within(0, 1);
  v.group("lut_bias",
          "per-frame range bias of the generalised LUT (seed 002 Sec. 4.5): each frame draws one "
          "b ~ N(mean_m, sigma_m^2) and adds it to every return of that frame; assumed "
          "independent of range; off in every preset and whenever noise is disabled",
          [&] {
            v.flag("enabled", n.lut_bias.enabled, "draw and apply the per-frame bias");
            v.number("mean_m", n.lut_bias.mean_m, "m",
                     "mean bias (seed 002: 11.11, 11.95, 11.01 ft at 12.4 ft -> -1.043 ft)")
                .within(-10, 10);
            v.number("sigma_m", n.lut_bias.sigma_m, "m",
                     "standard deviation of the bias across frames (seed 002: 0.516 ft)")
                .at_least(0);
          });
}

}  // namespace

std::vector<std::string> flash_lidar_preset_names() {
  return {"asc_128", "peregrine_32x128", "peregrine_32x128_measured", "peregrine_32x128_ideal"};
}

FlashLidarParams flash_lidar_preset(const std::string& name) {
  FlashLidarParams p;
  p.preset = name;
  if (name == "asc_128")
    return p;  // the struct defaults are seed 000's 128x128 camera, 30 deg lens
  p.width = 128;
  p.height = 32;
  p.fov_horizontal_deg = 15.0;
  p.fov_vertical_deg = vertical_fov_for_square_pixels(15.0, 128, 32);
  p.rate_hz = 25.0;
  if (name == "peregrine_32x128_measured") {
    p.noise.range_sigma_m = 0.2;  // seed 002: sigma 0.2 m observed at 30 m
    p.noise.range_sigma_per_m = 0.0;
  }
  // Seed 002's question of what the sensor's noise costs: the same camera without any error
  // term (the ideal frame: detection threshold, saturation and range limits only).
  if (name == "peregrine_32x128_ideal") p.noise.enabled = false;
  return p;
}

void visit_params(ParamVisitor& v, FlashLidarParams& p) {
  v.choice("preset", p.preset, flash_lidar_preset_names(),
           "camera whose defaults the other keys start from");
  if (v.parsing()) p = flash_lidar_preset(p.preset);
  v.group("mount", "where the sensor rides; rpy 0 looks along the body +x", [&] {
    v.entity("entity", p.mount_entity, {}, "body the sensor rides on", true);
    v.vector3("xyz_m", p.mount_xyz_m, "m", "mount position in the body frame");
    v.vector3("rpy_deg", p.mount_rpy_deg, "deg", "mount roll, pitch, yaw in the body frame");
  });
  v.custom("resolution", {"[width, height]", "px", "image size in whole pixels, 1..4096 each",
                          [&](const ConfigNode& res) {
                            const std::vector<double> wh = res.as_number_list();
                            if (wh.size() != 2 || wh[0] != std::floor(wh[0]) ||
                                wh[1] != std::floor(wh[1]) || wh[0] < 1 || wh[1] < 1 ||
                                wh[0] > 4096 || wh[1] > 4096) {
                              res.fail("expected [width, height] in whole pixels, 1..4096");
                            }
                            p.width = static_cast<int>(wh[0]);
                            p.height = static_cast<int>(wh[1]);
                          },
                          [&] {
                            YAML::Node out(YAML::NodeType::Sequence);
                            out.push_back(p.width);
                            out.push_back(p.height);
                            out.SetStyle(YAML::EmitterStyle::Flow);
                            return out;
                          }});
  bool both_fovs_given = false;
  v.custom("fov_deg", {"number or [horizontal, vertical]", "deg",
                       "full field of view; one number is the horizontal one (square pixels)",
                       [&](const ConfigNode& fov) {
                         if (fov.yaml().IsSequence()) {
                           const std::vector<double> hv = fov.as_number_list();
                           if (hv.size() != 2)
                             fov.fail("expected a number or [horizontal, vertical]");
                           p.fov_horizontal_deg = hv[0];
                           p.fov_vertical_deg = hv[1];
                           both_fovs_given = true;
                         } else {
                           p.fov_horizontal_deg = fov.as_number();
                         }
                       },
                       [&] {
                         YAML::Node out(YAML::NodeType::Sequence);
                         out.push_back(number_node(p.fov_horizontal_deg));
                         out.push_back(number_node(p.fov_vertical_deg));
                         out.SetStyle(YAML::EmitterStyle::Flow);
                         return out;
                       }});
  if (v.parsing()) {
    if (!both_fovs_given) {
      p.fov_vertical_deg = vertical_fov_for_square_pixels(p.fov_horizontal_deg, p.width, p.height);
    }
    v.require(p.fov_horizontal_deg > 0 && p.fov_horizontal_deg < 170 && p.fov_vertical_deg > 0 &&
                  p.fov_vertical_deg < 170,
              "fov_deg", "field of view must be within (0, 170) degrees");
  }
  v.number("rate_hz", p.rate_hz, "Hz", "frame rate; must divide the physics rate 1/dt_s");
  if (v.parsing()) {
    const double dt_s = v.scenario()->physics.dt_s;
    v.require(divides_physics_rate(p.rate_hz, dt_s), "rate_hz",
              "must divide the physics rate 1/dt_s = " + std::to_string(1.0 / dt_s) + " Hz");
  }
  v.number("min_range_m", p.min_range_m, "m", "closer returns are not reported").above(0);
  v.number("max_range_m", p.max_range_m, "m", "farther returns are not reported");
  v.require(p.max_range_m > p.min_range_m, "max_range_m", "must exceed min_range_m");
  v.group("distortion", "radial lens distortion x_d = x_u (1 + k1 r^2 + k2 r^4)", [&] {
    v.number("k1", p.k1, "", "r^2 coefficient").within(-1, 1, true, true);
    v.number("k2", p.k2, "", "r^4 coefficient").within(-1, 1, true, true);
  });
  v.group("laser", "transmitter and receiver of A = K E g ND rho f(theta) exp(-2 alpha r) / r^2",
          [&] { visit_laser(v, p.laser); });
  v.group("noise", "range errors and detector defects; every term can be switched off",
          [&] { visit_noise(v, p.noise); });
  v.flag("record", p.record, "write frames/<sensor>/ (npy, PNG, PCD, index.csv)");
  v.integer("record_every", p.record_every, "frames",
            "with record: write frames whose sequence % this == 0")
      .at_least(1);
  v.flag("record_udp", p.record_udp,
         "with record: also write each frame as the Peregrine's 11 UDP payloads, "
         "<frame>_udp.b64, one Base64 payload per line (as seed 002 Sec. 3.8's logger kept them)");
  v.choice("wire_format", p.wire_format, {"float", "peregrine"},
           "float: frames as measured; peregrine: rounded to the Peregrine wire format (range in "
           "2^-6 ft, 12-bit intensity, no-return for dead pixels), as a host on the UDP link sees "
           "them (implied by a bridge)");
  v.group("bridge", "vtr as the Peregrine camera on UDP for a separate host process (SIL/HIL)",
          [&] { visit_params(v, p.bridge); });
}

}  // namespace vtr
