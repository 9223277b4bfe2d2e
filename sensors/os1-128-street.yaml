# The real OS1-128 of ../shared/reference/real-os1 (serial 122201000998, FW 2.3.0), as Trellis
# models it today (ideal measurement model), for comparing like with like against those frames
# (`tools/realism-street.sh`, README "Realism"). The beam table is the unit's own metadata
# (os1-128-122201000998.json, unchanged, from the Ouster SDK's public test data), run in its
# 1024x10 mode with its low-bandwidth profile RNG15_RFL8_NIR8 (8 mm range steps, 8-bit near-IR,
# no signal field); the recording's carrier moved at ~0.7 m/s towards -x of the sensor frame.
name: OS1-128 (unit 122201000998, 1024x10, low-bandwidth, moving)
metadata: os1-128-122201000998.json
profile: RNG15_RFL8_NIR8
range:
  min_m: 0.8   # the OS1 datasheet's minimum range (the nearest real return, the carrier, is at 1.26 m)
  # The real frames hold returns to ~247 m; the encodable maximum of the profile is 262.136 m.
  max_m: 250.0
  noise_sigma_m: 0.008
  resolution_m: 0.001
# Near-IR in daylight, set from the real frames: sky pixels read a median 480, surfaces of
# reflectivity ~80 about 2400 (ambient = ambient_level x reflectivity has no skylight offset, so
# dark surfaces stay below the real ~560).
intensity:
  ambient_level: 3000
  sky_ambient: 480
motion:
  linear_velocity: [-0.7, 0, 0]
