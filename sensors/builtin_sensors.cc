#include "sensors/builtin_sensors.h"

#include "sensors/camera_sensor.h"
#include "sensors/flash_lidar_sensor.h"
#include "sensors/rgbd_sensor.h"

namespace vtr {

void register_builtin_sensors(Extensions& extensions) {
  register_flash_lidar(extensions);
  register_camera(extensions);
  register_rgbd(extensions);
}

}  // namespace vtr
