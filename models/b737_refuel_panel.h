// `model: b737_refuel_panel` — the part of a parked 737-class airliner that seed 001's ground
// refuelling robot works under: the lower fuselage, the wing root and one wing's lower surface out
// past the single-point pressure refuelling station, whose opening (access door open) holds the
// refuelling adaptor. Meshes authored in models/assets/ by scripts/make_b737_refuel_scene_gltf.py;
// nominal 737-class figures (the seed gives none), not Boeing data.
#pragma once

#include <Eigen/Geometry>
#include <string>

#include "engine/extensions.h"

namespace vtr {

/// The authored geometry, aircraft frame F (x forward, y left, z up; origin on the fuselage axis
/// at the refuelling station's fore-aft station), for the right wing; `side: left` mirrors y.
namespace b737_refuel_panel {
constexpr double kFuselageRadius_m = 1.88;  ///< fuselage radius, m (3.76 m diameter)
constexpr double kDihedral_deg = 6.0;       ///< wing dihedral, degrees
constexpr double kStationSpan_m = 6.5;      ///< |y| of the opening's centre, m (outboard of engine)
/// z of the lower skin at |y| = kStationSpan_m, m: -1.35 m at |y| = 1 m rising at tan 6 deg.
constexpr double kStationLowerZ_m = -0.7719267060387796;
constexpr double kStationChord_m = 4.1125;  ///< wing chord at the station, m
constexpr double kOpeningLength_m = 0.35;   ///< opening along x (fore-aft), m
constexpr double kOpeningWidth_m = 0.30;    ///< opening spanwise, along the skin, m
constexpr double kRecessDepth_m = 0.08;     ///< recess depth into the wing, normal to the skin, m
/// The open access door: a plate this thick, hinged on the opening's forward edge (on the skin)
/// and swung kDoorOpen_deg down from closed, so its inner face reaches a little aft of that edge.
constexpr double kDoorThickness_m = 0.012;
constexpr double kDoorOpen_deg = 110.0;  ///< door opening angle from closed, degrees
/// The adaptor's mating face below the recess ceiling, m (its flange bottom: kFlangeBottomZ_m of
/// interfaces/refuelling_adaptor.h), so the face is kRecessDepth_m - this inside the opening.
constexpr double kAdaptorFaceAboveCeiling_m = 0.066;
}  // namespace b737_refuel_panel

/// Resolved parameters. The entity pose places frame F (put its z at the fuselage axis height
/// above the floor, e.g. 2.85 m: belly 0.97 m, refuelling station skin 2.08 m above the floor).
struct B737RefuelPanelParams {
  std::string side = "right";                 ///< wing modelled: right (the 737's station) | left
  std::string airframe_material = "default";  ///< fuselage and wing paint
  std::string recess_material = "default";    ///< the recess interior (dark)
  std::string door_material = "default";      ///< the open access door
};

/// Every key of the model's `params:` with unit, default, bounds and doc (engine/params.h).
void visit_params(ParamVisitor& v, B737RefuelPanelParams& p);

/// Where a seated adaptor's frame A lies in frame F for the given `side` ("right" | "left"):
/// origin at the mating face centre, kRecessDepth_m - kAdaptorFaceAboveCeiling_m (0.014 m) above
/// the opening's centre along the skin's inward normal; +z the skin's outward normal (down, tilted
/// outboard by the dihedral); +x forward (frame F +x); y = z x x. Metres.
Eigen::Isometry3d b737_adaptor_seat_in_panel(const std::string& side);

/// The registry entry. Parts, all static (triangle-mesh collision): ENTITY/airframe (fuselage
/// and wing), ENTITY/recess (the recess walls and ceiling) and ENTITY/door (the open door).
ModelType b737_refuel_panel_model_type();

}  // namespace vtr
