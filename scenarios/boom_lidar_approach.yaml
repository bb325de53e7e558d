name: boom_lidar_approach
description: >-
  Seed 002's boom-refuelling experiment in the air: a Peregrine 32x128 flash LiDAR (15 deg,
  the measured sigma 0.2 m, at the experiment's 10 Hz) at the tanker's boom position looks aft and 23 deg down along
  the receiver's approach line; a C-12 receiver flies the tanker's attitude from 15 m to 50 m and
  back to 15 m at 1.8 m/s (Sec. 3.8 approach 1; `approach: stops` pauses 5 s every 10 m, `yawing`
  weaves 2 deg). Every frame is median-blurred, boxed around the last estimate, thinned to 0.2 m
  voxels, and registered against the receiver's mesh by point-to-point ICP, point-to-plane ICP and
  FGR on FPFH features, each scored by Algorithm 1's MSE and against truth at the receiver's IMU.
  The world frame is the tanker's trim frame (the tanker stands still in it).
seed: 2
duration_s: 80
physics: {dt_s: 0.01}
world:
  bounds_m: {min: [-120, -40, -60], max: [40, 40, 20]}
environment:
  turbulence: {model: none}
materials:
  tanker_paint: {reflectivity: 0.3, color_rgb: [0.6, 0.62, 0.65]}
  c12_paint: {reflectivity: 0.5, color_rgb: [0.75, 0.76, 0.78]}
  nacelle: {reflectivity: 0.4, color_rgb: [0.7, 0.71, 0.73]}
  exhaust: {reflectivity: 0.1, color_rgb: [0.15, 0.15, 0.15]}
entities:
  - name: tanker
    model: tanker
    pose: {xyz_m: [0, 0, 0]}
    params: {airspeed_mps: 100, altitude_m: 3000, heading_deg: 90, body_material: tanker_paint}
  # The receiver's IMU on the LiDAR's boresight: 15 m from it at the start, 50 m at the turn
  # (the contact point, Sec. 1.3, is 30 m along the same line).
  - name: receiver
    model: c12_receiver
    params: {tanker: tanker, approach: out_and_back, start_xyz_m: [-33.31, 0, -8.16],
             turn_xyz_m: [-65.53, 0, -21.84], closure_speed_mps: 1.8, hold_s: 1,
             stop_s: 5, stop_spacing_m: 10, yaw_amplitude_deg: 2, yaw_period_s: 10,
             airframe_material: c12_paint, engine_material: nacelle, exhaust_material: exhaust}
sensors:
  - name: lidar
    type: flash_lidar
    preset: peregrine_32x128_measured
    # Under the tail at the boom's hinge, looking aft and 23 deg down the approach line.
    mount: {entity: tanker/body, xyz_m: [-19.5, 0, -2.3], rpy_deg: [0, 23, 180]}
    rate_hz: 10   # the experiment's rate (Sec. 3.8); the camera runs up to 25 fps
    record: true
    record_every: 20
    record_udp: true   # the Peregrine's own UDP payloads too, for a SIL/HIL host to replay
pipelines:
  - name: registration
    type: boom_lidar_registration
    sensor: lidar
    receiver: receiver
    tanker: tanker
    methods: [icp_point_to_point, icp_point_to_plane, fgr]
    expected_xyz_m: [-33.31, 0, -8.16]   # where the approach starts
    median_kernel: 3
    box: {follow_estimate: true, half_extent_m: [9, 9, 3]}
    voxel_m: 0.2
    icp: {max_correspondence_m: 1.0, max_iterations: 64, fine_correspondence_m: 0.3}
record: {truth_rate_hz: 10}
