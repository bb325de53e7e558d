find_package(benchmark REQUIRED)

add_executable(physics_step_bench physics_step_bench.cc)
target_link_libraries(physics_step_bench PRIVATE vtr_engine vtr_models benchmark::benchmark)
target_include_directories(physics_step_bench PRIVATE ${PROJECT_SOURCE_DIR})

add_executable(flash_lidar_bench flash_lidar_bench.cc)
target_link_libraries(flash_lidar_bench PRIVATE vtr_sensors benchmark::benchmark)
target_include_directories(flash_lidar_bench PRIVATE ${PROJECT_SOURCE_DIR})
