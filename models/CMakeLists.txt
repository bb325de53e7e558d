vtr_library(vtr_models builtin_models.cc c12_receiver.cc checkerboard.cc conference_room.cc
  drogue_coupling_latch.cc ground_robot.cc hose_aero.cc hose_drogue.cc hose_static_trail.cc
  ma3_drogue.cc mock_drogue.cc
  multicopter.cc pseudo_receiver.cc plane_movement.cc receiver_aircraft.cc refuelling_boom.cc
  refuelling_boom_params.cc robot_arm.cc scripted_part.cc
  tanker.cc
  b737_refuel_panel.cc refuelling_adaptor.cc)
target_link_libraries(vtr_models PUBLIC vtr_engine vtr_interfaces vtr_controllers)
