vtr_library(vtr_dataset dataset_card.cc dataset_writer.cc native_dataset_writer.cc)
target_link_libraries(vtr_dataset PUBLIC vtr_engine vtr_sweep)
