vtr_library(vtr_models builtin_models.cc conference_room.cc mock_drogue.cc)
target_link_libraries(vtr_models PUBLIC vtr_engine)
