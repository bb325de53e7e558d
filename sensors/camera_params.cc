#include "sensors/camera_params.h"

#include <cmath>

#include "engine/scenario.h"
#include "engine/scenario_writer.h"
#include "interfaces/units.h"
#include "sensors/camera_distortion.h"
#include "sensors/frame_rate.h"

namespace vtr {

void visit_camera_noise(ParamVisitor& v, CameraNoiseParams& n) {
  v.flag("enabled", n.enabled, "false: the noise-free image, quantised");
  v.number("read_sigma_e", n.read_sigma_e, "e-", "read noise, rms (EO)").at_least(0);
  v.number("full_well_e", n.full_well_e, "e-",
           "full-well capacity; gain = full_well / (2^bits - 1)")
      .within(10, 1e7);
  v.flag("shot_noise", n.shot_noise, "Poisson photon noise (EO)");
  v.number("prnu", n.prnu, "", "photo-response non-uniformity, relative sigma (EO)").within(0, 0.5);
  v.number("dsnu_e", n.dsnu_e, "e-", "dark-signal non-uniformity, sigma (EO)").at_least(0);
  v.integer("bit_depth", n.bit_depth, "bits", "ADC bits of the linear signal (EO)").within(8, 16);
  v.number("netd_k", n.netd_k, "K", "noise-equivalent temperature difference at 300 K (IR)")
      .at_least(0);
}

void visit_camera_optics(ParamVisitor& v, CameraOpticsParams& o) {
  v.number("pixel_pitch_um", o.pixel_pitch_um, "um", "pixel pitch").within(0.1, 100);
  v.number("quantum_efficiency", o.quantum_efficiency, "", "electrons per photon")
      .within(0, 1, true, false);
  v.number("wavelength_nm", o.wavelength_nm, "nm", "mean wavelength of the band")
      .within(100, 20000);
  v.number("transmission", o.transmission, "", "lens transmission").within(0, 1, true, false);
}

namespace {

void visit_ir(ParamVisitor& v, CameraIrParams& ir) {
  v.number("band_lo_um", ir.band_lo_um, "um", "lower band edge").within(0.5, 100);
  v.number("band_hi_um", ir.band_hi_um, "um", "upper band edge").within(0.5, 100);
  v.require(ir.band_hi_um > ir.band_lo_um, "band_hi_um", "must exceed band_lo_um");
  v.number("gain_counts_per_radiance", ir.gain_counts_per_radiance, "counts/(W m^-2 sr^-1)",
           "counts per unit in-band radiance")
      .above(0);
  v.number("offset_counts", ir.offset_counts, "counts", "counts at zero radiance").within(0, 65535);
}

YAML::Node flow_list(std::initializer_list<YAML::Node> items) {
  YAML::Node out(YAML::NodeType::Sequence);
  for (const auto& item : items) out.push_back(item);
  out.SetStyle(YAML::EmitterStyle::Flow);
  return out;
}

}  // namespace

CustomParam image_resolution_param(int& width, int& height) {
  return {"[width, height]", "px", "image size in whole pixels, 16..4096 each",
          [&width, &height](const ConfigNode& res) {
            const std::vector<double> wh = res.as_number_list();
            if (wh.size() != 2 || wh[0] != std::floor(wh[0]) || wh[1] != std::floor(wh[1]) ||
                wh[0] < 16 || wh[1] < 16 || wh[0] > 4096 || wh[1] > 4096) {
              res.fail("expected [width, height] in whole pixels, 16..4096");
            }
            width = static_cast<int>(wh[0]);
            height = static_cast<int>(wh[1]);
          },
          [&width, &height] {
            return flow_list({YAML::Node(width), YAML::Node(height)});
          }};
}

std::vector<std::string> camera_preset_names() {
  return {"eo_gt1290c", "ir_lwir_1024"};
}

CameraParams camera_preset(const std::string& name) {
  CameraParams p;
  p.preset = name;
  if (name == "eo_gt1290c") return p;  // the struct defaults are seed 003's EO camera
  p.band = "lwir";
  p.width = 1024;
  p.height = 768;
  p.fov_horizontal_deg = 56.0;
  p.noise.bit_depth = 16;
  return p;
}

void visit_params(ParamVisitor& v, CameraParams& p) {
  v.choice("preset", p.preset, camera_preset_names(),
           "camera whose defaults the other keys start from");
  if (v.parsing()) p = camera_preset(p.preset);
  v.choice("band", p.band, {"visible", "lwir"},
           "visible: shaded RGB radiance; lwir: 8-14 um thermal radiance");
  v.group("mount", "where the left camera rides; rpy 0 looks along the body +x", [&] {
    v.entity("entity", p.mount_entity, {}, "body the camera rides on", true);
    v.vector3("xyz_m", p.mount_xyz_m, "m", "mount position in the body frame");
    v.vector3("rpy_deg", p.mount_rpy_deg, "deg", "mount roll, pitch, yaw in the body frame");
  });
  v.custom("resolution", image_resolution_param(p.width, p.height));
  v.number("fov_deg", p.fov_horizontal_deg, "deg", "full horizontal field of view (square pixels)")
      .within(1, 170, false, true);
  v.number("rate_hz", p.rate_hz, "Hz", "frame rate; must divide the physics rate 1/dt_s");
  if (v.parsing()) {
    const double dt_s = v.scenario()->physics.dt_s;
    v.require(divides_physics_rate(p.rate_hz, dt_s), "rate_hz",
              "must divide the physics rate 1/dt_s = " + std::to_string(1.0 / dt_s) + " Hz");
  }
  v.number("near_m", p.near_m, "m", "nothing closer is drawn").above(0);
  v.number("far_m", p.far_m, "m", "nothing farther is drawn");
  v.require(p.far_m > p.near_m, "far_m", "must exceed near_m");
  v.integer("antialias_samples", p.antialias_samples, "samples",
            "MSAA samples of the image (1 = off; at most llvmpipe's 4); depth and object ids are "
            "never multisampled")
      .within(1, 4);
  v.custom(
      "stereo",
      {"{baseline_m, trigger_skew_s} or absent", "m, s",
       "a second camera at -baseline_m along the mount's y, parallel (absent = mono); the right "
       "image is taken trigger_skew_s later (a whole number of physics steps, less than a frame)",
       [&](const ConfigNode& node) {
         if (node.yaml().IsNull()) return;  // the resolved YAML of a mono camera
         node.expect_map();
         p.stereo.enabled = true;
         p.stereo.baseline_m = node.get<double>("baseline_m", p.stereo.baseline_m);
         node.check(p.stereo.baseline_m > 0.0 && p.stereo.baseline_m <= 100.0, "baseline_m",
                    "must be within (0, 100] metres");
         p.stereo.trigger_skew_s = node.get<double>("trigger_skew_s", p.stereo.trigger_skew_s);
         const double dt_s = v.scenario()->physics.dt_s;
         const double steps = p.stereo.trigger_skew_s / dt_s;
         node.check(p.stereo.trigger_skew_s >= 0.0 && std::abs(steps - std::round(steps)) < 1e-6 &&
                        p.stereo.trigger_skew_s < 1.0 / p.rate_hz - 0.5 * dt_s,
                    "trigger_skew_s",
                    "must be a whole number of physics steps (dt_s = " + std::to_string(dt_s) +
                        " s), >= 0 and less than one frame period");
         node.reject_unknown_keys();
       },
       [&] {
         if (!p.stereo.enabled) return YAML::Node(YAML::NodeType::Null);
         YAML::Node out(YAML::NodeType::Map);
         out["baseline_m"] = number_node(p.stereo.baseline_m);
         out["trigger_skew_s"] = number_node(p.stereo.trigger_skew_s);
         out.SetStyle(YAML::EmitterStyle::Flow);
         return out;
       }});
  v.number("exposure_s", p.exposure_s, "s", "exposure time (EO)").within(1e-7, 1);
  v.number("f_number", p.f_number, "", "aperture f-number (EO)").within(0.5, 64);
  v.group("distortion", "OpenCV's lens model (cv::undistort with these inverts it)", [&] {
    v.number("k1", p.distortion[0], "", "radial r^2").within(-1, 1);
    v.number("k2", p.distortion[1], "", "radial r^4").within(-1, 1);
    v.number("p1", p.distortion[2], "", "tangential").within(-0.1, 0.1);
    v.number("p2", p.distortion[3], "", "tangential").within(-0.1, 0.1);
    v.number("k3", p.distortion[4], "", "radial r^6").within(-1, 1);
  });
  if (v.parsing()) {
    // What the renderer allocates for the view: the covering render (distortion grows it), three
    // RGBA32F attachments and a depth buffer per layer, and the multisampled colour and depth.
    const PinholeCamera out = pinhole_from_fov(p.width, p.height, p.fov_horizontal_deg * kPi / 180);
    const PinholeCamera render = covering_render_camera(out, p.distortion);
    v.require(render.width <= 8192 && render.height <= 8192, "distortion",
              "this distortion needs a " + std::to_string(render.width) + " x " +
                  std::to_string(render.height) +
                  " render to cover the image; at most 8192 x 8192");
    const double layers = p.stereo.enabled ? 2.0 : 1.0;
    const double bytes =
        static_cast<double>(render.width) * render.height * layers *
        (4.0 * 16.0 + 4.0 + (p.antialias_samples > 1 ? p.antialias_samples * 20.0 : 0.0));
    v.require(bytes <= 4.0 * 1024 * 1024 * 1024, "resolution",
              "this camera's render buffers would take " + std::to_string(bytes / 1073741824.0) +
                  " GiB (resolution x stereo x antialias_samples); at most 4 GiB");
  }
  v.group("noise", "photon transfer (EO) and NETD (IR); every term can be switched off",
          [&] { visit_camera_noise(v, p.noise); });
  v.group("optics", "the EO camera equation's optics and detector",
          [&] { visit_camera_optics(v, p.optics); });
  v.group("ir", "the LWIR band and its radiance -> counts response", [&] { visit_ir(v, p.ir); });
  v.flag(
      "record", p.record,
      "write frames/<sensor>/ (PNG pairs, depth and object-id npy, index.csv, calibration.yaml)");
  v.integer("record_every", p.record_every, "frames",
            "with record: write frames whose sequence % this == 0")
      .at_least(1);
}

}  // namespace vtr
