// The loaded, validated scenario: immutable after loading, every default resolved
// (MuJoCo's model/state split: all that changes during a run lives in the run state).
#pragma once

#include <yaml-cpp/yaml.h>

#include <Eigen/Core>
#include <cstdint>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "engine/mesh.h"
#include "engine/params.h"

namespace vtr {

/// Position and orientation as written in YAML.
struct PoseSpec {
  Eigen::Vector3d xyz_m = Eigen::Vector3d::Zero();    ///< position in the world, metres
  Eigen::Vector3d rpy_deg = Eigen::Vector3d::Zero();  ///< roll, pitch, yaw (R = Rz Ry Rx), degrees
};

/// Fixed-step integration settings.
struct PhysicsSpec {
  double dt_s = 0.002;         ///< control / recording step, seconds (> 0)
  int substeps = 1;            ///< Bullet steps per dt_s (>= 1)
  int solver_iterations = 10;  ///< sequential-impulse iterations per Bullet step (>= 1)
  Eigen::Vector3d gravity_mps2{0.0, 0.0, -9.80665};  ///< gravity in the world frame, m/s^2
};

/// Axis-aligned box that every body must stay inside.
struct WorldSpec {
  Eigen::Vector3d bounds_min_m{-1000.0, -1000.0, -100.0};  ///< lower corner, metres
  Eigen::Vector3d bounds_max_m{1000.0, 1000.0, 1000.0};    ///< upper corner, metres
};

/// Air along the sensor lines of sight (later: density, temperature for models).
struct AtmosphereSpec {
  /// Beer-Lambert extinction coefficient alpha, 1/km (>= 0; seed 002 Sec. 2.3.3.3). YAML may give
  /// `fog_visibility_m` V instead: alpha = 3.912 / V (Koschmieder).
  double extinction_per_km = 0.0;
};

/// Wind disturbance model: "none", or "dryden" (MIL-F-8785C forming filters, driven by the
/// stream "turbulence" of the run seed, carried by the mean airspeed: a tanker's, or the wind's).
struct TurbulenceSpec {
  std::string model = "none";      ///< disturbance model name
  std::string severity = "light";  ///< dryden: "light", "moderate" or "severe"
};

/// Steady wind of the air mass.
struct WindSpec {
  /// Air velocity over the ground, world frame, m/s (in an airborne scenario's trim frame the
  /// tanker's motion through the air is added by the tanker).
  Eigen::Vector3d velocity_mps = Eigen::Vector3d::Zero();
};

/// The sun and the sky that cameras see (environment.lighting).
struct LightingSpec {
  double sun_azimuth_deg = 135.0;   ///< sun direction from world +x, counter-clockwise to +y, deg
  double sun_elevation_deg = 45.0;  ///< sun above the world x-y plane, degrees
  double sun_irradiance_wpm2 = 1000.0;  ///< sun irradiance on a surface facing it, W m^-2
  double ambient_fraction = 0.2;        ///< sky irradiance as a fraction of the sun's, >= 0
};

/// Everything outside the bodies: the environment owns the air (engine/air_mass.h) and the light.
struct EnvironmentSpec {
  AtmosphereSpec atmosphere;
  WindSpec wind;
  TurbulenceSpec turbulence;
  LightingSpec lighting;
  double sky_temperature_k = 230.0;  ///< effective LWIR sky temperature reflected by surfaces, K
};

/// A texture computed in the body's own frame (materials.NAME.pattern).
struct PatternSpec {
  std::string type = "none";         ///< none | checker | random_shapes
  double feature_size_m = 0.05;      ///< random_shapes: size of one shape cell, metres
  double square_m = 0.1;             ///< checker: edge of one square (cube), metres
  std::int64_t seed = 0;             ///< random_shapes: seed of the shapes
  double emissivity_contrast = 0.0;  ///< IR: emissivity runs from (1 - this) eps at pattern
                                     ///< level 0 to eps at level 1
};

/// Surface properties used by physics (friction, restitution) and sensors (the rest).
struct MaterialSpec {
  double reflectivity = 0.5;                 ///< diffuse reflectance at the LiDAR wavelength, 0..1
  bool retroreflective = false;              ///< retro-reflective tape or paint
  Eigen::Vector3d color_rgb{0.7, 0.7, 0.7};  ///< linear RGB albedo, 0..1 each
  double emissivity = 0.9;                   ///< thermal emissivity, 0..1
  double temperature_k = 293.15;             ///< surface temperature, kelvin
  double specular = 0.0;                     ///< Blinn-Phong specular reflectance, 0..1 (EO)
  double shininess = 32.0;                   ///< Blinn-Phong exponent, >= 1 (EO)
  PatternSpec pattern;                       ///< texture in the body frame (EO)
  double friction = 0.5;                     ///< Coulomb friction coefficient (>= 0)
  double restitution = 0.0;                  ///< coefficient of restitution, 0..1
};

/// Geometric primitive or mesh of a single-body entity. Unused fields keep their defaults.
struct ShapeSpec {
  enum class Kind { kBox, kSphere, kCylinder, kAnnulus, kPlane, kMesh };
  Kind kind = Kind::kBox;
  Eigen::Vector3d size_m{1.0, 1.0, 1.0};      ///< box edge lengths, metres
  double radius_m = 0.5;                      ///< sphere / cylinder radius, metres
  double length_m = 1.0;                      ///< cylinder length along the body z axis, metres
  double inner_radius_m = 0.25;               ///< annulus hole radius, metres
  double outer_radius_m = 0.5;                ///< annulus outer radius, metres
  double thickness_m = 0.05;                  ///< annulus thickness along z, metres
  std::string mesh_file;                      ///< mesh path, absolute after loading
  Eigen::Vector3d mesh_scale{1.0, 1.0, 1.0};  ///< per-axis scale applied to the mesh
  std::shared_ptr<const TriangleMesh> mesh;   ///< loaded mesh (kMesh only)
};

/// Name of a shape kind as written in YAML ("box", "sphere", ...).
const char* shape_kind_name(ShapeSpec::Kind kind);

/// One timed pose of a scripted trajectory.
struct WaypointSpec {
  double t_s = 0.0;                                   ///< time, seconds
  Eigen::Vector3d xyz_m = Eigen::Vector3d::Zero();    ///< position in the world, metres
  Eigen::Vector3d rpy_deg = Eigen::Vector3d::Zero();  ///< orientation, degrees
};

/// A sinusoidal offset added on one axis: amplitude * sin(2 pi f t + phase).
struct SinusoidSpec {
  enum class Axis { kX, kY, kZ, kRoll, kPitch, kYaw };
  Axis axis = Axis::kX;
  double amplitude =
      0.0;  ///< metres for x/y/z, degrees for roll/pitch/yaw (YAML: amplitude_m / amplitude_deg)
  double frequency_hz = 0.0;  ///< Hz (>= 0)
  double phase_deg = 0.0;     ///< degrees
};

/// Name of a sinusoid axis as written in YAML ("x", ..., "yaw").
const char* sinusoid_axis_name(SinusoidSpec::Axis axis);

/// Scripted kinematic trajectory: waypoints (or the entity pose when there are none) plus
/// per-axis sinusoids. Before the first and after the last waypoint the pose holds.
struct MotionSpec {
  enum class Interpolation { kLinear, kCubic };
  Interpolation interpolation = Interpolation::kLinear;
  std::vector<WaypointSpec> waypoints;  ///< strictly increasing t_s
  std::vector<SinusoidSpec> sinusoids;
  /// false: x/y/z sinusoids move along world axes; true (models only): along the axes of the
  /// first waypoint's orientation (the entity's initial pose), e.g. across a drogue's axis.
  bool sinusoids_in_body_frame = false;
};

/// One thing in the world: a shape-based rigid body or a built-in model.
struct EntitySpec {
  std::string name;                  ///< unique among entities
  std::optional<ShapeSpec> shape;    ///< set for shape entities
  std::string model;                 ///< built-in model type, set for model entities
  ParamSet params;                   ///< the model's typed parameters, every default resolved
  PoseSpec pose;                     ///< initial pose
  double mass_kg = 0.0;              ///< 0 = static
  std::string material = "default";  ///< key into Scenario::materials
  Eigen::Vector3d linear_velocity_mps = Eigen::Vector3d::Zero();     ///< initial, world frame
  Eigen::Vector3d angular_velocity_radps = Eigen::Vector3d::Zero();  ///< initial, world frame
  std::optional<MotionSpec> motion;  ///< set for scripted (kinematic) entities
  /// Model entities whose type declares ModelType::parts: the PART names of its bodies
  /// ("ENTITY/PART"), from the resolved params; empty otherwise (shape entities, unknown parts).
  std::vector<std::string> parts;
};

/// A sensor entry: common keys here; the type's own keys, resolved, in `params`.
struct SensorSpec {
  std::string name;  ///< unique among sensors
  std::string type;  ///< registered sensor type
  ParamSet params;   ///< every key except name/type: the type's typed parameters, resolved
  std::vector<std::string> outputs;  ///< output kinds the sensor publishes (ComponentType::outputs)
};

/// A perception + control pipeline entry (filled by later issues).
struct PipelineSpec {
  std::string name;  ///< unique among pipelines
  std::string type;  ///< registered pipeline type
  ParamSet params;   ///< every key except name/type: the type's typed parameters, resolved
};

/// What a run writes besides the summary.
struct RecordSpec {
  double truth_rate_hz = 50.0;   ///< truth.csv row rate, Hz; must divide 1/dt_s
  bool overlay = false;          ///< pipelines draw an overlay PNG for each recorded sensor frame
  double trail_window_s = 10.0;  ///< hose pipelines average the drogue trail over this long, s
};

/// A complete scenario.
struct Scenario {
  std::string name;
  std::string description;
  std::uint64_t seed = 1;    ///< root seed of every random stream
  double duration_s = 10.0;  ///< simulated time, seconds
  PhysicsSpec physics;
  WorldSpec world;
  EnvironmentSpec environment;
  std::map<std::string, MaterialSpec> materials;  ///< always holds "default"
  std::vector<EntitySpec> entities;
  std::vector<SensorSpec> sensors;
  std::vector<PipelineSpec> pipelines;
  RecordSpec record;

  /// Number of physics steps of the whole run.
  std::int64_t step_count() const;
  /// Physics steps between two truth rows.
  std::int64_t truth_stride_steps() const;
  /// The entity with this name, or nullptr.
  const EntitySpec* find_entity(const std::string& entity_name) const;
};

}  // namespace vtr
