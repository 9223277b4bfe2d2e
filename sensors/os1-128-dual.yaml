# sensors/os1-128-realistic.yaml with Ouster's dual-return profile RNG19_RFL8_SIG16_NIR16_DUAL:
# each pixel reports the two strongest peaks of its pulse's footprint, the strongest as the first
# return (clouds/NNNNNN.pcd, byte for byte os1-128-realistic.yaml's clouds) and the second
# strongest, at least one pulse length (merge_distance_m) away, as the second return
# (clouds2/NNNNNN.pcd), as ouster-ros publishes points and points2. Second returns appear where
# a footprint straddles two surfaces: the edges of thin members and what lies behind them.
name: OS1-128 (nominal, realistic effects, dual return)
profile: RNG19_RFL8_SIG16_NIR16_DUAL
return_order: STRONGEST_TO_WEAKEST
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
