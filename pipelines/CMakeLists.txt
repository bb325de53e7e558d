# Simulation glue that runs the flight code in the loop: frames in, commands out, judged.
vtr_library(vtr_pipelines builtin_pipelines.cc catch_criteria.cc dataset_capture.cc ground_test_pipeline.cc drogue_overlay.cc
  estimate_log.cc hose_trail_monitor.cc pipeline_config.cc probe_drogue_approach.cc
  camera_dataset_sample.cc lidar_dataset_sample.cc pixels_on_target.cc pose_error.cc
  stereo_pose_pipeline.cc marker_overlay.cc multicopter_boom_pipeline.cc
  boom_lidar_registration.cc entity_surface.cc
  adaptor_pose_metrics.cc ground_refuel_adaptor_pipeline.cc
  multicopter_link.cc onboard_link.cc)
target_link_libraries(vtr_pipelines PUBLIC vtr_engine vtr_dataset vtr_plot vtr_models vtr_sensors vtr_perception
                                           vtr_controllers vtr_onboard)
