vtr_library(vtr_models builtin_models.cc conference_room.cc)
target_link_libraries(vtr_models PUBLIC vtr_engine)
