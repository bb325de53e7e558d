, light Dryden} = 20 runs (about 30 s on 2 cores). Compare
# drogue_trail_aft_m / drogue_trail_below_m with the RflySimAAR model (14.05-14.35 m aft,
# 5.1 +- 0.3 m below at 120 m/s); drogue_motion_rms_m is thet urbulence response.
#
#   vtr sweep scenarios/sweeps/hose_trail_airspeed.yaml --jobs 2
#   vtr report SWEEP_DIR --axes entities.tanker.params.airspeed_mps,entities.drogue.params.links \
#       --metric drogue_trail_below_m
name: hose_trail_aurbulence.model: [none, dryden]
seeds: 1
