name: falling_bodies
description: "Boxes, a sphere, a cylinder and a drogue-sized ring fall onto a floor; a scripted bar sweeps past."
seed: 1
duration_s: 4.0
physics:
  dt_s: 0.002          # 500 Hz
  substeps: 1
  gravity_mps2: [0, 0, -9.80665]
world:
  bounds_m: {min: [-50, -50, -5], max: [50, 50, 50]}
materials:
  floor: {reflectivity: 0.1, color_rgb: [0.3, 0.3, 0.35], friction: 0.8}
  crate: {reflectivity: 0.4, color_rgb: [0.6, 0.45, 0.25], friction: 0.6, restitution: 0.1}
  tape: {reflectivity: 0.9, retroreflective: true, color_rgb: [0.9, 0.9, 0.9]}
entities:
  - name: floor
    shape: {plane: {}}
    material: floor
  - name: crate_a
    shape: {box: {size_m: [0.5, 0.5, 0.5]}}
    pose: {xyz_m: [0, 0, 1.0]}
    mass_kg: 10
    material: crate
  - name: crate_b
    shape: {box: {size_m: [0.4, 0.3, 0.2]}}
    pose: {xyz_m: [0.1, 0.05, 2.0], rpy_deg: [10, 20, 30]}
    mass_kg: 4
    material: crate
  - name: ball
    shape: {sphere: {radius_m: 0.15}}
    pose: {xyz_m: [1.0, -0.5, 1.5]}
    mass_kg: 2
    velocity: {linear_mps: [-0.5, 0, 0]}
  - name: can
    shape: {cylinder: {radius_m: 0.1, length_m: 0.4}}
    pose: {xyz_m: [-1.0, 0.5, 0.8], rpy_deg: [90, 0, 0]}
    mass_kg: 1.5
  - name: ring
    shape: {annulus: {inner_radius_m: 0.28, outer_radius_m: 0.3429, thickness_m: 0.05}}
    pose: {xyz_m: [0, 1.5, 1.2], rpy_deg: [5, 0, 0]}
    mass_kg: 3
    material: tape
  - name: sweeper
    shape: {box: {size_m: [0.1, 2.0, 0.1]}}
    material: crate
    motion:
      interpolation: cubic
      waypoints:
        - {t_s: 0.0, xyz_m: [3, 0, 0.3]}
        - {t_s: 2.0, xyz_m: [1.5, 0, 0.3], rpy_deg: [0, 0, 45]}
        - {t_s: 4.0, xyz_m: [3, 0, 0.3]}
      sinusoids:
        - {axis: z, amplitude_m: 0.05, frequency_hz: 1.0}
record:
  truth_rate_hz: 50
