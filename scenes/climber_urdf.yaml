# The paper's evaluation structure (as eval_reticular.yaml) climbed by a robot described in URDF
# (meshes/climber.urdf): the robot's base stands on a member's face, the sensor pose is that base
# pose composed with the URDF chain base_link -> lidar_link, the pan joint drawn over its whole
# range and the tilt joint within +-0.4 rad every cloud. The robot's body is in the scene: its
# hits are labelled robot (class 5), part = the link's rank among the URDF's link names (alphabetical).
name: climber_urdf
ground:
  type: plane
  size: [100, 100]
  reflectivity: 0.2
objects:
  - type: lattice
    class: structure
    position: [0, 0, 0.79]
    section: [0.2, 0.2]
    joints: true
    nodes:
      p1b: [-1.9, -2.1, -2.0]
      p1t: [-1.9, -2.1, 2.0]
      p2b: [1.9, -2.1, -2.0]
      p2t: [1.9, -2.1, 2.0]
      p3b: [1.9, 2.1, -2.0]
      p3t: [1.9, 2.1, 2.0]
      p4b: [-1.9, 2.1, -2.0]
      p4t: [-1.9, 2.1, 2.0]
      a1: [-1.9, -2.1, 1.9]
      a2: [1.9, -2.1, 1.9]
      a3: [1.9, 2.1, 1.9]
      a4: [-1.9, 2.1, 1.9]
    members:
      - {from: p1b, to: p1t}
      - {from: p2b, to: p2t}
      - {from: p3b, to: p3t}
      - {from: p4b, to: p4t}
      - {from: a1, to: a2}
      - {from: a2, to: a3}
      - {from: a3, to: a4}
      - {from: a4, to: a1}
  - type: trees
    species: {choice: [oak, pine]}
    count: 6
    distance: {uniform: [8, 25]}
sensor:
  placement: on_structure
  mount_height: 0.005
  end_margin: 0.15
  clearance: 0.0
  urdf:
    file: ../meshes/climber.urdf
    base_link: base_link
    lidar_link: lidar_link
    joints:
      pan: {uniform: [-3.14159, 3.14159]}
      tilt: {uniform: [-0.4, 0.4]}
