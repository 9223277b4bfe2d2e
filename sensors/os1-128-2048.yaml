# Ouster OS1-128 nominal at 2048 columns per frame (the firmware's 2048x10 mode): os1-128.yaml with
# only columns_per_frame changed; the segmenter takes its grid from the dataset, so this is how
# its figures at other column counts are measured (tools/bench-segment-goals.sh, README).
# Ouster OS1-128, nominal (the product card): 128 beams spread evenly over +22.5 .. -22.5 deg,
# 512 columns at 10 Hz, 0.8-30 m, Gaussian range noise sigma 8 mm. Mechanical facts from the
# vendor's documentation: beam origins 15.806 mm off the rotation axis, azimuth offsets repeating
# every 4 beams, sensor frame = lidar frame turned 180 deg about z and raised 36.18 mm.
name: OS1-128 (nominal, 2048 columns)
beams:
  count: 128
  altitude_top_deg: 22.5
  altitude_bottom_deg: -22.5
  azimuth_deg: [4.25, 1.42, -1.42, -4.25]
beam_origin_mm: 15.806
columns_per_frame: 2048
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
divergence:
  fwhm_deg: 0.18
  samples: 0
intensity:
  signal_at_1m: 200000
  signal_max: 65535
  ambient_level: 300
  sky_ambient: 50
dropout:
  random_probability: 0.0
  grazing_start_deg: 0
  min_signal: 0
