name: stereo_pseudo_receiver_eo
description: >-
  Seed 003's ground experiment with the EO pair: the pseudo tanker's bracket (two 1280x960 56 deg
  cameras, 0.5 m baseline, angled up) looks down the lot at the pseudo receiver, which drives
  towards it along its own +x from 15 m to 3 m; block matching, a cropped cloud and ICP of the
  receiver's mesh give its pose, scored against truth at its IMU (Sec. 4.1).
seed: 3
duration_s: 13
physics: {dt_s: 0.01}
world:
  bounds_m: {min: [-30, -30, -2], max: [60, 30, 30]}
environment:
  lighting: {sun_azimuth_deg: 200, sun_elevation_deg: 40, sun_irradiance_wpm2: 1000,
             ambient_fraction: 0.25}
materials:
  asphalt: {reflectivity: 0.1, color_rgb: [0.12, 0.12, 0.12], temperature_k: 300}
  wagon: {color_rgb: [0.5, 0.1, 0.08], temperature_k: 295, emissivity: 0.9}
  # Seed 003 Sec. 3.7: the boards gave few features until they were covered in a random pattern.
  pattern: {color_rgb: [0.85, 0.85, 0.85], temperature_k: 293, emissivity: 0.92,
            pattern: {type: random_shapes, feature_size_m: 0.05, seed: 3, emissivity_contrast: 0.5}}
  engine: {color_rgb: [0.3, 0.3, 0.3], temperature_k: 330, emissivity: 0.95}
  exhaust: {color_rgb: [0.2, 0.2, 0.2], temperature_k: 360, emissivity: 0.95}
entities:
  - name: lot
    shape: {plane: {}}
    material: asphalt
  - name: tanker
    shape: {box: {size_m: [1.2, 0.8, 0.8]}}
    pose: {xyz_m: [0, 0, 0.4]}
    material: wagon
  - name: receiver
    model: pseudo_receiver
    pose: {xyz_m: [15.0, 0, 1.5], rpy_deg: [0, 0, 180]}   # facing the tanker: its +x is -x here
    params: {pattern_material: pattern, frame_material: wagon, engine_material: engine,
             exhaust_material: exhaust, direction: forward, approach_distance_m: 12,
             approach_speed_mps: 1.0, start_delay_s: 0.5}
sensors:
  - name: eo
    type: camera
    preset: eo_gt1290c
    band: visible
    mount: {entity: tanker, xyz_m: [0.6, 0.25, 0.8], rpy_deg: [0, -3, 0]}   # bracket, angled up
    resolution: [1280, 960]
    fov_deg: 56
    rate_hz: 5
    stereo: {baseline_m: 0.5, trigger_skew_s: 0}
    exposure_s: 0.0002
    f_number: 8
    noise: {read_sigma_e: 5, full_well_e: 20000, shot_noise: true, prnu: 0.005, dsnu_e: 2,
            bit_depth: 8}
    record: true
    record_every: 10
pipelines:
  - name: pose
    type: stereo_pose
    sensor: eo
    receiver: receiver
    tanker: tanker
    expected_xyz_m: [14.4, 0, 1.3]
    expected_rpy_deg: [0, 0, 180]   # the receiver faces the tanker
    crop_half_extent_m: [1.5, 1.5, 1.5]
    stereo: {method: bm, num_disparities: 256, block_size: 15}
    icp: {max_correspondence_m: 0.3, max_iterations: 60}
record: {truth_rate_hz: 10}
