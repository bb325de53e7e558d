# Flight code: Eigen and vtr_interfaces only (checked by vtr_check_flight_code_dependencies).
vtr_library(vtr_controllers ground_test_guidance.cc motion_profile.cc pid.cc probe_drogue_guidance.cc)
target_link_libraries(vtr_controllers PUBLIC vtr_interfaces Eigen3::Eigen)
