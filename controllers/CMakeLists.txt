# Flight code: Eigen and vtr_interfaces only (checked by vtr_check_flight_code_dependencies).
vtr_library(vtr_controllers boom_pointing.cc ground_test_guidance.cc motion_profile.cc
  multicopter_cascade.cc multicopter_mixer.cc pid.cc potential_field.cc probe_drogue_guidance.cc
  ur10_kinematics.cc visual_servo.cc)
target_link_libraries(vtr_controllers PUBLIC vtr_interfaces Eigen3::Eigen)
