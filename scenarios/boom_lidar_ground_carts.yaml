name: boom_lidar_ground_carts
description: >-
  Seed 002's ground test (Sec. 3.8): two carts face each other about 15 ft apart in a parking
  lot; the pseudo tanker's cart carries the Peregrine 32x128 flash LiDAR (the measured preset,
  sigma 0.2 m, with the generalised LUT's per-frame range bias of Sec. 4.5 switched on), and
  someone pushes the wooden faux receiver (seed 003's pseudo receiver) from 15 ft to 6 ft at
  0.3 m/s. Each frame is median-blurred, boxed around the last estimate, thinned to 5 cm voxels
  (0.2 m voxels leave too few points at this range: a pixel spans 9 mm at 4.6 m) and registered
  against the receiver's model by point-to-point ICP, point-to-plane ICP and FGR.
seed: 3
duration_s: 12
physics: {dt_s: 0.01}
world:
  bounds_m: {min: [-30, -30, -2], max: [60, 30, 30]}
materials:
  asphalt: {reflectivity: 0.1, color_rgb: [0.12, 0.12, 0.12]}
  cart: {reflectivity: 0.3, color_rgb: [0.5, 0.1, 0.08]}
  wood: {reflectivity: 0.45, color_rgb: [0.72, 0.6, 0.42]}
  steel: {reflectivity: 0.3, color_rgb: [0.3, 0.3, 0.3]}
entities:
  - name: lot
    shape: {plane: {}}
    material: asphalt
  - name: tanker
    shape: {box: {size_m: [1.2, 0.8, 0.8]}}
    pose: {xyz_m: [0, 0, 0.4]}
    material: cart
  # Its IMU 15 ft (4.572 m) from the LiDAR, facing it; pushed 2.74 m (9 ft) towards it.
  - name: receiver
    model: pseudo_receiver
    pose: {xyz_m: [5.172, 0, 1.5], rpy_deg: [0, 0, 180]}
    params: {pattern_material: wood, frame_material: cart, engine_material: steel,
             exhaust_material: steel, direction: forward, approach_distance_m: 2.743,
             approach_speed_mps: 0.3, start_delay_s: 1.0}
sensors:
  - name: lidar
    type: flash_lidar
    preset: peregrine_32x128_measured
    # On a mast at the cart's front, level, at the height of the top of the receiver's body board
    # and its wing root (0.35 m above the receiver's platform): the 3.75 deg tall view stays on
    # them as the receiver comes closer.
    mount: {entity: tanker, xyz_m: [0.6, 0, 1.45], rpy_deg: [0, 0, 0]}
    noise: {lut_bias: {enabled: true}}
    record: true
    record_every: 25
pipelines:
  - name: registration
    type: boom_lidar_registration
    sensor: lidar
    receiver: receiver
    tanker: tanker
    methods: [icp_point_to_point, icp_point_to_plane, fgr]
    expected_xyz_m: [5.172, 0, 1.1]   # the receiver's IMU at the start, in the tanker cart's frame
    expected_rpy_deg: [0, 0, 180]     # facing the tanker
    median_kernel: 3
    box: {follow_estimate: true, half_extent_m: [1.5, 1.5, 1.2]}
    voxel_m: 0.05
    range_bin_m: 1
    cloud_figure_range_m: 3.78   # 12.4 ft, where seed 002 measured the LUT error
    icp: {max_correspondence_m: 0.5, max_iterations: 64, fine_correspondence_m: 0.1}
record: {truth_rate_hz: 10}
