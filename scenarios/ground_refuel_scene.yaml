name: ground_refuel_scene
description: >-
  Seed 001's ground refuelling scene, scene only: a parked 737-class airliner's lower fuselage,
  wing root and right wing (b737_refuel_panel) over a concrete apron in daylight, its
  single-point refuelling panel open under the wing 6.5 m outboard with the MS24484-5-class
  adaptor seated in the recess (refuelling_adaptor, face down, tilted 6 deg outboard by the
  dihedral), and an EO camera on a static mast 1 m below the adaptor's face looking up at it.
  One frame.
seed: 1
duration_s: 0.05
physics: {dt_s: 0.01}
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
  mast: {color_rgb: [0.2, 0.2, 0.2]}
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
  - name: mast
    shape: {cylinder: {radius_m: 0.04, length_m: 1.0}}
    pose: {xyz_m: [0, -6.6030, 0.5]}
    material: mast
sensors:
  - name: eo
    type: camera
    preset: eo_gt1290c
    # 1 m below the face along its normal (0, -sin 6, -cos 6), looking back up it
    mount: {entity: mast, xyz_m: [0, 0, 0.5975], rpy_deg: [0, -84, 90]}
    resolution: [640, 480]
    fov_deg: 56
    rate_hz: 10
    exposure_s: 0.0006
    f_number: 8
    record: true
record: {truth_rate_hz: 10}
