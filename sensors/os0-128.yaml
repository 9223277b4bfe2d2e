# Ouster OS0-128 (Rev 6 datasheet): ultra-wide, 128 beams evenly over +45 .. -45 deg, 1024 columns
# at 10 Hz, 0.3-50 m, 0.35 deg divergence, beam origins 27.67 mm off the axis.
name: OS0-128 (nominal)
beams:
  count: 128
  altitude_top_deg: 45.0
  altitude_bottom_deg: -45.0
  azimuth_deg: [4.23, 1.41, -1.41, -4.23]
beam_origin_mm: 27.67
columns_per_frame: 1024
frame_rate_hz: 10
lidar_to_sensor_transform: [-1, 0, 0, 0,  0, -1, 0, 0,  0, 0, 1, 36.18,  0, 0, 0, 1]
range: {min_m: 0.3, max_m: 50.0, noise_sigma_m: 0.01, resolution_m: 0.001}
divergence: {fwhm_deg: 0.35, samples: 0}
