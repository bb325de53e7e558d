#include "tests/sensors/laser_range_finder.h"

#include <cmath>

#include "engine/input_error.h"
#include "engine/random_stream.h"
#include "engine/rotation.h"
#include "sensors/sensor_mount.h"

namespace vtr {
namespace {

class LaserRangeFinder final : public SimSensor {
 public:
  LaserRangeFinder(const SensorSpec& spec, const World& world, SensorRuntime& runtime)
      : name_(spec.name),
        p_(spec.params.get<LaserRangeFinderParams>()),
        runtime_(runtime),
        noise_(runtime.scenario.seed, "sensor/" + spec.name + "/noise") {
    const auto body = world.find_body(p_.mount_entity);
    if (!body) throw RunFailure("sensor '" + name_ + "': no body '" + p_.mount_entity + "'");
    body_ = *body;
    mount_.p_BM_m = p_.mount_xyz_m;
    mount_.R_BM = quaternion_from_rpy_deg(p_.mount_rpy_deg);
    stride_ = std::llround(1.0 / (p_.rate_hz * runtime.scenario.physics.dt_s));
    // The beam is the centre ray of a one-pixel view: pixel centre (0.5, 0.5) = principal point.
    RenderViewRequest request;
    request.camera = {1, 1, 1e6, 1e6, 0.5, 0.5, 0.01, p_.max_range_m};
    request.channels = kRenderRange | kRenderObjectId;
    view_ = runtime.add_render_view(request);
    outputs_.publish(&reading_);
  }

  const std::string& name() const override { return name_; }
  std::int64_t stride_steps() const override { return stride_; }
  void capture(const World& world) override {
    runtime_.render_views(world, {{view_, pose_in_world(world), &image_}});
    reading_.sequence = frames_++;
    reading_.stamp_s = world.time_s();
    const double r = image_.range_m[0];
    reading_.valid = image_.object_id[0] != 0 && r <= p_.max_range_m;
    reading_.true_range_m = reading_.valid ? r : 0.0;
    reading_.range_m = reading_.valid ? r + p_.sigma_m * noise_.normal() : 0.0;
  }
  void finish() override {}
  std::uint64_t frame_count() const override { return frames_; }
  double period_s() const override { return 1.0 / p_.rate_hz; }
  Eigen::Isometry3d pose_in_world(const World& world) const override {
    return optical_pose_in_world(world.state(body_).pose(), mount_);
  }
  bool recording() const override { return false; }
  bool records(std::uint64_t) const override { return false; }
  std::string frame_file(std::uint64_t, const std::string&) const override { return ""; }

 private:
  std::string name_;
  LaserRangeFinderParams p_;
  SensorRuntime& runtime_;
  RandomStream noise_;
  SensorMount mount_;
  std::size_t body_ = 0;
  std::int64_t stride_ = 1;
  std::size_t view_ = 0;
  IdealRangeImage image_;
  RangeReading reading_;
  std::uint64_t frames_ = 0;
};

}  // namespace

void visit_params(ParamVisitor& v, LaserRangeFinderParams& p) {
  v.group("mount", "where the sensor rides; rpy 0 looks along the body +x", [&] {
    v.entity("entity", p.mount_entity, {}, "body the sensor rides on", true);
    v.vector3("xyz_m", p.mount_xyz_m, "m", "mount position in the body frame");
    v.vector3("rpy_deg", p.mount_rpy_deg, "deg", "mount roll, pitch, yaw in the body frame");
  });
  v.number("rate_hz", p.rate_hz, "Hz", "readings per second").above(0);
  v.number("max_range_m", p.max_range_m, "m", "farther: no reading").above(0);
  v.number("sigma_m", p.sigma_m, "m", "Gaussian range noise").at_least(0);
}

void register_laser_range_finder(Extensions& extensions) {
  ComponentType type;
  type.name = "laser_range_finder";
  type.description = "single-beam laser range finder along the mount's +x (tests only)";
  declare_params<LaserRangeFinderParams>(type);
  type.outputs = {OutputKind<RangeReading>::name};
  type.create_sensor = [](const SensorSpec& spec, const World& world, SensorRuntime& runtime) {
    return std::unique_ptr<SimSensor>(std::make_unique<LaserRangeFinder>(spec, world, runtime));
  };
  extensions.sensors.add(std::move(type));
}

}  // namespace vtr
