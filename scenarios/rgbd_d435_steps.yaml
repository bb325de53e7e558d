name: rgbd_d435_steps
description: "A D435-like RGB-D camera (type: rgbd) 0.6 m up, pitched 15 deg down, looking at a floor with steps and boxes at 0.5-3 m: colour, 16-bit depth and aligned depth."
seed: 20
duration_s: 0.1
physics: {dt_s: 0.0166666667}   # 60 Hz: the 30 Hz streams take every second step
environment:
  lighting: {sun_azimuth_deg: 200, sun_elevation_deg: 40, sun_irradiance_wpm2: 800,
             ambient_fraction: 0.25}
materials:
  floor: {color_rgb: [0.35, 0.33, 0.3], pattern: {type: random_shapes, feature_size_m: 0.05, seed: 2}}
  wood: {color_rgb: [0.6, 0.45, 0.25]}
  black_foam: {color_rgb: [0.015, 0.015, 0.015]}     # below dark_albedo: no depth
  chrome: {color_rgb: [0.6, 0.6, 0.6], specular: 0.9, shininess: 200}   # specular: no depth
entities:
  - name: tripod
    shape: {box: {size_m: [0.1, 0.1, 0.1]}}
    pose: {xyz_m: [-0.1, 0, 0.6]}
  - name: floor
    shape: {plane: {}}
    material: floor
  - name: step_low
    shape: {box: {size_m: [0.4, 1.2, 0.15]}}
    pose: {xyz_m: [1.0, 0, 0.075]}
    material: wood
  - name: step_high
    shape: {box: {size_m: [0.4, 1.2, 0.3]}}
    pose: {xyz_m: [1.4, 0, 0.15]}
    material: wood
  - name: near_box
    shape: {box: {size_m: [0.2, 0.2, 0.5]}}
    pose: {xyz_m: [0.6, 0.25, 0.25]}
    material: wood
  - name: foam_block
    shape: {box: {size_m: [0.3, 0.3, 0.3]}}
    pose: {xyz_m: [2.2, 0.6, 0.15]}
    material: black_foam
  - name: chrome_can
    shape: {cylinder: {radius_m: 0.1, length_m: 0.4}}
    pose: {xyz_m: [2.4, -0.6, 0.2]}
    material: chrome
  - name: far_wall
    shape: {box: {size_m: [0.1, 6, 2]}}
    pose: {xyz_m: [3.05, 0, 1.0]}
    material: wood
sensors:
  - name: d435
    type: rgbd
    preset: d435
    mount: {entity: tripod, xyz_m: [0.1, 0, 0], rpy_deg: [0, 15, 0]}
    color: {resolution: [960, 540], rate_hz: 30}    # D435 colour mode 960x540
    depth: {resolution: [848, 480], rate_hz: 30}    # D435 depth mode 848x480 (recommended)
    align_depth_to_color: true
    record: true
record: {truth_rate_hz: 30}
