# Simulation glue that runs the flight code in the loop: frames in, commands out, judged.
vtr_library(vtr_pipelines catch_criteria.cc dataset_capture.cc drogue_ground_test.cc drogue_overlay.cc
  lidar_dataset_sample.cc)
target_link_libraries(vtr_pipelines PUBLIC vtr_engine vtr_dataset vtr_models vtr_sensors vtr_perception
                                           vtr_controllers)
