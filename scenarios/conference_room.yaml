name: conference_room
description: "The 90 x 44 ft indoor range of seed 000 with a crate dropped near the far wall."
seed: 7
duration_s: 2.0
physics: {dt_s: 0.002}
world:
  bounds_m: {min: [-20, -10, -1], max: [20, 10, 5]}
materials:
  carpet: {reflectivity: 0.08, color_rgb: [0.25, 0.22, 0.2], friction: 0.9}
  wall: {reflectivity: 0.2, color_rgb: [0.8, 0.8, 0.75]}
entities:
  - name: room
    model: conference_room
    params: {floor_material: carpet, wall_material: wall}
  - name: crate
    shape: {box: {size_m: [0.6, 0.6, 0.6]}}
    pose: {xyz_m: [12, 0, 0.5]}
    mass_kg: 20
record: {truth_rate_hz: 25}
