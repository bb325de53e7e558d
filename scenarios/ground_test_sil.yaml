name: ground_test_sil
description: >-
  Software in the loop (issue 21): the seed 000 ground test of ground_test_fov30, with the Sec. 3.4
  estimator and the Sec. 3.5 guidance running in a separate vtr-onboard process. vtr plays the
  flash LiDAR on UDP in the Peregrine protocol (seed 002 Sec. 3.2: Table 2 configuration, Table 3
  run-at-rate, each frame as 11 packets) and plays the robot on the vehicle link (feedback out,
  commands back, serial-style frames with CRC-16). Lockstep: the simulation waits for each frame's
  command, so the run is the in-process run of the same frames. Start it, then run the line vtr
  prints: vtr-onboard --config OUT/onboard.json.
seed: 1
duration_s: 150
physics: {dt_s: 0.002}
world:
  bounds_m: {min: [-15, -8, -1], max: [15, 8, 4]}
materials:
  carpet: {reflectivity: 0.08, color_rgb: [0.25, 0.22, 0.2], friction: 0.9}
  wall: {reflectivity: 0.15, color_rgb: [0.8, 0.8, 0.75]}
  tape: {reflectivity: 0.9, retroreflective: true, color_rgb: [0.9, 0.9, 0.9]}
  cardboard: {reflectivity: 0.3, color_rgb: [0.6, 0.5, 0.35]}
  robot_paint: {reflectivity: 0.2, color_rgb: [0.2, 0.2, 0.25]}
entities:
  - name: room
    model: conference_room
    params: {floor_material: carpet, wall_material: wall}
  # Opposite corners, facing each other along the room's diagonal (Sec. 3.5). The diagonal is
  # 100.2 ft; with the robot's footprint inside the walls, the drogue stands 11 ft out of its
  # corner so that the robot can drive on to Hold, 10 ft past it (Sec. 3.5; the AARD hold stage,
  # Sec. 3.6), with its nose clear of the walls: the sensor starts 25.98 m (85.2 ft) away, and
  # start -> Hold is 96 ft ("the 100 feet travel distance configuration"; Trail -> Hold, 80 ft).
  - name: robot
    model: ground_robot
    pose: {xyz_m: [-13.336, -6.3456, 0], rpy_deg: [0, 0, 25.3]}
    params: {body_material: robot_paint}
  - name: drogue
    model: mock_drogue
    pose: {xyz_m: [10.2286, 4.7971, 1.0], rpy_deg: [0, 0, 205.3]}
    # The canopy ring is a 4 in band of tape on cardboard (Fig. 12a): R_c is its inner edge.
    params: {tape_material: tape, rod_material: cardboard, tape_width_m: 0.1016, motion_amplitude_m: 0.15,
             motion_rate_hz: 0.04, motion_random_phase: true}
sensors:
  - name: lidar
    type: flash_lidar
    preset: asc_128
    mount: {entity: robot/head, xyz_m: [0.09, 0, 0.03]}  # on the head's front face
    fov_deg: 30
    rate_hz: 25
    # Sensor in the loop (Sec. 2.4): the gain is lowered until mainly the retro tape is bright.
    laser: {gain: 0.05}
    noise: {dead_pixel_fraction: 0.003}
    # vtr as the camera: vtr-onboard configures it and starts run-at-rate; 4950 as the camera's.
    bridge: {protocol: peregrine_udp, camera_port: 4950}
pipelines:
  - name: ground_test
    type: drogue_ground_test
    sensor: lidar
    robot: robot
    drogue: drogue
    # Line 7: the range-dependent threshold, 20 % of the tape's expected return, 30 to 2048 counts.
    perception: {intensity_floor_counts: 30, intensity_at_1m_counts: 1.8e6,
                 intensity_cap_counts: 2048}
    # The estimator and guidance run in vtr-onboard; vtr waits for each frame's command.
    flight_code: {run: onboard, mode: lockstep, vehicle_port: 4952}
record: {truth_rate_hz: 50}
