# Flight code: Eigen, OpenCV, one point-cloud library (Open3D) and vtr_interfaces only (checked by
# vtr_check_flight_code_dependencies in the root CMakeLists.txt).
find_package(OpenCV 4.6 REQUIRED COMPONENTS core imgproc calib3d features2d)
# Open3D 0.16 (Debian libopen3d-dev): ICP, FPFH and Fast Global Registration. Its imported target
# brings only Eigen and fmt; kept PRIVATE so that its headers stay out of perception's headers.
find_package(Open3D REQUIRED)
# Open3D's target evaluates $<TARGET_PROPERTY:Open3D::Open3D,TYPE> in every consumer (its
# INTERFACE_LINK_OPTIONS), so the imported targets must be visible from the folders whose
# programs link vtr_perception (tests/, apps/, bench/, ...): promote them to global.
foreach(imported Open3D::Open3D Open3D::3rdparty_eigen3 Open3D::3rdparty_fmt fmt::fmt)
  if(TARGET ${imported})
    get_target_property(already_global ${imported} IMPORTED_GLOBAL)
    if(NOT already_global)
      set_target_properties(${imported} PROPERTIES IMPORTED_GLOBAL TRUE)
    endif()
  endif()
endforeach()
# GNU OpenMP, the runtime libOpen3D.so itself uses: cloud_registration.cc calls
# omp_set_num_threads on it to make Open3D's ICP deterministic (see the comment there). Linked by
# path for both g++ and clang++, never through -fopenmp, which under clang would mean libomp.
find_library(VTR_GOMP_LIBRARY NAMES libgomp.so.1 gomp REQUIRED)

vtr_library(vtr_perception circle_fit.cc drogue_centre.cc lidar_point_cloud.cc
  pixel_projection.cc stereo_rectifier.cc stereo_disparity.cc stereo_cloud.cc
  cloud_registration.cc equivalence_ratio.cc
  # seed 002: the Peregrine range image's median blur, box and voxel filters, Algorithm 1's MSE
  range_median_filter.cc cloud_filters.cc registration_mse.cc receiver_registration.cc
  # seed 004 Sec. 2: red markers, Kuhn-Munkres, binocular LHM, the marker pose tracker
  hungarian_assignment.cc lhm_pose.cc marker_detection.cc marker_matching.cc
  marker_pose_tracker.cc
  # seed 001 Sec. IV-C: RealSense depth post-processing (issue 20)
  depth_decimation.cc depth_spatial_filter.cc depth_temporal_filter.cc depth_hole_filling.cc
  # seed 001 Eq. 10-13: constant-acceleration Kalman filter (issue 20)
  constant_acceleration_kalman.cc
  # seed 001 Sec. IV-B/IV-C: adaptor detection (classical / oracle), depth position, PnP pose
  adaptor_detector.cc adaptor_depth.cc adaptor_face_plane.cc adaptor_pnp.cc
  )
# opencv_core is public: the stereo headers take and return cv::Mat.
target_link_libraries(vtr_perception PUBLIC vtr_interfaces Eigen3::Eigen opencv_core
  PRIVATE opencv_imgproc opencv_calib3d opencv_features2d Open3D::Open3D ${VTR_GOMP_LIBRARY})
