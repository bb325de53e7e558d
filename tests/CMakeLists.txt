find_package(GTest REQUIRED)
include(GoogleTest)

add_library(vtr_test_support STATIC test_support.cc sensors/laser_range_finder.cc)
target_include_directories(vtr_test_support PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(vtr_test_support PUBLIC vtr_engine vtr_models vtr_sensors vtr_pipelines GTest::gtest)
target_compile_definitions(vtr_test_support PUBLIC
  VTR_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data"
  VTR_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  VTR_BINARY="$<TARGET_FILE:vtr>"
  VTR_ONBOARD_BINARY="$<TARGET_FILE:vtr-onboard>")

# One precompiled header for every test program (tests/test_pch.h): GoogleTest, Eigen, json and
# the standard library are parsed once instead of once per test file. The owner target carries
# only the flags every test shares (GoogleTest's GTEST_HAS_PTHREAD), so the header is valid for
# all of them; -Winvalid-pch with -Werror turns a mismatch into an error instead of a silent
# slow path. VTR_TEST_PCH=OFF builds without it.
option(VTR_TEST_PCH "Precompile tests/test_pch.h for the test programs" ON)
# Flags of the test programs' own code (and of their PCH: GCC takes the optimisation level from
# the PCH), not of the libraries they test, png_pixels or the fuzz replays; CPU-s measured on
# the heaviest unity batches. Release: -O1 instead of -O2, 10-20 % less compile time, the unit
# program's run time unchanged (the work is in the -O2 libraries; no -ffast-math, no FMA on
# x86-64, so no reassociation or contraction at either level); vtr itself links no test code,
# the goldens are its outputs. Sanitizers: the libFuzzer coverage
# instrumentation (VTR_BUILD_FUZZ) serves only the fuzz targets, which link no test program code
# (6 %), and UBSan on the test code itself costs 31 % more (VTR_TEST_UBSAN=ON keeps it): the
# libraries keep both sanitizers, ASan stays on everywhere. Inline and template code that a test
# file and a library both instantiate is linked once, possibly the test program's copy. -O0
# halves the sanitizer compile time too but makes the unit suites 2.5 times slower (Eigen code
# linked from the test files' copies), so the sanitizer build keeps -O1.
option(VTR_TEST_UBSAN "UBSan on the test programs' own code too (VTR_SANITIZE)" OFF)
set(vtr_test_program_options "")
if(VTR_SANITIZE)
  if(VTR_BUILD_FUZZ)
    list(APPEND vtr_test_program_options -fno-sanitize=fuzzer-no-link)
  endif()
  if(NOT VTR_TEST_UBSAN)
    list(APPEND vtr_test_program_options -fno-sanitize=undefined)
  endif()
elseif(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  list(APPEND vtr_test_program_options $<$<CONFIG:RelWithDebInfo,Release>:-O1>)
endif()
if(VTR_TEST_PCH)
  add_library(vtr_test_pch OBJECT test_pch.cc)
  target_include_directories(vtr_test_pch PRIVATE ${PROJECT_SOURCE_DIR})
  target_link_libraries(vtr_test_pch PRIVATE GTest::gtest Eigen3::Eigen nlohmann_json::nlohmann_json)
  target_precompile_headers(vtr_test_pch PRIVATE test_pch.h)
  target_compile_options(vtr_test_pch PRIVATE ${vtr_test_program_options})
endif()

# Label release-only: tests that the asan run leaves out (scripts/bootstrap.sh, CMakePresets.json:
# ctest -LE release-only when VTR_PRESET=asan); the release run has them. Each checks process-level
# or determinism behaviour (byte-identical reruns, signals, a SLURM script) of code that other
# tests, named here, still run under the sanitizers. A test that is the only sanitizer run of some
# code stays out of these lists. vtr_release_only_PROGRAM: GoogleTest names in program PROGRAM.
set(vtr_release_only_determinism_test
    # GroundTest.Fov30CentreErrorsAreSmall, Cli.RunPrintsTheRunDirectoryAndWritesIt
    Determinism.DefaultScenarioTwice
    # NoSourceTree.* runs airborne_probe_drogue_{light,moderate}; Airborne.*, AirMass.*, Dryden*
    Determinism.AirborneModerateTurbulenceTwice)
set(vtr_release_only_stereo_pose_pipeline_test
    # StereoPose.SameSeedSameEstimates runs the same pipeline on the IR pair for 0.4 s (the full
    # 2.2 s approach took 50-76 s under ASan); golden_outputs holds the EO scenario's outputs
    StereoPose.EoPairWithinFiveMetres
    StereoPose.IrPairWithinFiveMetres)
set(vtr_release_only_multicopter_boom_pipeline_test
    # MulticopterBoom.SameSeedSameEstimates: the same pipeline, scenario, navigation errors and
    # link for 1 s, twice (the 12 s closed loops took 40-62 s under ASan)
    MulticopterBoom.IdealNavigationHoldsTheContactPositionAndTheBoomMakesContact
    MulticopterBoom.RealisticNavigationAndLinkHoldFormationWithinDecimetres)
set(vtr_release_only_boom_lidar_registration_test
    # BoomLidar.SameSeedSameOutputsAndTheReportDrawsTheFigures: the same pipeline, scenario and
    # report for 3 s (the full approaches take minutes under ASan)
    BoomLidar.MeasuredPeregrineReproducesSeed002AndAnIdealCameraDoesBetterAtEveryRange
    BoomLidar.GroundCartsNoiseAndLutBiasCostDecimetres
    BoomLidar.FgrRegistersNoFrameEvenWithTheBoxOnTheReceiver)
set(vtr_release_only_marker_matching_test
    # MarkerMatching.FirstFrameWithMissingMarkerAndClutter: the same first-frame search, harder
    MarkerMatching.FirstFrameFromLayoutAlone)
set(vtr_release_only_sweep_test
    # Resuming and --jobs 2: Sweep.SigtermStops..., Sweep.WritesOneRow...IsIndependentOfJobs
    Sweep.ResumeAfterSigkillLosesNothingRepeatsNothingAndCountsNoPartialRun
    # --shard and collect: Sweep.ShardsCollectedGiveTheUnshardedResult
    Sweep.SlurmArrayScriptRunsItsShardIntoTheSharedDirectory)
set(vtr_release_only_ground_test_test
    # GroundTest.Fov30CentreErrorsAreSmall: the same scenario and pipeline, one seed
    GroundTest.Fov30CapturesForSeveralSeeds
    # GroundTest.Ma3DrogueMeshIsCapturedToo runs the MA-3 scene, CircleFit.* every fit method
    GroundTest.Fig8InTheRenderedGroundTestMa3CouplingUpsetsLmAndKarimakiNotTaubin
    # GroundTest.Fov9HardSeedsCaptureWithTheCloseRangeEdgeFit: the same pipeline, the fit on
    GroundTest.Fov9WithoutTheEdgeFitMissesSeed19
    # GroundTest.Fov9SeesOnlyTheTapeLosesPartOfTheRingAndStillCaptures (its ring clipped at close
    # range) and DrogueCentre's clipped-ring cases run the edge fit under the sanitizers
    GroundTest.Fov9HardSeedsCaptureWithTheCloseRangeEdgeFit
    # GroundTest.Fov30CentreErrorsAreSmall: the same scenario, seed and run
    GroundTest.Fov30CentreErrorIsLateralPixelsPlusTheTwoRingRangeOffset
    GroundTest.Fov30RingsInOnePlaneLeaveOnlyTheFaceAndSlantOffsets
    # GroundTest.Fov30CentreErrorsAreSmall: the same pipeline; Fov45 skips its early frames
    GroundTest.Fov45CapturesForSeveralSeeds)
set(vtr_release_only_sil_bridge_test
    # SilBridge.TenPercentPacketLossCompletesWithTheFramesCounted and the killed/free-running
    # cases run the same two processes, bridge and link under the sanitizers
    SilBridge.LockstepIsTheInProcessRunOfTheSameFrames
    # ProbeDrogueFlight.* and VehicleLink.* cover the airborne messages under the sanitizers
    SilBridge.AirborneLockstepIsTheInProcessRunOfTheSameFrames)
set(vtr_release_only_dryden_turbulence_test
    # DrydenGust.SameSeedSameGustsOtherSeedOtherGusts and the airborne tests step the same filter
    # under the sanitizers; these are its 20480 s statistical runs (66 s under ASan)
    TwoAltitudesTwoSeverities/DrydenLongRun.SigmaWithinFivePercentAndPsdFollowsTheFilters/0
    TwoAltitudesTwoSeverities/DrydenLongRun.SigmaWithinFivePercentAndPsdFollowsTheFilters/1
    TwoAltitudesTwoSeverities/DrydenLongRun.SigmaWithinFivePercentAndPsdFollowsTheFilters/2
    TwoAltitudesTwoSeverities/DrydenLongRun.SigmaWithinFivePercentAndPsdFollowsTheFilters/3)
set(vtr_release_only_ground_refuel_adaptor_pipeline_test
    # GroundRefuelAdaptor.OracleBoxAtOneMetre... and SameSeedSameEstimates: the same pipeline,
    # detector and sensor under the sanitizers (six fixed views: 45 s under ASan); the servo's
    # phases and the blind insertion under the sanitizers: VisualServo.* (controllers)
    GroundRefuelAdaptor.ClassicalDetectorFaceOnFromTwentyCentimetresToTwoMetres
    GroundRefuelAdaptor.ServoMatesFromFortyCentimetres
    # AdaptorFacePlane.* and AdaptorNormalFilter.* run the depth plane and its filter under the
    # sanitizers, SameSeedSameEstimates the pipeline with it (this one took 45 s under ASan)
    GroundRefuelAdaptor.ObliqueViewsTakeTheTiltFromTheDepthPlane)
set(vtr_release_only_cli_test
    Cli.SigintEndsTheRunAsInterruptedWithCompleteFiles)  # Cli.SighupEndsARunLikeSigterm
set(vtr_release_only_receiver_registration_test
    # ReceiverRegistration.BothIcpMethodsRecoverTheCastPose (the chain, ICP, the box) and
    # BoomLidar.SameSeedSameOutputsAndTheReportDrawsTheFigures (the box following the estimate,
    # 31 frames per method): the same code under the sanitizers (this one took 16 s under ASan)
    ReceiverRegistration.TheDynamicBoxFollowsWhereTheStaticBoxLosesTheReceiver)
set(vtr_release_only_marker_pose_tracker_test
    # MarkerPoseTracker.GateReturnsLastGoodPose: first frame, tracked frame, gated and passed
    # frames through the same gate (this one repeats them for a second threshold: 8 s under ASan)
    MarkerPoseTracker.GateThresholdIsTheParameter)
set(vtr_release_only_calibration_images_command_test
    # CalibrationImages.RecoversABarrelDistortedCamera: the same render-and-calibrate, k1 = -0.1
    # instead of 0; PosesCoverTheImageAndRepeatWithTheSeed renders the k1 = 0 camera (6 s)
    CalibrationImages.StereoCalibrateRecoversTheBaselineAndFocalLength)
set(vtr_release_only_slurm_cluster_test
    # A real one-node SLURM cluster (root, slurm-wlm and munge, 30 s): SweepSlurm.* (a fake
    # sbatch and squeue) and SlurmClient.* run the same `vtr sweep --slurm` code under the
    # sanitizers
    SlurmCluster.RunsAnArrayJob
    SlurmCluster.SweepEqualsTheLocalSweepAndAScancelledSweepResumes)

# vtr_test(NAME SOURCE LIBS... [LABELS l1;l2]) registers one test file. The files are not one program
# each: every file with the same labels joins one program, tests/vtr_tests_<labels> (for example
# vtr_tests_unit, vtr_tests_integration), built as a unity build of VTR_TEST_UNITY_BATCH files per
# translation unit. That halves the compile time of the test code (GoogleTest's, Eigen's and the
# project headers' instantiations are done once per batch instead of once per file) and replaces
# ~150 links by a handful. ctest runs each integration case in a process of its own and the other
# programs' cases one process per GoogleTest suite (tests/gtest_suites.cmake). A file
# in a batch must therefore keep its helpers in an anonymous namespace under names no other file
# of its program uses differently (a clash is a compile error). NAME names the file's release-only
# list (vtr_release_only_NAME) and nothing else. VTR_TEST_UNITY=OFF compiles each file alone.
option(VTR_TEST_UNITY "Compile the test files of each test program in unity batches" ON)
set(VTR_TEST_UNITY_BATCH 8 CACHE STRING "Test files per unity translation unit")
function(vtr_test name source)
  cmake_parse_arguments(arg "" "" "LIBS;LABELS" ${ARGN})
  set(label unit)
  if(arg_LABELS)
    set(label ${arg_LABELS})
  endif()
  string(REPLACE ";" "_" group "${label}")
  get_property(groups GLOBAL PROPERTY vtr_test_groups)
  if(NOT group IN_LIST groups)
    set_property(GLOBAL APPEND PROPERTY vtr_test_groups ${group})
    set_property(GLOBAL PROPERTY vtr_test_group_${group}_labels "${label}")
  endif()
  set_property(GLOBAL APPEND PROPERTY vtr_test_group_${group}_sources ${source})
  set_property(GLOBAL APPEND PROPERTY vtr_test_group_${group}_libs ${arg_LIBS})
  set_property(GLOBAL APPEND PROPERTY vtr_test_group_${group}_release_only
               ${vtr_release_only_${name}})
endfunction()

# The test programs, made once every vtr_test() of this directory has been read.
# GoogleTest prints "[  SKIPPED ]" for a GTEST_SKIP(): ctest then reports the case as skipped.
set(vtr_skipped_case "SKIP_REGULAR_EXPRESSION \"\\\\[  SKIPPED \\\\]\"")
function(vtr_finish_tests)
  get_property(groups GLOBAL PROPERTY vtr_test_groups)
  foreach(group ${groups})
    get_property(label GLOBAL PROPERTY vtr_test_group_${group}_labels)
    get_property(sources GLOBAL PROPERTY vtr_test_group_${group}_sources)
    get_property(libs GLOBAL PROPERTY vtr_test_group_${group}_libs)
    get_property(release_only GLOBAL PROPERTY vtr_test_group_${group}_release_only)
    list(REMOVE_DUPLICATES libs)
    set(program vtr_tests_${group})
    add_executable(${program} ${sources})
    target_link_libraries(${program} PRIVATE ${libs} GTest::gtest_main)
    target_include_directories(${program} PRIVATE ${PROJECT_SOURCE_DIR})
    target_compile_options(${program} PRIVATE ${vtr_test_program_options})
    # Several test files run the vtr binary (and the SIL tests vtr-onboard).
    add_dependencies(${program} vtr vtr-onboard)
    if(VTR_TEST_UNITY)
      set_target_properties(${program} PROPERTIES UNITY_BUILD ON
                                                  UNITY_BUILD_BATCH_SIZE ${VTR_TEST_UNITY_BATCH})
    endif()
    if(VTR_TEST_PCH)
      target_precompile_headers(${program} REUSE_FROM vtr_test_pch)
      # GCC 12 loses the system-header mark of precompiled libstdc++ code, and at -O2 its known
      # false -Warray-bounds/-Wstringop-overflow on std::string's operator+ (GCC bug 105651) then
      # reach the test files; the library code keeps both warnings.
      target_compile_options(${program} PRIVATE
        $<$<CXX_COMPILER_ID:GNU>:-Wno-array-bounds -Wno-stringop-overflow>)
    endif()
    # Labels are set after discovery by a file of ours: a list of labels (integration;render) does
    # not survive gtest_discover_tests' PROPERTIES. The release-only tests get that label too.
    # COST: on a clean build ctest starts the costliest tests first; an integration case (seconds)
    # costs 20, a unit suite its case count (tests/gtest_suites.cmake).
    set(labels_file ${CMAKE_CURRENT_BINARY_DIR}/${program}_labels.cmake)
    list(JOIN release_only ":" filter)
    if(NOT "integration" IN_LIST label)
      # Short cases: one ctest test per GoogleTest suite (tests/gtest_suites.cmake).
      set(suites_file ${CMAKE_CURRENT_BINARY_DIR}/${program}_suites.cmake)
      list(JOIN label ":" label_arg)
      add_custom_command(OUTPUT ${suites_file}
        COMMAND ${CMAKE_COMMAND} -D PROGRAM=$<TARGET_FILE:${program}> -D OUT=${suites_file}
                -D LABELS=${label_arg} -D "RELEASE_ONLY=${filter}"
                -D WORKDIR=${CMAKE_CURRENT_BINARY_DIR}
                -P ${CMAKE_CURRENT_SOURCE_DIR}/gtest_suites.cmake
        DEPENDS ${program} ${CMAKE_CURRENT_SOURCE_DIR}/gtest_suites.cmake
        COMMENT "Listing the GoogleTest suites of ${program}"
        VERBATIM)
      add_custom_target(${program}_suites ALL DEPENDS ${suites_file})
      file(WRITE ${labels_file}
           "if(EXISTS \"${suites_file}\")\n"
           "  include(\"${suites_file}\")\n"
           "else()\n"
           "  add_test(${program}_NOT_BUILT ${program}_NOT_BUILT)\n"
           "endif()\n")
    elseif(NOT release_only)
      # Integration cases run for seconds each: one ctest test per case, spread over the cores.
      # A case that GTEST_SKIP()s (no root, no SLURM) shows as "Skipped" with its reason, not as
      # passed (one case per ctest test, so no passing case is hidden by it).
      gtest_discover_tests(${program} TEST_LIST ${program}_tests DISCOVERY_TIMEOUT 60)
      file(WRITE ${labels_file}
           "if(${program}_tests)\n"
           "  set_tests_properties(\${${program}_tests} PROPERTIES LABELS \"${label}\" COST 20\n"
           "                       ${vtr_skipped_case})\n"
           "endif()\n")
    else()
      gtest_discover_tests(${program} TEST_FILTER "-${filter}" TEST_LIST ${program}_tests
                           DISCOVERY_TIMEOUT 60)
      gtest_discover_tests(${program} TEST_FILTER "${filter}" TEST_LIST ${program}_release_only
                           DISCOVERY_TIMEOUT 60)
      file(WRITE ${labels_file}
           "if(${program}_tests)\n"
           "  set_tests_properties(\${${program}_tests} PROPERTIES LABELS \"${label}\" COST 20\n"
           "                       ${vtr_skipped_case})\n"
           "endif()\n"
           "if(${program}_release_only)\n"
           "  set_tests_properties(\${${program}_release_only}\n"
           "                       PROPERTIES LABELS \"${label};release-only\" COST 20\n"
           "                       ${vtr_skipped_case})\n"
           "endif()\n")
    endif()
    set_property(DIRECTORY APPEND PROPERTY TEST_INCLUDE_FILES ${labels_file})
  endforeach()
endfunction()
cmake_language(DEFER CALL vtr_finish_tests)

vtr_test(world_physics_test engine/world_physics_test.cc LIBS vtr_test_support LABELS physics)
vtr_test(motion_test engine/motion_test.cc LIBS vtr_test_support LABELS physics)
vtr_test(mesh_loader_test engine/mesh_loader_test.cc LIBS vtr_test_support)
vtr_test(scenario_validation_test engine/scenario_validation_test.cc LIBS vtr_test_support)
vtr_test(overrides_test engine/overrides_test.cc LIBS vtr_test_support)
vtr_test(scenario_roundtrip_test engine/scenario_roundtrip_test.cc LIBS vtr_test_support)
vtr_test(random_stream_test engine/random_stream_test.cc LIBS vtr_test_support)
vtr_test(recorder_test engine/recorder_test.cc LIBS vtr_test_support)
vtr_test(conference_room_test models/conference_room_test.cc LIBS vtr_test_support)
vtr_test(sensor_mount_test sensors/sensor_mount_test.cc LIBS vtr_sensors)
vtr_test(lidar_point_cloud_test perception/lidar_point_cloud_test.cc LIBS vtr_perception)
vtr_test(pid_test controllers/pid_test.cc LIBS vtr_controllers)
vtr_test(motion_profile_test controllers/motion_profile_test.cc LIBS vtr_controllers)
vtr_test(ground_test_guidance_test controllers/ground_test_guidance_test.cc LIBS vtr_controllers)
vtr_test(catch_criteria_test pipelines/catch_criteria_test.cc LIBS vtr_pipelines)
vtr_test(ground_test_pipeline_test pipelines/ground_test_pipeline_test.cc LIBS vtr_test_support)
vtr_test(drogue_overlay_test pipelines/drogue_overlay_test.cc LIBS vtr_pipelines)
vtr_test(determinism_test integration/determinism_test.cc LIBS vtr_test_support LABELS integration)
vtr_test(cli_test integration/cli_test.cc LIBS vtr_test_support LABELS integration)
vtr_test(sil_bridge_test integration/sil_bridge_test.cc LIBS vtr_test_support LABELS integration)
# onboard/: the flight loops and vtr-onboard's host side
vtr_test(ground_test_flight_test onboard/ground_test_flight_test.cc LIBS vtr_onboard)
vtr_test(probe_drogue_flight_test onboard/probe_drogue_flight_test.cc LIBS vtr_onboard)
vtr_test(onboard_config_test onboard/onboard_config_test.cc LIBS vtr_onboard)
vtr_test(vehicle_transport_test onboard/vehicle_transport_test.cc LIBS vtr_onboard)
vtr_test(onboard_host_test onboard/onboard_host_test.cc LIBS vtr_onboard vtr_sensors vtr_test_support)
vtr_test(vtr_onboard_main_test apps/vtr_onboard_main_test.cc LIBS vtr_onboard vtr_test_support)
vtr_test(peregrine_bridge_params_test sensors/peregrine_bridge_params_test.cc LIBS vtr_test_support)
vtr_test(onboard_link_test pipelines/onboard_link_test.cc LIBS vtr_test_support)
vtr_test(no_source_tree_test integration/no_source_tree_test.cc LIBS vtr_test_support LABELS integration)
vtr_test(ground_test_test integration/ground_test_test.cc LIBS vtr_test_support LABELS integration)
vtr_test(bad_input_catalogue_test integration/bad_input_catalogue_test.cc LIBS vtr_test_support
         LABELS integration)
vtr_test(write_fault_test integration/write_fault_test.cc LIBS vtr_test_support LABELS integration)
vtr_test(readme_yaml_test integration/readme_yaml_test.cc LIBS vtr_test_support vtr_sweep LABELS docs)

# DESIGN.md dependency rule, checked on the sources too (the CMake link check runs at configure).
add_test(NAME flight_code_includes
         COMMAND ${CMAKE_COMMAND} -DROOT=${PROJECT_SOURCE_DIR} -P ${CMAKE_CURRENT_SOURCE_DIR}/check_flight_code_includes.cmake)
set_tests_properties(flight_code_includes PROPERTIES LABELS dependency-rule)
# The tools (engine/sweep, dataset, report, plot) sit above the core (the CMake link check runs at
# configure, vtr_check_core_links_no_tools).
add_test(NAME core_includes_no_tools
         COMMAND ${CMAKE_COMMAND} -DROOT=${PROJECT_SOURCE_DIR} -P ${CMAKE_CURRENT_SOURCE_DIR}/check_core_includes.cmake)
set_tests_properties(core_includes_no_tools PROPERTIES LABELS dependency-rule)

# Formatting follows the repository's .clang-format.
find_program(CLANG_FORMAT clang-format)
if(CLANG_FORMAT)
  add_test(NAME clang_format
           COMMAND ${CMAKE_COMMAND} -DROOT=${PROJECT_SOURCE_DIR} -DCLANG_FORMAT=${CLANG_FORMAT}
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/check_format.cmake)
  set_tests_properties(clang_format PROPERTIES LABELS format)
endif()

# Rendering tests: OSMesa runs on the CPU, so they stay in the default run.
vtr_test(gl_range_renderer_test engine/render/gl_range_renderer_test.cc LIBS vtr_engine LABELS render)
vtr_test(gl_shading_test engine/render/gl_shading_test.cc LIBS vtr_engine LABELS render)
vtr_test(frame_rate_test sensors/frame_rate_test.cc LIBS vtr_sensors)
vtr_test(pose_error_test pipelines/pose_error_test.cc LIBS vtr_pipelines)
vtr_test(mesh_closure_test engine/render/mesh_closure_test.cc LIBS vtr_engine LABELS unit)
vtr_test(flash_lidar_model_test sensors/flash_lidar_model_test.cc LIBS vtr_sensors)
vtr_test(lidar_frame_io_test sensors/lidar_frame_io_test.cc LIBS vtr_sensors)
vtr_test(flash_lidar_sensor_test sensors/flash_lidar_sensor_test.cc LIBS vtr_test_support LABELS render)
vtr_test(pixels_on_target_test pipelines/pixels_on_target_test.cc LIBS vtr_test_support LABELS render)
vtr_test(lens_distortion_test interfaces/lens_distortion_test.cc LIBS vtr_interfaces)
vtr_test(peregrine_codec_test interfaces/peregrine_codec_test.cc LIBS vtr_interfaces)
vtr_test(udp_socket_test interfaces/udp_socket_test.cc LIBS vtr_interfaces)
vtr_test(peregrine_host_test interfaces/peregrine_host_test.cc LIBS vtr_interfaces)
vtr_test(peregrine_camera_test sensors/peregrine_camera_test.cc LIBS vtr_sensors)
vtr_test(vehicle_link_test interfaces/vehicle_link_test.cc LIBS vtr_interfaces)
vtr_test(serial_port_test interfaces/serial_port_test.cc LIBS vtr_interfaces)
vtr_test(circle_fit_test perception/circle_fit_test.cc LIBS vtr_perception)
vtr_test(drogue_centre_test perception/drogue_centre_test.cc LIBS vtr_perception)
vtr_test(drogue_centre_render_test sensors/drogue_centre_render_test.cc LIBS vtr_sensors vtr_perception LABELS render)
vtr_test(mock_drogue_test models/mock_drogue_test.cc LIBS vtr_test_support LABELS render)
vtr_test(ground_robot_test models/ground_robot_test.cc LIBS vtr_test_support LABELS physics)
vtr_test(ma3_drogue_test models/ma3_drogue_test.cc LIBS vtr_test_support LABELS render)
vtr_test(b737_refuel_panel_test models/b737_refuel_panel_test.cc LIBS vtr_test_support)
vtr_test(refuelling_adaptor_test models/refuelling_adaptor_test.cc LIBS vtr_test_support)
vtr_test(refuelling_adaptor_render_test models/refuelling_adaptor_render_test.cc LIBS vtr_test_support
         LABELS render)

# Sweeps, reports and datasets (issue 5).
vtr_test(sweep_plan_test engine/sweep/sweep_plan_test.cc LIBS vtr_sweep vtr_test_support)
vtr_test(sweep_spec_test engine/sweep/sweep_spec_test.cc LIBS vtr_sweep vtr_test_support)
vtr_test(sweep_test integration/sweep_test.cc LIBS vtr_sweep vtr_test_support LABELS integration)
vtr_test(sweep_slurm_test integration/sweep_slurm_test.cc LIBS vtr_sweep vtr_test_support
         LABELS integration)
vtr_test(slurm_cluster_test integration/slurm_cluster_test.cc LIBS vtr_sweep vtr_test_support
         LABELS "integration;cluster")
vtr_test(report_test integration/report_test.cc LIBS vtr_test_support LABELS "integration;browser")
vtr_test(dataset_test integration/dataset_test.cc LIBS vtr_test_support LABELS "integration;render")
vtr_test(progress_meter_test engine/sweep/progress_meter_test.cc LIBS vtr_sweep)
vtr_test(run_program_test engine/sweep/run_program_test.cc LIBS vtr_sweep vtr_test_support)
vtr_test(slurm_client_test engine/sweep/slurm_client_test.cc LIBS vtr_sweep vtr_test_support)
vtr_test(slurm_job_scripts_test engine/sweep/slurm_job_scripts_test.cc LIBS vtr_sweep
         vtr_test_support)
vtr_test(dataset_card_test engine/dataset/dataset_card_test.cc LIBS vtr_dataset)

# Airborne probe and drogue (issue 6).
vtr_test(hose_aero_test models/hose_aero_test.cc LIBS vtr_models)
vtr_test(dryden_turbulence_test engine/dryden_turbulence_test.cc LIBS vtr_engine)
vtr_test(hose_drogue_test models/hose_drogue_test.cc LIBS vtr_test_support LABELS physics)
vtr_test(receiver_aircraft_test models/receiver_aircraft_test.cc LIBS vtr_test_support LABELS physics)
vtr_test(probe_drogue_guidance_test controllers/probe_drogue_guidance_test.cc LIBS vtr_controllers)
vtr_test(airborne_test integration/airborne_test.cc LIBS vtr_test_support LABELS integration)

# Golden outputs (issue 14): every shipped scenario (short runs) and two shipped sweeps must still
# give the SHA-256 recorded in tests/data/golden/ before the core refactor (PNG frames: of their
# pixels, recorded from the same outputs). Sanitizer builds are
# compared by the determinism tests instead (other optimisation level, same code).
# PNG frames are compared by their decoded pixels (tests/tools/png_pixels), not their bytes.
# stb_image decodes: a second implementation next to the libpng encoder under test.
find_library(STB_LIBRARY stb REQUIRED)
add_executable(png_pixels tools/png_pixels.cc)
target_link_libraries(png_pixels PRIVATE ${STB_LIBRARY})
vtr_test(png_encoder_test sensors/png_encoder_test.cc LIBS vtr_sensors ${STB_LIBRARY})
if(NOT VTR_SANITIZE)
  add_test(NAME golden_outputs
           COMMAND ${CMAKE_COMMAND} -E env PNG_PIXELS=$<TARGET_FILE:png_pixels>
                   ${PROJECT_SOURCE_DIR}/scripts/golden_hashes.sh check $<TARGET_FILE:vtr>)
  # COST: the longest test (84 s in release), started first on a clean build.
  set_tests_properties(golden_outputs PROPERTIES LABELS integration TIMEOUT 900 COST 1000)
endif()

# Mirrored header tests (issue 14).
vtr_test(pixel_projection_test perception/pixel_projection_test.cc LIBS vtr_perception)
vtr_test(atmosphere_test engine/atmosphere_test.cc LIBS vtr_engine)
vtr_test(hose_static_trail_test models/hose_static_trail_test.cc LIBS vtr_models)
vtr_test(plane_movement_test models/plane_movement_test.cc LIBS vtr_models)
vtr_test(rotation_test engine/rotation_test.cc LIBS vtr_engine)
vtr_test(number_format_test engine/number_format_test.cc LIBS vtr_engine)
vtr_test(did_you_mean_test engine/did_you_mean_test.cc LIBS vtr_engine)
vtr_test(array_io_test engine/array_io_test.cc LIBS vtr_engine)
vtr_test(atomic_file_test engine/atomic_file_test.cc LIBS vtr_engine)
vtr_test(yaml_json_test engine/yaml_json_test.cc LIBS vtr_engine)
vtr_test(mesh_primitives_test engine/mesh_primitives_test.cc LIBS vtr_engine)
vtr_test(collision_shape_test engine/collision_shape_test.cc LIBS vtr_engine LABELS physics)
vtr_test(raycast_range_renderer_test engine/render/raycast_range_renderer_test.cc LIBS vtr_engine LABELS render)
vtr_test(world_test engine/world_test.cc LIBS vtr_engine LABELS physics)
vtr_test(warning_log_test engine/warning_log_test.cc LIBS vtr_engine)

# Parameters and vtr describe (issue 14).
vtr_test(params_test engine/params_test.cc LIBS vtr_test_support)
vtr_test(runner_test engine/runner_test.cc LIBS vtr_test_support)
vtr_test(shipped_files_test engine/shipped_files_test.cc LIBS vtr_test_support)
vtr_test(shipped_scenarios_test engine/shipped_scenarios_test.cc LIBS vtr_test_support)
vtr_test(progress_bar_test apps/progress_bar_test.cc LIBS vtr_app_commands)
vtr_test(describe_command_test apps/describe_command_test.cc LIBS vtr_test_support vtr_app_commands
         LABELS integration)
# docs/reference.md must be what `vtr describe --markdown` prints now.
add_test(NAME docs_reference
         COMMAND ${CMAKE_COMMAND} -DVTR=$<TARGET_FILE:vtr> -DDOC=${PROJECT_SOURCE_DIR}/docs/reference.md
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/check_docs_reference.cmake)
set_tests_properties(docs_reference PROPERTIES LABELS docs)

# The environment's air (issue 14).
vtr_test(air_mass_test engine/air_mass_test.cc LIBS vtr_engine)
vtr_test(laser_range_finder_test sensors/laser_range_finder_test.cc LIBS vtr_test_support LABELS render)
vtr_test(flash_lidar_params_test sensors/flash_lidar_params_test.cc LIBS vtr_test_support)
vtr_test(pixel_ray_test interfaces/pixel_ray_test.cc LIBS vtr_interfaces)

# Mirrored header tests: interfaces, models, sensors and engine headers that had none.
vtr_test(frames_test interfaces/frames_test.cc LIBS vtr_interfaces)
vtr_test(lidar_truth_test interfaces/lidar_truth_test.cc LIBS vtr_interfaces)
vtr_test(camera_frame_test interfaces/camera_frame_test.cc LIBS vtr_interfaces)
vtr_test(camera_truth_test interfaces/camera_truth_test.cc LIBS vtr_interfaces)
vtr_test(units_test interfaces/units_test.cc LIBS vtr_interfaces)
vtr_test(pinhole_test interfaces/pinhole_test.cc LIBS vtr_interfaces)
vtr_test(builtin_models_test models/builtin_models_test.cc LIBS vtr_test_support)
vtr_test(drogue_target_test models/drogue_target_test.cc LIBS vtr_test_support LABELS physics)
vtr_test(scripted_part_test models/scripted_part_test.cc LIBS vtr_models LABELS physics)
vtr_test(tanker_test models/tanker_test.cc LIBS vtr_test_support LABELS physics)
vtr_test(builtin_sensors_test sensors/builtin_sensors_test.cc LIBS vtr_test_support)
vtr_test(sensor_outputs_test engine/sensor_outputs_test.cc LIBS vtr_interfaces)
vtr_test(render_view_test engine/render/render_view_test.cc LIBS vtr_render)
vtr_test(csv_table_test engine/csv_table_test.cc LIBS vtr_engine)
vtr_test(input_error_test engine/input_error_test.cc LIBS vtr_engine)
vtr_test(config_node_test engine/config_node_test.cc LIBS vtr_engine)
vtr_test(yaml_checks_test engine/yaml_checks_test.cc LIBS vtr_engine)

# Fuzz regressions: tests/data/fuzz/ and the seed corpora through the fuzz targets (label
# fuzz-regression; the libFuzzer build is the preset fuzz, tests/fuzz/CMakeLists.txt).
include(${CMAKE_CURRENT_SOURCE_DIR}/fuzz/replay.cmake)

# perception: stereo and registration (issue 16)
vtr_test(stereo_rectifier_test perception/stereo_rectifier_test.cc LIBS vtr_perception)
vtr_test(stereo_disparity_test perception/stereo_disparity_test.cc LIBS vtr_perception)
vtr_test(stereo_cloud_test perception/stereo_cloud_test.cc LIBS vtr_perception)
vtr_test(cloud_registration_test perception/cloud_registration_test.cc LIBS vtr_perception)
vtr_test(equivalence_ratio_test perception/equivalence_ratio_test.cc LIBS vtr_perception)

# sensors: cameras (issue 16)
find_package(OpenCV REQUIRED COMPONENTS core imgproc calib3d imgcodecs)
vtr_test(planck_band_test sensors/planck_band_test.cc LIBS vtr_sensors)
vtr_test(camera_radiometry_test sensors/camera_radiometry_test.cc LIBS vtr_sensors)
vtr_test(camera_distortion_test sensors/camera_distortion_test.cc LIBS vtr_sensors opencv_core opencv_calib3d)
vtr_test(camera_sensor_test sensors/camera_sensor_test.cc
         LIBS vtr_test_support vtr_perception opencv_core opencv_imgproc opencv_imgcodecs LABELS render)
vtr_test(camera_params_test sensors/camera_params_test.cc LIBS vtr_test_support)
vtr_test(pseudo_receiver_test models/pseudo_receiver_test.cc LIBS vtr_test_support)
vtr_test(stereo_pose_pipeline_test pipelines/stereo_pose_pipeline_test.cc LIBS vtr_test_support
         LABELS integration)

# models: C-12 receiver (issue 16)
vtr_test(c12_receiver_test models/c12_receiver_test.cc LIBS vtr_test_support LABELS physics)

# calibration images (issue 16)
vtr_test(checkerboard_test models/checkerboard_test.cc LIBS vtr_test_support)
vtr_test(calibration_images_command_test apps/calibration_images_command_test.cc
         LIBS vtr_test_support vtr_app_commands opencv_core opencv_imgproc opencv_calib3d
              opencv_imgcodecs
         LABELS render)

# datasets: cameras and BOP (issue 16)
vtr_test(bop_dataset_writer_test engine/dataset/bop_dataset_writer_test.cc
         LIBS vtr_dataset vtr_test_support ${STB_LIBRARY})
vtr_test(camera_dataset_sample_test pipelines/camera_dataset_sample_test.cc LIBS vtr_test_support)
vtr_test(bop_dataset_test integration/bop_dataset_test.cc LIBS vtr_test_support ${STB_LIBRARY}
         LABELS "integration;render")
# glTF base-colour textures for the EO camera (issue 16 item 1).
vtr_test(gltf_materials_test engine/gltf_materials_test.cc LIBS vtr_test_support)
vtr_test(gl_texture_test engine/render/gl_texture_test.cc LIBS vtr_test_support LABELS render)

# multicopter model and mixer (issue 17, item 1)
vtr_test(multicopter_mixer_test controllers/multicopter_mixer_test.cc LIBS vtr_controllers)
vtr_test(multicopter_test models/multicopter_test.cc LIBS vtr_test_support LABELS physics)

# controllers: multicopter cascade, potential field, boom pointing (issue 17 item 6)
vtr_test(multicopter_cascade_test controllers/multicopter_cascade_test.cc LIBS vtr_controllers)
vtr_test(potential_field_test controllers/potential_field_test.cc LIBS vtr_controllers)
vtr_test(boom_pointing_test controllers/boom_pointing_test.cc LIBS vtr_controllers)

# perception: red markers, Kuhn-Munkres, binocular LHM, marker pose tracker (issue 17 item 5)
vtr_test(hungarian_assignment_test perception/hungarian_assignment_test.cc LIBS vtr_perception)
vtr_test(lhm_pose_test perception/lhm_pose_test.cc LIBS vtr_perception)
vtr_test(marker_detection_test perception/marker_detection_test.cc
         LIBS vtr_perception opencv_core opencv_imgproc opencv_calib3d)
vtr_test(marker_matching_test perception/marker_matching_test.cc LIBS vtr_perception)
vtr_test(marker_pose_tracker_test perception/marker_pose_tracker_test.cc
         LIBS vtr_perception opencv_core opencv_imgproc)

# refuelling boom model (issue 17, item 3)
vtr_test(refuelling_boom_test models/refuelling_boom_test.cc LIBS vtr_test_support LABELS physics)

# downwash (rotor wake) and receiver markers (issue 17, items 2 and 4)
vtr_test(rotor_wake_test engine/rotor_wake_test.cc LIBS vtr_engine)
vtr_test(multicopter_downwash_test models/multicopter_downwash_test.cc LIBS vtr_test_support LABELS physics)
vtr_test(multicopter_markers_test models/multicopter_markers_test.cc
         LIBS vtr_test_support vtr_perception opencv_core opencv_imgproc opencv_imgcodecs LABELS render)

# Mirrored tests of the issue 16/17 headers that had none.
vtr_test(srgb_test engine/render/srgb_test.cc LIBS vtr_sensors)
vtr_test(receiver_markers_test interfaces/receiver_markers_test.cc LIBS vtr_interfaces)
vtr_test(multicopter_interface_test interfaces/multicopter_test.cc LIBS vtr_interfaces)
vtr_test(refuelling_boom_params_test models/refuelling_boom_params_test.cc LIBS vtr_models)
vtr_test(mesh_texture_test engine/mesh_texture_test.cc LIBS vtr_test_support)

# seed 004's multicopter pair in the loop (issue 17, items 7-9)
vtr_test(multicopter_boom_pipeline_test pipelines/multicopter_boom_pipeline_test.cc LIBS vtr_test_support LABELS integration)
vtr_test(marker_overlay_test pipelines/marker_overlay_test.cc LIBS vtr_pipelines opencv_core)
vtr_test(boom_test interfaces/boom_test.cc LIBS vtr_interfaces)
vtr_test(navigation_error_test sensors/navigation_error_test.cc LIBS vtr_sensors)
vtr_test(multicopter_link_test pipelines/multicopter_link_test.cc LIBS vtr_pipelines)
vtr_test(wing_wake_test engine/wing_wake_test.cc LIBS vtr_test_support LABELS physics)
vtr_test(bow_wave_test engine/bow_wave_test.cc LIBS vtr_test_support LABELS physics)
vtr_test(circle_fit_render_test sensors/circle_fit_render_test.cc LIBS vtr_sensors vtr_perception LABELS render)
vtr_test(drogue_coupling_latch_test models/drogue_coupling_latch_test.cc LIBS vtr_models LABELS physics)
vtr_test(pipeline_config_test pipelines/pipeline_config_test.cc LIBS vtr_pipelines)
vtr_test(registration_mse_test perception/registration_mse_test.cc LIBS vtr_perception)
vtr_test(cloud_filters_test perception/cloud_filters_test.cc LIBS vtr_perception)
vtr_test(range_median_filter_test perception/range_median_filter_test.cc LIBS vtr_perception)
vtr_test(receiver_registration_test perception/receiver_registration_test.cc LIBS vtr_perception)
vtr_test(boom_lidar_registration_test pipelines/boom_lidar_registration_test.cc
         LIBS vtr_test_support vtr_report LABELS integration)
vtr_test(entity_surface_test pipelines/entity_surface_test.cc LIBS vtr_test_support)
vtr_test(registration_figures_test engine/report/registration_figures_test.cc
         LIBS vtr_test_support vtr_report)
vtr_test(constant_acceleration_kalman_test perception/constant_acceleration_kalman_test.cc LIBS vtr_perception)
vtr_test(adaptor_pose_metrics_test pipelines/adaptor_pose_metrics_test.cc LIBS vtr_pipelines)
# seed 001 Sec. IV-C: RealSense depth post-processing (issue 20)
vtr_test(depth_decimation_test perception/depth_decimation_test.cc LIBS vtr_perception)
vtr_test(depth_spatial_filter_test perception/depth_spatial_filter_test.cc LIBS vtr_perception)
vtr_test(depth_temporal_filter_test perception/depth_temporal_filter_test.cc LIBS vtr_perception)
vtr_test(depth_hole_filling_test perception/depth_hole_filling_test.cc LIBS vtr_perception)
# issue 20 item 3: the refuelling adaptor geometry, its detector, depth position and PnP pose
vtr_test(refuelling_adaptor_interface_test interfaces/refuelling_adaptor_test.cc LIBS vtr_interfaces)
vtr_test(adaptor_detector_test perception/adaptor_detector_test.cc LIBS vtr_perception opencv_imgproc)
vtr_test(adaptor_depth_test perception/adaptor_depth_test.cc LIBS vtr_perception opencv_imgproc)
vtr_test(adaptor_face_plane_test perception/adaptor_face_plane_test.cc LIBS vtr_perception opencv_imgproc)
vtr_test(adaptor_pnp_test perception/adaptor_pnp_test.cc LIBS vtr_perception)
vtr_test(single_thread_openmp_test perception/single_thread_openmp_test.cc LIBS vtr_perception)
# issue 20 item 6: COCO and YOLO dataset writers, image augmentation (domain randomisation)
vtr_test(coco_dataset_writer_test engine/dataset/coco_dataset_writer_test.cc
         LIBS vtr_dataset vtr_test_support ${STB_LIBRARY})
vtr_test(yolo_dataset_writer_test engine/dataset/yolo_dataset_writer_test.cc
         LIBS vtr_dataset vtr_test_support)
vtr_test(image_augmentation_test engine/dataset/image_augmentation_test.cc LIBS vtr_dataset)
vtr_test(detection_dataset_test integration/detection_dataset_test.cc LIBS vtr_test_support
         ${STB_LIBRARY} LABELS "integration;render")
# issue 20 item 4: the UR10-class robot arm, its kinematics and the nozzle visual servo
vtr_test(ur10_kinematics_test controllers/ur10_kinematics_test.cc LIBS vtr_controllers)
vtr_test(visual_servo_test controllers/visual_servo_test.cc LIBS vtr_controllers)
vtr_test(robot_arm_test models/robot_arm_test.cc LIBS vtr_test_support LABELS physics)
# issue 20 item 1: the RGB-D camera (type: rgbd, preset d435)
vtr_test(rgbd_frame_test interfaces/rgbd_frame_test.cc LIBS vtr_interfaces)
vtr_test(rgbd_params_test sensors/rgbd_params_test.cc LIBS vtr_test_support)
vtr_test(rgbd_depth_model_test sensors/rgbd_depth_model_test.cc LIBS vtr_sensors opencv_core)
vtr_test(rgbd_sensor_test sensors/rgbd_sensor_test.cc LIBS vtr_test_support opencv_core opencv_imgcodecs LABELS render)
vtr_test(ground_refuel_adaptor_pipeline_test pipelines/ground_refuel_adaptor_pipeline_test.cc
         LIBS vtr_test_support LABELS integration)
