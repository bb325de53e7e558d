vtr_library(vtr_models builtin_models.cc conference_room.cc ground_robot.cc mock_drogue.cc)
target_link_libraries(vtr_models PUBLIC vtr_engine vtr_frames vtr_controllers)
