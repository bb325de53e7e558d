# vtr_frames: header-only frame/command structs; the only sensors/ piece flight code may use.
add_library(vtr_frames INTERFACE)
target_include_directories(vtr_frames INTERFACE ${PROJECT_SOURCE_DIR})

# vtr_sensors: simulated sensors (mounting, rendering, noise, recording) built on the engine.
find_library(STB_LIBRARY stb REQUIRED)
vtr_library(vtr_sensors
  builtin_sensors.cc
  flash_lidar_model.cc
  flash_lidar_params.cc
  flash_lidar_sensor.cc
  lidar_frame_io.cc
  peregrine_codec.cc
  pixels_on_target.cc
  sensor_mount.cc)
target_link_libraries(vtr_sensors PUBLIC vtr_frames vtr_engine vtr_perception Eigen3::Eigen PRIVATE vtr_plot ${STB_LIBRARY})
