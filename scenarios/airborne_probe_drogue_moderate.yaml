name: airborne_probe_drogue_moderate
description: >-
  Probe-and-drogue refuelling in moderate Dryden turbulence (MIL-F-8785C) at the RflySimAAR defaults (Beihang): a tanker at
  120 m/s and 3000 m trails 15 m of hose (10 links, 4.1 kg/m) and a 29.5 kg, 0.61 m MA-3 drogue;
  the receiver's nose flash LiDAR (128 x 128, 30 deg) feeds the seed 000 Sec. 3.4 estimator
  unchanged, and the receiver flies astern -> pre-contact 12 ft behind the drogue -> closure at
  1.2 m/s -> contact. The world frame is the tanker's trim frame (the tanker stands still in it).
seed: 1
duration_s: 60
physics: {dt_s: 0.002}
world:
  bounds_m: {min: [-120, -40, -40], max: [40, 40, 20]}
environment:
  turbulence: {model: dryden, severity: moderate}
materials:
  tape: {reflectivity: 0.9, retroreflective: true, color_rgb: [0.9, 0.9, 0.9]}
  fabric: {reflectivity: 0.3, color_rgb: [0.85, 0.85, 0.8]}
  rubber: {reflectivity: 0.05, color_rgb: [0.1, 0.1, 0.1]}
  tanker_paint: {reflectivity: 0.3, color_rgb: [0.6, 0.62, 0.65]}
  receiver_paint: {reflectivity: 0.25, color_rgb: [0.45, 0.47, 0.5]}
entities:
  - name: tanker
    model: tanker
    pose: {xyz_m: [0, 0, 0]}
    params: {airspeed_mps: 120, altitude_m: 3000, heading_deg: 90, hose_exit_xyz_m: [-19, 0, -2.4],
             body_material: tanker_paint}
  - name: drogue
    model: hose_drogue
    params: {tanker: tanker, length_m: 15, links: 10, first_link_m: 2, linear_density_kgpm: 4.1,
             outer_radius_m: 0.0336, drogue_mass_kg: 29.5, drogue_diameter_m: 0.61, drogue_cd: 0.8,
             hose_material: rubber, ring_material: tape, canopy_material: fabric,
             centre_body_material: tape, reel_take_up: true, reel_mass_kg: 68, reel_tension_n: 1610}
  # Astern: the probe tip 10 m behind the drogue, 1 m left of and 0.5 m below it.
  - name: receiver
    model: receiver_aircraft
    pose: {xyz_m: [-54.2, 0.1, -8.4]}
    params: {body_material: receiver_paint}
sensors:
  - name: lidar
    type: flash_lidar
    preset: asc_128
    # In the nose, below and inboard of the probe, boresight on the probe tip 3 m ahead.
    mount: {entity: receiver/body, xyz_m: [7.55, 0.6, 0.25], rpy_deg: [0, -5.78, 5.81]}
    fov_deg: 30
    rate_hz: 25
    laser: {gain: 0.05}
    noise: {dead_pixel_fraction: 0.003}
    record: true
    record_every: 25
pipelines:
  - name: refuel
    type: probe_drogue_approach
    sensor: lidar
    receiver: receiver
    drogue: drogue
    perception: {intensity_floor_counts: 30, intensity_at_1m_counts: 1.8e6,
                 intensity_cap_counts: 2048}
    # The drogue wanders by tens of centimetres in turbulence: close once roughly on station.
    guidance: {station_tolerance_m: 0.6}
record: {truth_rate_hz: 50, overlay: true, trail_window_s: 8}
