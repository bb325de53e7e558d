name: mesh_drop
description: "A glTF wedge (convex hull) and an OBJ crate drop onto an OBJ ramp (triangle mesh)."
seed: 3
duration_s: 3.0
physics: {dt_s: 0.002, substeps: 2}
world:
  bounds_m: {min: [-20, -20, -2], max: [20, 20, 20]}
entities:
  - name: ramp
    shape: {mesh: {file: ../models/assets/ramp.obj}}
  - name: wedge
    shape: {mesh: {file: ../models/assets/wedge.gltf, scale: 0.5}}
    pose: {xyz_m: [0, 0.3, 2.0]}
    mass_kg: 5
  - name: crate
    shape: {mesh: {file: ../models/assets/crate.obj, scale: [0.4, 0.4, 0.4]}}
    pose: {xyz_m: [0.5, -0.5, 2.5]}
    mass_kg: 3
record: {truth_rate_hz: 50}
