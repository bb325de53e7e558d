#include "models/builtin_models.h"

#include "models/b737_refuel_panel.h"
#include "models/c12_receiver.h"
#include "models/checkerboard.h"
#include "models/conference_room.h"
#include "models/ground_robot.h"
#include "models/hose_drogue.h"
#include "models/ma3_drogue.h"
#include "models/mock_drogue.h"
#include "models/multicopter.h"
#include "models/pseudo_receiver.h"
#include "models/receiver_aircraft.h"
#include "models/refuelling_adaptor.h"
#include "models/refuelling_boom.h"
#include "models/robot_arm.h"
#include "models/tanker.h"

namespace vtr {

void register_builtin_models(Extensions& extensions) {
  extensions.models.add(c12_receiver_model_type());
  extensions.models.add(checkerboard_model_type());
  extensions.models.add(conference_room_model_type());
  extensions.models.add(ground_robot_model_type());
  extensions.models.add(hose_drogue_model_type());
  extensions.models.add(ma3_drogue_model_type());
  extensions.models.add(mock_drogue_model_type());
  extensions.models.add(multicopter_model_type());
  extensions.models.add(pseudo_receiver_model_type());
  extensions.models.add(receiver_aircraft_model_type());
  extensions.models.add(refuelling_boom_model_type());
  extensions.models.add(tanker_model_type());
  extensions.models.add(robot_arm_model_type());
  extensions.models.add(b737_refuel_panel_model_type());
  extensions.models.add(refuelling_adaptor_model_type());
}

}  // namespace vtr
