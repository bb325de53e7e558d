# Domain randomisation for `vtr dataset` on the EO camera scenarios, as seed 001 (Sec. IV.A,
# Fig. 4) varied its refuelling-adaptor images: lighting and exposure physically (the scene and
# the camera as rendered, drawn per episode), motion blur and colour jitter in image space
# (drawn per sample, applied to the stored images only; the labels stay the unblurred truth).
#
#   vtr dataset scenarios/stereo_pseudo_receiver_eo.yaml --out datasets/eo_random --frames 200 \
#       --format coco --randomize scenarios/datasets/camera_domain_randomization.yaml
#
# The camera is the scenario's `eo`; for another camera name, change `sensors.eo.` below.
axes:
  # Lighting: the sun anywhere in azimuth, from low (long shadows of the day's end; vtr casts
  # none) to high, dusk to full sun, more or less sky light.
  environment.lighting.sun_azimuth_deg: {uniform: [0, 360]}
  environment.lighting.sun_elevation_deg: {uniform: [10, 80]}
  environment.lighting.sun_irradiance_wpm2: {uniform: [300, 1100]}
  environment.lighting.ambient_fraction: {uniform: [0.1, 0.4]}
  # Exposure: half to twice the preset's 0.2 ms at f/8 (under- to over-exposed in full sun).
  sensors.eo.exposure_s: {uniform: [0.0001, 0.0004]}
augment:
  # Motion blur: up to 6 px of linear motion during the exposure, any direction.
  motion_blur_px: {uniform: [0, 6]}
  motion_blur_angle_deg: {uniform: [0, 180]}
  # Colour jitter (torchvision's ColorJitter(brightness=0.25, contrast=0.25, saturation=0.25,
  # hue=0.02): factors uniform in [1 - a, 1 + a], hue 0.02 of a turn = 7.2 deg).
  brightness: {uniform: [0.75, 1.25]}
  contrast: {uniform: [0.75, 1.25]}
  saturation: {uniform: [0.75, 1.25]}
  hue_deg: {uniform: [-7.2, 7.2]}
