# sensors/os1-128-street.yaml with the realistic effects on (sensors/README.md, "Realistic
# effects"): the beam's footprint (divergence sub-rays merged into one pulse), signal-limited
# range noise and the weak-return threshold. The three numbers that are not the vendor's
# (signal_noise_at_10m_m, signal_noise_exponent, merge_distance_m, min_signal) were fitted in two passes against the real
# frames of ../shared/reference/real-os1 with tools/realism-street.sh; README "Realism" shows the
# residual differences.
name: OS1-128 (unit 122201000998, 1024x10, low-bandwidth, moving, realistic effects)
metadata: os1-128-122201000998.json
profile: RNG15_RFL8_NIR8
range:
  min_m: 0.8   # the OS1 datasheet's minimum range (the nearest real return, the carrier, is at 1.26 m)
  max_m: 250.0
  noise_sigma_m: 0.008
  resolution_m: 0.001
  signal_noise_at_10m_m: 0.0025
  signal_noise_exponent: 0.75
divergence:
  fwhm_deg: 0.18
  samples: 8
  footprint: true
  merge_distance_m: 0.3
dropout:
  min_signal: 2
# Near-IR in daylight, set from the real frames: sky pixels read a median 480, surfaces of
# reflectivity ~80 about 2400 (ambient = ambient_level x reflectivity has no skylight offset, so
# dark surfaces stay below the real ~560).
intensity:
  ambient_level: 3000
  sky_ambient: 480
motion:
  linear_velocity: [-0.7, 0, 0]
