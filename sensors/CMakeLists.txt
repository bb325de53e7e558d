# vtr_sensors: simulated sensors (mounting, rendering, noise, recording) built on the engine.
find_package(PNG REQUIRED)
vtr_library(vtr_sensors
  builtin_sensors.cc
  flash_lidar_model.cc
  flash_lidar_params.cc
  flash_lidar_sensor.cc
  lidar_frame_io.cc
  png_encoder.cc
  sensor_mount.cc)
target_link_libraries(vtr_sensors PUBLIC vtr_interfaces vtr_engine Eigen3::Eigen PRIVATE PNG::PNG)
