name: robot_arm_demo
description: >-
  The UR10-class robot arm (model robot_arm, issue 20 item 4) on a concrete floor, carrying the
  D435-sized camera housing and the 2.5 in refuelling nozzle on its tool flange. It runs a short
  scripted joint motion from its ready pose (nozzle pointing down), at most at the UR10's joint
  speeds; an EO camera on a mast watches it, a second one rides on the arm's camera part.
seed: 1
duration_s: 4
physics: {dt_s: 0.01}
world:
  bounds_m: {min: [-10, -10, -1], max: [10, 10, 10]}
materials:
  concrete: {reflectivity: 0.3, color_rgb: [0.36, 0.35, 0.33]}
  arm_blue: {color_rgb: [0.25, 0.45, 0.7], specular: 0.2}
  brass: {color_rgb: [0.7, 0.55, 0.25], specular: 0.4, shininess: 32}
  mast: {color_rgb: [0.2, 0.2, 0.2]}
entities:
  - name: floor
    shape: {plane: {}}
    material: concrete
  - name: arm
    model: robot_arm
    params:
      body_material: arm_blue
      nozzle_material: brass
      joint_script:
        - {t_s: 0, joints_deg: [0, -90, 90, -90, -90, 0]}
        - {t_s: 2, joints_deg: [45, -100, 110, -100, -90, 0]}
        - {t_s: 4, joints_deg: [-30, -80, 80, -90, -90, 90]}
  - name: mast
    shape: {cylinder: {radius_m: 0.04, length_m: 1.5}}
    pose: {xyz_m: [2, -2, 0.75]}
    material: mast
sensors:
  - name: overview
    type: camera
    preset: eo_gt1290c
    # 0.75 m above the mast's centre, looking back at the arm (yaw 135, 17 deg down)
    mount: {entity: mast, xyz_m: [0, 0, 0.75], rpy_deg: [0, 17, 135]}
    resolution: [640, 480]
    fov_deg: 56
    rate_hz: 2
    record: true
  - name: arm_camera
    type: camera
    preset: eo_gt1290c
    mount: {entity: arm/camera}
    resolution: [320, 240]
    fov_deg: 87
    rate_hz: 2
    record: true
record: {truth_rate_hz: 10}
