# The successor papers' orthogonal truss (ARCHITECTURE.md, "Scenes"): 2 x 2 x 3 cubic cells, node length 2.0 m,
# square bars 0.15 m wide, a joint cube of the bar width at every node (36 joints, 75 bars, each
# with its own instance id; part ids 1 vertical, 2 horizontal, 4 joint). The other published
# variants are node_length/bar_width 1.5/0.10 and 1.0/0.05 (see truss_crossed.yaml for drawing
# one per cloud). Procedural and mesh-file trees around it; the sensor anywhere in and around the truss, any orientation.
name: truss_orthogonal
ground:
  type: plane
  size: [100, 100]
  reflectivity: 0.2
objects:
  - type: truss
    style: orthogonal
    cells: [2, 2, 3]
    node_length: 2.0
    bar_width: 0.15
    position: [0, 0, 0.075]
  - type: trees
    species: {choice: [oak, pine]}
    count: 6
    distance: {uniform: [8, 30]}
    scale: [{uniform: [0.8, 1.3]}, {uniform: [0.8, 1.3]}, {uniform: [0.8, 1.5]}]
  # Trees from a mesh file too (made by tools/make-tree-meshes.sh), loaded once through assimp.
  - type: trees
    mesh: ../meshes/pine.ply
    count: 3
    distance: {uniform: [10, 30]}
  - type: mesh
    file: ../meshes/oak.ply
    class: tree
    position: [-14, 9, 0]
    rotation_deg: [0, 0, 30]
    scale: [1.2, 1.2, 1.4]
    on_ground: true
    solid: true
sensor:
  region: {min: [-3, -3, 0.5], max: [3, 3, 6.5]}
  rotation: uniform
  clearance: 0.1
