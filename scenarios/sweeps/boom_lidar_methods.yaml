# Seed 002's comparison (Sec. 3.8, 4.2-4.4): each registration method on each of the three
# approaches, with the measured Peregrine (sigma 0.2 m), its datasheet noise (4 cm + 1 %) and a
# noise-free camera of the same resolution: 3 methods x 3 approaches x 3 noise presets = 27 runs
# (about 4 minutes with --jobs 2 on 2 cores).
#
#   vtr sweep scenarios/sweeps/boom_lidar_methods.yaml --jobs 2
#   vtr report sweeps/boom_lidar_methods --axes sensors.lidar.preset,pipelines.registration.methods \
#     --metric position_error_m_mean
name: boom_lidar_methods
scenario: ../boom_lidar_approach.yaml
set: {sensors.lidar.record: false}
grid:
  pipelines.registration.methods: [icp_point_to_point, icp_point_to_plane, fgr]
  entities.receiver.params.approach: [out_and_back, stops, yawing]
  sensors.lidar.preset: [peregrine_32x128_measured, peregrine_32x128, peregrine_32x128_ideal]
