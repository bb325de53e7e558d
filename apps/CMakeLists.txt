# The subcommands as one library, so that the program and the tests that call a command directly
# (describe, calibration-images) compile each source once.
add_library(vtr_app_commands STATIC cli_commands.cc progress_bar.cc scenario_source.cc
            sweep_commands.cc sweep_slurm_command.cc report_command.cc dataset_command.cc
            describe_command.cc calibration_images_command.cc)
target_link_libraries(vtr_app_commands PUBLIC vtr_engine vtr_models vtr_sensors vtr_pipelines
                      vtr_sweep vtr_report vtr_dataset CLI11::CLI11)
target_include_directories(vtr_app_commands PUBLIC ${PROJECT_SOURCE_DIR})
# calibration-images: cv::projectPoints and the FileStorage of board.yaml.
find_package(OpenCV REQUIRED COMPONENTS core calib3d)
target_link_libraries(vtr_app_commands PUBLIC opencv_core opencv_calib3d)

add_executable(vtr vtr_main.cc)
target_link_libraries(vtr PRIVATE vtr_app_commands)

# vtr-onboard: flight code only (checked by vtr_check_flight_code_dependencies in the root
# CMakeLists.txt): the onboard host, perception, controllers, interfaces and CLI11.
add_executable(vtr-onboard onboard/vtr_onboard_main.cc)
target_link_libraries(vtr-onboard PRIVATE vtr_onboard CLI11::CLI11)
