# Ouster OS1-64 (Rev 6 datasheet): 64 beams evenly over +22.5 .. -22.5 deg, 1024 columns at 10 Hz,
# 0.5-120 m, 0.18 deg divergence. Azimuth offsets and beam-origin ring as the OS1 optics.
name: OS1-64 (nominal)
beams:
  count: 64
  altitude_top_deg: 22.5
  altitude_bottom_deg: -22.5
  azimuth_deg: [3.1, 1.05, -1.05, -3.1]
beam_origin_mm: 15.806
columns_per_frame: 1024
frame_rate_hz: 10
lidar_to_sensor_transform: [-1, 0, 0, 0,  0, -1, 0, 0,  0, 0, 1, 36.18,  0, 0, 0, 1]
range: {min_m: 0.5, max_m: 120.0, noise_sigma_m: 0.01, resolution_m: 0.001}
divergence: {fwhm_deg: 0.18, samples: 0}
