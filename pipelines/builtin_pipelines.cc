#include "pipelines/builtin_pipelines.h"

#include "pipelines/boom_lidar_registration.h"
#include "pipelines/ground_refuel_adaptor_pipeline.h"
#include "pipelines/ground_test_pipeline.h"
#include "pipelines/hose_trail_monitor.h"
#include "pipelines/multicopter_boom_pipeline.h"
#include "pipelines/probe_drogue_approach.h"
#include "pipelines/stereo_pose_pipeline.h"

namespace vtr {

void register_builtin_pipelines(Extensions& extensions) {
  register_boom_lidar_registration(extensions);
  register_drogue_ground_test(extensions);
  register_ground_refuel_adaptor(extensions);
  register_hose_trail(extensions);
  register_multicopter_boom(extensions);
  register_probe_drogue_approach(extensions);
  register_stereo_pose(extensions);
}

}  // namespace vtr
