# Velodyne VLP-16 (Puck datasheet): 16 lasers at 2 deg steps over +15 .. -15 deg (rows sorted top
# to bottom), 0.2 deg horizontal resolution at 10 Hz (1800 columns), 100 m, +-3 cm accuracy.
# Its lasers fire from the axis as modelled here (no beam-origin ring, no azimuth stagger).
name: Velodyne VLP-16
beams:
  count: 16
  altitude_top_deg: 15.0
  altitude_bottom_deg: -15.0
  azimuth_deg: [0.0]
beam_origin_mm: 0
columns_per_frame: 1800
frame_rate_hz: 10
range: {min_m: 0.5, max_m: 100.0, noise_sigma_m: 0.015, resolution_m: 0.002}
divergence: {fwhm_deg: 0.17, samples: 0}
intensity: {signal_at_1m: 25500, signal_max: 255}
