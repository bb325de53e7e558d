# Seed 001 Sec. V: how the adaptor's position and pose estimates degrade with distance (the
# seed's 0.2-2 m) and viewing angle. The arm is parked out of the way and the D435 sits on a
# sphere around the adaptor's face centre looking at it (mount.orbit): distance_m from the face
# along directions polar_deg off the face normal (0 = head-on). 1 s per run (15 colour frames),
# servo off; 7 x 4 = 28 runs.
#
#   vtr sweep scenarios/sweeps/ground_refuel_adaptor_sweep.yaml --jobs 2
#   vtr report sweeps/ground_refuel_adaptor_sweep \
#     --axes sensors.d435.mount.orbit.distance_m,sensors.d435.mount.orbit.polar_deg \
#     --metric ade_m_mean
name: ground_refuel_adaptor_sweep
scenario: ../ground_refuel_adaptor.yaml
set:
  duration_s: 1
  entities.arm.pose.xyz_m: [3, -3, 0]
  entities.truck_deck.pose.xyz_m: [3, -3, 0.55]
  pipelines.refuel.arm: ""
  pipelines.refuel.servo: false
  sensors.d435.record: false
  sensors.d435.mount: {entity: adaptor/body, orbit: {distance_m: 1, polar_deg: 0}}
grid:
  sensors.d435.mount.orbit.distance_m: [0.2, 0.3, 0.5, 0.75, 1.0, 1.5, 2.0]
  sensors.d435.mount.orbit.polar_deg: [0, 15, 30, 45]
