# One real Ouster OS1-128's calibration (FW 2.0): the vendor metadata file beside this one is the
# unit's own, unchanged (altitudes span 42.4 deg, not the nominal 45). It was recorded in
# 2048x10 mode; here the unit runs at 512 columns, so pixel shifts are derived for 512.
name: OS1-128 (calibrated unit 992008000494, 512x10)
metadata: os1-128-calibrated.json
columns_per_frame: 512
range:
  min_m: 0.8
  max_m: 30.0
  noise_sigma_m: 0.008
  resolution_m: 0.001
divergence:
  fwhm_deg: 0.18
  samples: 0
