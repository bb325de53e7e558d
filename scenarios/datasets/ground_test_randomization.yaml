# Domain randomisation for `vtr dataset` on the ground-test scenarios: every episode draws these
# values (sweep axis syntax), so with the default of one sample per episode every frame differs.
#
#   vtr dataset scenarios/ground_test_fov30.yaml --out datasets/fov30_random --frames 200 \
#       --randomize scenarios/datasets/ground_test_randomization.yaml
axes:
  # Where the robot stands in the half of the room along the diagonal (x, y in metres) and its
  # heading: the drogue is 13 to 29 m away, now and then partly or wholly out of view.
  entities.robot.pose.xyz_m.0: {uniform: [-13.3, 0.0]}
  entities.robot.pose.xyz_m.1: {uniform: [-6.3, -0.3]}
  entities.robot.pose.rpy_deg.2: {uniform: [20, 30]}
  entities.drogue.pose.xyz_m.2: {uniform: [0.7, 1.4]}
  sensors.lidar.laser.gain: {uniform: [0.03, 0.3]}
  sensors.lidar.noise.range_sigma_m: {choice: [0, 0.04, 0.2]}
  sensors.lidar.noise.dead_pixel_fraction: {uniform: [0, 0.01]}
