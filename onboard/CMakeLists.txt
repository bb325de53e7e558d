# vtr_onboard: the flight loops (frame -> estimator -> guidance -> command) that both the in-process
# pipelines and the separate vtr-onboard process run, and the onboard host's configuration and
# link handling. Flight code: Eigen, OpenCV, Open3D, nlohmann-json and vtr_interfaces only
# (checked by vtr_check_flight_code_dependencies).
vtr_library(vtr_onboard ground_test_flight.cc probe_drogue_flight.cc onboard_config.cc onboard_host.cc vehicle_transport.cc)
target_link_libraries(vtr_onboard PUBLIC vtr_perception vtr_controllers vtr_interfaces
                                   PRIVATE nlohmann_json::nlohmann_json)
