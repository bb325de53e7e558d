# The question after seed 002: what would a better flash LiDAR change? The out-and-back approach
# (15 -> 50 -> 15 m) with the Peregrine's 15 deg lens at three resolutions (32 x 128, 64 x 256,
# 128 x 512) and four range-noise levels (sigma 0, 5, 10 and 20 cm; range walk, quantisation and
# dead pixels as measured), scored by point-to-plane ICP (then point-to-point): 12 runs, about
# 6 minutes with --jobs 2 on 2 cores.
#
#   vtr sweep scenarios/sweeps/boom_lidar_resolution_noise.yaml --jobs 2
#   vtr report sweeps/boom_lidar_resolution_noise \
#     --axes sensors.lidar.resolution,sensors.lidar.noise.range_sigma_m \
#     --metric position_error_m_mean
name: boom_lidar_resolution_noise
scenario: ../boom_lidar_approach.yaml
set:
  sensors.lidar.record: false
  entities.receiver.params.approach: out_and_back
  pipelines.registration.methods: [icp_point_to_plane, icp_point_to_point]
grid:
  sensors.lidar.resolution: [[128, 32], [256, 64], [512, 128]]
  sensors.lidar.noise.range_sigma_m: [0, 0.05, 0.1, 0.2]
