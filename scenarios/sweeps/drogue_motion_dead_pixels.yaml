# Random-sampling sweep of the ground test: how much drogue motion and how many dead pixels can
# the Sec. 3.4 estimator and the non-tracking guidance take? 24 samples drawn once (seeded), each
# run with 2 seeds = 48 runs.
#
#   vtr sweep scenarios/sweeps/drogue_motion_dead_pixels.yaml --jobs 2
name: drogue_motion_dead_pixels
scenario: ../ground_test_fov30.yaml
set: {duration_s: 120, sensors.lidar.record: false}
random:
  samples: 24
  seed: 7
  axes:
    entities.drogue.params.motion_amplitude_m: {uniform: [0.05, 0.6]}
    sensors.lidar.noise.dead_pixel_fraction: {uniform: [0.0, 0.05]}
seeds: 2
