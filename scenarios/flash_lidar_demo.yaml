name: flash_lidar_demo
description: "A 128x128 flash LiDAR (30 deg) watches the seed 000 mock drogue (27 in retro rings) wander 10 m away in the conference room."
seed: 5
duration_s: 2.0
physics: {dt_s: 0.002}
world:
  bounds_m: {min: [-20, -10, -1], max: [20, 10, 5]}
materials:
  carpet: {reflectivity: 0.08, color_rgb: [0.25, 0.22, 0.2], friction: 0.9}
  wall: {reflectivity: 0.15, color_rgb: [0.8, 0.8, 0.75]}
  tape: {reflectivity: 0.9, retroreflective: true, color_rgb: [0.9, 0.9, 0.9]}
entities:
  - name: room
    model: conference_room
    params: {floor_material: carpet, wall_material: wall}
  - name: rig
    shape: {box: {size_m: [0.3, 0.3, 1.0]}}
    pose: {xyz_m: [-8, 0, 0.5]}
  - name: drogue
    model: mock_drogue            # axis along +x: the rings face the sensor
    pose: {xyz_m: [2, 0, 1.2]}
    params: {tape_material: tape, rod_material: wall, motion_amplitude_m: 0.3, motion_rate_hz: 0.5}
sensors:
  - name: lidar
    type: flash_lidar
    preset: asc_128
    mount: {entity: rig, xyz_m: [0.2, 0, 0.7]}
    fov_deg: 30
    rate_hz: 25
    record: true
record: {truth_rate_hz: 50}
