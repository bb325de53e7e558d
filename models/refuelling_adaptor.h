// `model: refuelling_adaptor` — the MS24484-5-class 2.5 in pressure refuelling adaptor that seed
// 001's robot mates its nozzle with, as one static body of its own (so camera datasets label it
// as one object): face ring, bore, recessed poppet, body, three bayonet lugs and flange, authored
// in frame A by scripts/make_b737_refuel_scene_gltf.py (models/assets/ms24484_adaptor.gltf) to the
// nominal figures of interfaces/refuelling_adaptor.h.
#pragma once

#include <Eigen/Geometry>
#include <string>

#include "engine/extensions.h"

namespace vtr {

/// Resolved parameters.
struct RefuellingAdaptorParams {
  /// Scenario material of the body; the glTF's base colours (aluminium 0.91, poppet 0.22, flange
  /// 0.45) multiply its albedo, so give it color_rgb [1, 1, 1] for the authored colours.
  std::string material = "default";
  /// "" (default): the entity pose is frame A in the world. Else the name of a b737_refuel_panel
  /// entity defined above: the adaptor sits in its panel recess (b737_adaptor_seat_in_panel) and
  /// the entity pose is frame A relative to that seat (identity: seated, lug 0 forward; a yaw
  /// turns the lugs about the face normal).
  std::string panel_entity;
};

/// Every key of the model's `params:` with unit, default, bounds and doc (engine/params.h).
void visit_params(ParamVisitor& v, RefuellingAdaptorParams& p);

/// The adaptor frame A in the world from the pose X_WB of the adaptor's body (ENTITY): the mesh
/// is authored in frame A, so the two coincide (metres; returns X_WB). The pipeline's truth for
/// the adaptor face pose.
Eigen::Isometry3d refuelling_adaptor_X_WA(const Eigen::Isometry3d& X_WB);

/// Where entity `adaptor` (a refuelling_adaptor of `scenario`) places frame A in the world at
/// the start, metres: its pose, composed with its panel's seat when panel_entity is set. Throws
/// std::invalid_argument when panel_entity names no b737_refuel_panel of `scenario`.
Eigen::Isometry3d refuelling_adaptor_initial_X_WA(const EntitySpec& adaptor,
                                                  const Scenario& scenario);

/// The registry entry. One static body named ENTITY/body (triangle-mesh collision), frame A.
ModelType refuelling_adaptor_model_type();

}  // namespace vtr
