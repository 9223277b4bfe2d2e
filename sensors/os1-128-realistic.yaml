# sensors/os1-128.yaml with the realistic effects on, at the values fitted on the real OS1-128
# frames (sensors/os1-128-street-realistic.yaml, README "Realism"): signal-limited range noise,
# the beam footprint (8 divergence sub-rays merged into one pulse) and the weak-return threshold.
# It is how the segmenter figures "with the realistic model" are made (README).
name: OS1-128 (nominal, realistic effects)
beams:
  count: 128
  altitude_top_deg: 22.5
  altitude_bottom_deg: -22.5
  azimuth_deg: [4.25, 1.42, -1.42, -4.25]
beam_origin_mm: 15.806
columns_per_frame: 512
frame_rate_hz: 10
lidar_to_sensor_transform: [-1, 0, 0, 0,
                            0, -1, 0, 0,
                            0, 0, 1, 36.18,
                            0, 0, 0, 1]
range:
  min_m: 0.8
  max_m: 30.0
  noise_sigma_m: 0.008
  resolution_m: 0.001
  signal_noise_at_10m_m: 0.0025
  signal_noise_exponent: 0.75
divergence:
  fwhm_deg: 0.18
  samples: 8
  footprint: true
  merge_distance_m: 0.3
intensity:
  signal_at_1m: 200000
  signal_max: 65535
  ambient_level: 300
  sky_ambient: 50
dropout:
  random_probability: 0.0
  grazing_start_deg: 0
  min_signal: 2
