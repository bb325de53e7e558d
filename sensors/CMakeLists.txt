# vtr_frames: header-only frame/command structs; the only sensors/ piece flight code may use.
add_library(vtr_frames INTERFACE)
target_include_directories(vtr_frames INTERFACE ${PROJECT_SOURCE_DIR})

# vtr_sensors: simulated sensors (mounting, rendering, noise) built on the engine.
vtr_library(vtr_sensors sensor_mount.cc)
target_link_libraries(vtr_sensors PUBLIC vtr_frames Eigen3::Eigen)
