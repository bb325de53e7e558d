name: ground_refuel_adaptor
description: >-
  Seed 001's autonomous ground refuelling: a parked 737-class airliner (b737_refuel_panel) on a
  concrete apron in daylight, its single-point refuelling panel open under the right wing with
  the MS24484-5-class adaptor (refuelling_adaptor) seated face down. A UR10-class arm
  (robot_arm) on a service truck's deck carries a D435-class RGB-D camera (rgbd, colour and
  depth 640 x 480 at 15 Hz, depth aligned to colour) and the 2.5 in nozzle, starting with the
  nozzle tip 1 m below the face. The flight code (ground_refuel_adaptor) finds the adaptor in
  colour, reads its position from the aligned depth, smooths it with the Eq. 10-13 Kalman
  filter, takes its orientation from PnP, and the visual servo brings the nozzle to the face.
seed: 1
duration_s: 20
physics: {dt_s: 0.0166666666666666667}   # 60 Hz: the 15 Hz streams take every fourth step
world:
  bounds_m: {min: [-20, -20, -1], max: [20, 20, 10]}
environment:
  lighting: {sun_azimuth_deg: 30, sun_elevation_deg: 40, sun_irradiance_wpm2: 1000,
             ambient_fraction: 0.3}   # sun ahead of the nose; the underside sees sky and apron
materials:
  concrete: {reflectivity: 0.3, color_rgb: [0.36, 0.35, 0.33], temperature_k: 300}
  paint: {color_rgb: [0.85, 0.86, 0.88], specular: 0.1, temperature_k: 295, emissivity: 0.9}
  recess: {color_rgb: [0.06, 0.06, 0.06], temperature_k: 295, emissivity: 0.95}
  door: {color_rgb: [0.6, 0.61, 0.63], temperature_k: 295, emissivity: 0.9}
  # The glTF's base colours (aluminium 0.91, poppet 0.22, flange 0.45) multiply this albedo.
  aluminium: {color_rgb: [1, 1, 1], specular: 0.3, shininess: 64, temperature_k: 295,
              emissivity: 0.1}
  truck: {color_rgb: [0.8, 0.6, 0.1], specular: 0.2}
  arm_blue: {color_rgb: [0.25, 0.45, 0.7], specular: 0.2}
  brass: {color_rgb: [0.7, 0.55, 0.25], specular: 0.4, shininess: 32}
entities:
  - name: apron
    shape: {plane: {}}
    material: concrete
  - name: aircraft
    model: b737_refuel_panel
    pose: {xyz_m: [0, 0, 2.85]}       # fuselage axis 2.85 m up: belly 0.97 m, panel skin 2.08 m
    params: {side: right, airframe_material: paint, recess_material: recess,
             door_material: door}
  - name: adaptor
    model: refuelling_adaptor
    params: {panel_entity: aircraft, material: aluminium}   # face centre (0, -6.4985, 2.0920)
  - name: truck_deck
    shape: {box: {size_m: [1.2, 1.2, 1.1]}}   # the service truck's raised lift deck
    pose: {xyz_m: [0, -5.6, 0.55]}
    material: truck
  - name: arm
    model: robot_arm
    pose: {xyz_m: [0, -5.6, 1.1]}     # on the raised deck: the face 1.34 m away, within reach
    params:
      # The nozzle tip 1 m below the adaptor's face on its axis, pointing up it.
      initial_joints_deg: [80.9197, -0.5671, 59.102, -154.4603, 90.9452, 0]
      # The camera looks along the nozzle (optical axis parallel to it), rolled so that its
      # 0.18 m offset runs across the image's wide side: the face, perpendicular to the nozzle
      # at the end, is parallel to the image plane and images as a circle (8 deg right of the
      # centre at 1.25 m, 18 deg at the 0.3 m stand-off).
      camera_rpy_deg: [90, -90, -90]
      body_material: arm_blue
      nozzle_material: brass
sensors:
  - name: d435
    type: rgbd
    preset: d435
    mount: {entity: arm/camera}
    color: {resolution: [640, 480], rate_hz: 15}    # D435 colour mode 640x480
    depth: {resolution: [640, 480], rate_hz: 15}    # D435 depth mode 640x480
    align_depth_to_color: true
    record: true
    record_every: 15
pipelines:
  - name: refuel
    type: ground_refuel_adaptor
    sensor: d435
    adaptor: adaptor
    arm: arm
    detector: classical
    classical: {min_distance_m: 0.15, max_distance_m: 2.5,
                min_template_score: 0.4, min_lug_score: 0.3}   # oblique views near the face
    servo_params:
      standoff_m: 0.3       # the camera sees the face at 18 deg there (0.18 m off the axis)
      align_roll: false     # the nozzle's collar engages the lugs; the arm aligns the axis
      blind_insert: true    # the last 0.3 m on the pose of the switch (the nozzle hides the face)
record: {truth_rate_hz: 15}
