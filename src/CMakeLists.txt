# The generator, as one library per concept; data flows core -> sensor/scene -> raycast -> io -> cli.
add_library(trellis_core
  core/Types.cpp
  core/LabelledCloud.cpp
  core/Yaml.cpp)
target_include_directories(trellis_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_include_directories(trellis_core SYSTEM PUBLIC ${PCL_INCLUDE_DIRS})
target_link_libraries(trellis_core PUBLIC Eigen3::Eigen yaml-cpp ${PCL_COMMON_LIBRARIES}
  PRIVATE trellis_warnings)

add_library(trellis_sensor
  sensor/SensorSpec.cpp
  sensor/SensorFile.cpp
  sensor/BeamTable.cpp)
target_link_libraries(trellis_sensor PUBLIC trellis_core PRIVATE trellis_warnings)

find_package(assimp REQUIRED)
find_package(urdfdom REQUIRED)
add_library(trellis_scene
  scene/Scene.cpp
  scene/Builders.cpp
  scene/Profiles.cpp
  scene/Truss.cpp
  scene/TreeMesh.cpp
  scene/MeshFile.cpp
  scene/SensorPlacement.cpp
  scene/Param.cpp
  scene/SceneTemplate.cpp
  scene/SceneReading.cpp
  scene/GroundObject.cpp
  scene/HeightGrid.cpp
  scene/BoxObjects.cpp
  scene/LatticeObject.cpp
  scene/TrussObject.cpp
  scene/PlacedObjects.cpp
  scene/UrdfMount.cpp
  scene/SceneExport.cpp
  scene/Primitives.cpp
  scene/SceneFile.cpp)
target_link_libraries(trellis_scene PUBLIC trellis_core PRIVATE assimp::assimp ${urdfdom_LIBRARIES} trellis_warnings)
target_include_directories(trellis_scene SYSTEM PRIVATE ${urdfdom_INCLUDE_DIRS})

add_library(trellis_raycast
  raycast/EmbreeScene.cpp
  raycast/Scanner.cpp
  raycast/RayFloor.cpp)
target_link_libraries(trellis_raycast PUBLIC trellis_scene trellis_sensor embree TBB::tbb
  PRIVATE trellis_warnings)

add_library(trellis_io
  io/PcdFile.cpp
  io/AtomicFile.cpp
  io/CloudReader.cpp
  io/RgbImage.cpp)
find_package(PNG REQUIRED)
target_link_libraries(trellis_io PUBLIC trellis_core ${PCL_IO_LIBRARIES} PRIVATE PNG::PNG trellis_warnings)

find_package(OpenSSL REQUIRED)
add_library(trellis_dataset
  dataset/CloudFactory.cpp
  dataset/DatasetRun.cpp
  dataset/KittiFiles.cpp
  dataset/Manifest.cpp
  dataset/PaperCut.cpp
  dataset/Previews.cpp
  dataset/Sha256.cpp)
target_link_libraries(trellis_dataset PUBLIC trellis_core trellis_io trellis_raycast PRIVATE OpenSSL::Crypto trellis_warnings)

add_executable(trellis
  cli/main.cpp
  cli/GenerateCommand.cpp
  cli/GenerateRun.cpp
  cli/SegmentCommand.cpp
  cli/EvaluateCommand.cpp
  cli/BenchCommand.cpp
  cli/SceneCommand.cpp
  cli/DatasetCommand.cpp)
target_link_libraries(trellis PRIVATE trellis_raycast trellis_io trellis_dataset trellis_segmenter trellis_evaluation
  CLI11::CLI11 TBB::tbb trellis_warnings)
target_compile_definitions(trellis PRIVATE TRELLIS_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  TRELLIS_VERSION="${PROJECT_VERSION}")
