# vtr_sensors: simulated sensors (mounting, rendering, noise, recording) built on the engine.
find_package(PNG REQUIRED)
find_package(OpenCV REQUIRED COMPONENTS core imgproc calib3d)
vtr_library(vtr_sensors
  builtin_sensors.cc
  navigation_error.cc
  camera_distortion.cc
  camera_params.cc
  camera_radiometry.cc
  camera_sensor.cc
  flash_lidar_model.cc
  flash_lidar_params.cc
  peregrine_bridge_params.cc
  peregrine_camera.cc
  flash_lidar_sensor.cc
  frame_rate.cc
  lidar_frame_io.cc
  planck_band.cc
  png_encoder.cc
  sensor_mount.cc
  rgbd_params.cc
  rgbd_depth_model.cc
  rgbd_sensor.cc)
target_link_libraries(vtr_sensors PUBLIC vtr_interfaces vtr_engine Eigen3::Eigen PRIVATE PNG::PNG)
# OpenCV's lens model (camera_distortion.cc) and the calibration export (camera_sensor.cc); not
# part of the public headers.
target_link_libraries(vtr_sensors PRIVATE opencv_core opencv_imgproc opencv_calib3d)
