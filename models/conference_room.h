// `model: conference_room` — the indoor range of seed 000 Sec. 3 (90 x 44 ft room).
#pragma once

#include <string>

#include "engine/extensions.h"

namespace vtr {

/// Resolved parameters of a conference room. The entity pose places the centre of the floor.
struct ConferenceRoomParams {
  double length_m = 27.432;                ///< along body x, metres (90 ft, seed 000 Sec. 3)
  double width_m = 13.4112;                ///< along body y, metres (44 ft)
  double height_m = 3.0;                   ///< floor to ceiling, metres
  double wall_thickness_m = 0.2;           ///< metres
  bool ceiling = false;                    ///< add a ceiling slab
  std::string floor_material = "default";  ///< material of the floor (e.g. carpet)
  std::string wall_material = "default";   ///< material of walls and ceiling
};

/// Every key of the model's `params:` with unit, default, bounds and doc (engine/params.h).
void visit_params(ParamVisitor& v, ConferenceRoomParams& p);

/// The registry entry: validation, defaults and building. Parts: ENTITY/floor (a plane),
/// ENTITY/wall_front, wall_back, wall_left, wall_right (boxes), and ENTITY/ceiling if enabled.
ModelType conference_room_model_type();

}  // namespace vtr
