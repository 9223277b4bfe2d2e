# An urban street like the one of the real OS1-128 frames in ../shared/reference/real-os1 (README
# there): facades 12 m and 15.5 m either side of the street along x (measured on the frames: wall faces at y = -12 and y = +15.5 in the sensor frame), a cross street at x ~ +23 m,
# parked cars along both kerbs, street trees and poles on the pavements, the sensor 1.9 m above the
# road looking along the street, and a box behind it standing for the recording's carrier (real
# returns at x ~ -1.1 m, z ~ -0.45 m in the sensor frame). Cars, trees and poles are drawn afresh
# per cloud. The motion (~0.7 m/s) is the sensor file's (sensors/os1-128-street.yaml: motion).
name: street_os1
ground:
  type: plane
  size: [160, 160]
  reflectivity: 0.08          # asphalt (fitted: real ground reflectivity median 4)
objects:
  # Pavements: 15 cm kerbs, 3 m wide, in front of each facade row.
  - {type: box, class: ground, size: [160, 3.0, 0.15], position: [0, 14.0, 0.075], reflectivity: 0.12}
  - {type: box, class: ground, size: [160, 3.0, 0.15], position: [0, -10.5, 0.075], reflectivity: 0.12}
  # Facades (class other), broken by the cross street (x from +18 to +28). Reflectivities here
  # and below are set so that the reflectivity field matches the real frames' (p50 ~9 at 10-20 m).
  - {type: box, class: other, size: [78, 4, 16], position: [-21, 17.5, 8], reflectivity: 0.15}
  - {type: box, class: other, size: [50, 4, 16], position: [53, 17.5, 8], reflectivity: 0.15}
  - {type: box, class: other, size: [78, 4, 18], position: [-21, -14, 9], reflectivity: 0.15}
  - {type: box, class: other, size: [50, 4, 18], position: [53, -14, 9], reflectivity: 0.15}
  # Parked cars as boxes along both kerbs.
  - type: parallelepipeds
    class: other
    count: {uniform: [5, 8]}
    size: [{uniform: [3.8, 4.8]}, {uniform: [1.7, 1.9]}, {uniform: [1.4, 1.6]}]
    position: [{uniform: [-40, 40]}, {uniform: [10.3, 10.7]}, 0]
    rotation: rpy
    on_ground: true
    no_overlap: true
    reflectivity: 0.2
  - type: parallelepipeds
    class: other
    count: {uniform: [5, 8]}
    size: [{uniform: [3.8, 4.8]}, {uniform: [1.7, 1.9]}, {uniform: [1.4, 1.6]}]
    position: [{uniform: [-40, 40]}, {uniform: [-8.2, -7.8]}, 0]
    rotation: rpy
    on_ground: true
    no_overlap: true
    reflectivity: 0.2
  # Street trees on both pavements.
  - type: trees
    species: oak
    count: {uniform: [3, 5]}
    position: [{uniform: [-40, 40]}, {uniform: [12.8, 13.5]}, 0]
    scale: [{uniform: [0.5, 0.7]}, {uniform: [0.5, 0.7]}, {uniform: [0.8, 1.1]}]
  - type: trees
    species: oak
    count: {uniform: [3, 5]}
    position: [{uniform: [-40, 40]}, {uniform: [-10.2, -9.5]}, 0]
    scale: [{uniform: [0.5, 0.7]}, {uniform: [0.5, 0.7]}, {uniform: [0.8, 1.1]}]
  # Lamp and sign poles: 0.12 m round tubes, 4-8 m tall.
  - type: lattice
    class: other
    profile: {type: round_tube, size: [0.12, 0.12], thickness: 0.004}
    reflectivity: 0.4
    members:
      - {from: [-30, 12.3, 0], to: [-30, 12.3, 8]}
      - {from: [-6, 12.3, 0], to: [-6, 12.3, 8]}
      - {from: [9, 12.3, 0], to: [9, 12.3, 4]}
      - {from: [17, 12.3, 0], to: [17, 12.3, 8]}
      - {from: [-18, -9.3, 0], to: [-18, -9.3, 8]}
      - {from: [4, -9.3, 0], to: [4, -9.3, 4]}
      - {from: [16, -9.3, 0], to: [16, -9.3, 8]}
      - {from: [30, -9.3, 0], to: [30, -9.3, 8]}
  # The carrier behind the sensor.
  - {type: box, class: other, size: [0.3, 0.5, 0.2], position: [-1.15, 0, 1.35], reflectivity: 0.1}
sensor:
  region: {min: [0, 0, 1.9], max: [0, 0, 1.9]}
  rotation: fixed
  rotation_deg: [0, 0, 0]
  clearance: 0.1
