# Flight code: Eigen and vtr_interfaces only (checked by vtr_check_flight_code_dependencies).
vtr_library(vtr_perception circle_fit.cc drogue_centre.cc lidar_point_cloud.cc
  pixel_projection.cc)
target_link_libraries(vtr_perception PUBLIC vtr_interfaces Eigen3::Eigen)
