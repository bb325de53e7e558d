name: hose_trail_sweep
description: >-
  The RflySimAAR hose-drogue (Beihang, Ch. 10) trailing behind a tanker, no receiver: a
  sweep-ready scenario for the steady trail and the drogue's motion against airspeed, altitude,
  hose discretisation and turbulence (see scenarios/sweeps/hose_trail_airspeed.yaml). The
  metrics are the drogue trail {aft, right, below} from the hose exit, the exit tension and the
  drogue's RMS motion over the last record.trail_window_s seconds.
seed: 1
duration_s: 30
physics: {dt_s: 0.002, solver_iterations: 100}
world:
  bounds_m: {min: [-80, -40, -60], max: [20, 40, 20]}
environment:
  turbulence: {model: none, severity: light}
materials:
  tape: {reflectivity: 0.9, retroreflective: true}
  rubber: {reflectivity: 0.05}
entities:
  - name: tanker
    model: tanker
    params: {airspeed_mps: 120, altitude_m: 3000, heading_deg: 90, hose_exit_xyz_m: [-19, 0, -2.4]}
  - name: drogue
    model: hose_drogue
    params: {tanker: tanker, length_m: 15, links: 10, first_link_m: 2, linear_density_kgpm: 4.1,
             outer_radius_m: 0.0336, drogue_mass_kg: 29.5, drogue_diameter_m: 0.61, drogue_cd: 0.8,
             hose_material: rubber, ring_material: tape, centre_body_material: tape}
pipelines:
  - name: trail
    type: hose_trail
    hose: drogue
record: {truth_rate_hz: 10, trail_window_s: 20}
