vtr_library(vtr_models builtin_models.cc conference_room.cc ground_robot.cc ma3_drogue.cc
  mock_drogue.cc plane_movement.cc scripted_part.cc)
target_link_libraries(vtr_models PUBLIC vtr_engine vtr_frames vtr_controllers)
target_compile_definitions(vtr_models PRIVATE VTR_MODEL_ASSET_DIR="${CMAKE_CURRENT_SOURCE_DIR}/assets")
