#include "sensors/builtin_sensors.h"

#include "sensors/flash_lidar_sensor.h"

namespace vtr {

void register_builtin_sensors(Extensions& extensions) {
  register_flash_lidar(extensions);
}

}  // namespace vtr
