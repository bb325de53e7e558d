name: stereo_c12_contact
description: >-
  Seed 003's boom-refuelling case in the air: a C-12 receiver (model c12_receiver, 16.16 m span)
  closes at 2 m/s from 60 m to its contact position 30 m behind and below a tanker flying at
  100 m/s and 3000 m, while the tanker's EO pair (two 1280x960 56 deg cameras, 0.5 m baseline,
  under the tail, looking aft and 23 deg down) watches it; block matching, a cropped cloud and ICP
  of the receiver's mesh give its pose, scored at its IMU within 31 m of the left camera (the
  contact point is ~30 m away, Sec. 4.1). The paint is plain, as on a real aircraft: no pattern.
  The world frame is the tanker's trim frame (the tanker stands still in it).
seed: 12
duration_s: 18
physics: {dt_s: 0.01}
world:
  bounds_m: {min: [-120, -40, -60], max: [40, 40, 20]}
environment:
  turbulence: {model: none}
  lighting: {sun_azimuth_deg: 30, sun_elevation_deg: 45, sun_irradiance_wpm2: 1000,
             ambient_fraction: 0.25}
materials:
  tanker_paint: {color_rgb: [0.6, 0.62, 0.65], temperature_k: 269}
  c12_paint: {color_rgb: [0.75, 0.76, 0.78], specular: 0.1, shininess: 24, temperature_k: 269,
              emissivity: 0.9}
  nacelle: {color_rgb: [0.7, 0.71, 0.73], specular: 0.1, shininess: 24, temperature_k: 300,
            emissivity: 0.9}
  exhaust: {color_rgb: [0.15, 0.15, 0.15], temperature_k: 450, emissivity: 0.95}
entities:
  - name: tanker
    model: tanker
    pose: {xyz_m: [0, 0, 0]}
    params: {airspeed_mps: 100, altitude_m: 3000, heading_deg: 90, body_material: tanker_paint}
  # IMU 60 m from the cameras, on their line of sight, then 30.3 m of closure: contact at 15.6 s.
  - name: receiver
    model: c12_receiver
    params: {tanker: tanker, start_xyz_m: [-75, 0, -25.5], contact_xyz_m: [-47, 0, -14],
             closure_speed_mps: 2.0, hold_s: 0.5, airframe_material: c12_paint,
             engine_material: nacelle, exhaust_material: exhaust}
sensors:
  - name: eo
    type: camera
    preset: eo_gt1290c
    band: visible
    # Under the tail, aft of the hose-drum fairing; the right camera 0.5 m to the tanker's left.
    mount: {entity: tanker/body, xyz_m: [-19.5, -0.25, -2.3], rpy_deg: [0, 23, 180]}
    resolution: [1280, 960]
    fov_deg: 56
    rate_hz: 2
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
    expected_xyz_m: [-47, 0, -14]   # the contact position
    expected_rpy_deg: [0, 0, 0]     # the receiver flies the tanker's attitude
    crop_half_extent_m: [9, 9.5, 4]
    max_depth_m: 80
    report_within_m: 31
    reference_points: 8000
    stereo: {method: bm, num_disparities: 64, block_size: 15}
    icp: {max_correspondence_m: 1.0, max_iterations: 60, fine_correspondence_m: 0.3}
record: {truth_rate_hz: 10}
