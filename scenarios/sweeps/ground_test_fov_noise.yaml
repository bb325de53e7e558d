# Seed 000 Sec. 3.5 ground test over the lens, the range noise and the detection threshold:
# which combinations still catch the drogue? 3 lenses x 3 noise levels x 3 thresholds x 5 seeds
# = 135 runs (about 2.5 minutes with --jobs 2 on 2 cores).
#
#   vtr sweep scenarios/sweeps/ground_test_fov_noise.yaml --jobs 2
#   vtr report sweeps/ground_test_fov_noise --axes sensors.lidar.fov_deg,sensors.lidar.noise.range_sigma_m
name: ground_test_fov_noise
scenario: ../ground_test_fov30.yaml
# The laser gain is raised 4x above the tuned 0.05 so that carpet, walls and rods return
# (Sec. 2.4 before the sensor-in-the-loop tuning): the perception threshold then has work to do.
set: {duration_s: 120, sensors.lidar.record: false, sensors.lidar.laser.gain: 0.2}
grid:
  sensors.lidar.fov_deg: [9, 30, 45]
  sensors.lidar.noise.range_sigma_m: [0, 0.04, 0.2]
  # Line 7's range-dependent threshold c / r^2, clamped to 30..2048 counts: 1/1000, 1/100 and
  # 1x the tuned c.
  pipelines.ground_test.perception.intensity_at_1m_counts: [1.8e3, 1.8e4, 1.8e6]
seeds: 5
