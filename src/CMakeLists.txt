# The generator, as one library per concept; data flows core -> sensor/scene -> raycast -> io -> cli
# (ARCHITECTURE.md). core, sensor and io are shared with the segmenter and the evaluator, and are
# all that TRELLIS_SEGMENTER_ONLY builds of this folder.
add_library(trellis_core
  core/Types.cpp
  core/LabelledCloud.cpp
  core/Percentile.cpp
  core/Yaml.cpp)
target_include_directories(trellis_core SYSTEM PUBLIC ${PCL_INCLUDE_DIRS})
target_link_libraries(trellis_core PUBLIC trellis_headers Eigen3::Eigen yaml-cpp ${PCL_COMMON_LIBRARIES}
  PRIVATE trellis_warnings)

add_library(trellis_sensor
  sensor/SensorSpec.cpp
  sensor/SensorFile.cpp
  sensor/BeamTable.cpp
  sensor/PointFrame.cpp
  sensor/ScanGeometryOf.cpp
  sensor/OusterMetadataWriter.cpp)

# One module per on-disk contract (dataset folder, manifest, prediction folder, JSON), readers
# beside writers.
add_library(trellis_io
  io/PcdFile.cpp
  io/AtomicFile.cpp
  io/RawPcd.cpp
  io/CloudReader.cpp
  io/Json.cpp
  io/DatasetFolder.cpp
  io/Manifest.cpp
  io/PredictionFolder.cpp
  io/PlyFile.cpp)
target_link_libraries(trellis_io PUBLIC trellis_core ${PCL_IO_LIBRARIES} PRIVATE trellis_warnings)
# The sensor writes its Ouster metadata JSON through io's one JSON writer.
target_link_libraries(trellis_sensor PUBLIC trellis_core PRIVATE trellis_io trellis_warnings)

# Pictures: RGB images of clouds (range images, bird's-eye views) and their PNG encoding, for the
# dataset previews, the evaluation report and scene renders.
add_library(trellis_picture picture/RgbImage.cpp picture/ClassColours.cpp picture/PixelFont.cpp picture/Legend.cpp)
find_package(PNG REQUIRED)
target_link_libraries(trellis_picture PUBLIC trellis_core PRIVATE PNG::PNG trellis_warnings)

if(TRELLIS_SEGMENTER_ONLY)
  return()
endif()

find_package(embree 3 REQUIRED)
find_package(CLI11 REQUIRED)

find_package(assimp REQUIRED)
find_package(urdfdom REQUIRED)
# urdfdom reports through console_bridge; UrdfMount captures those messages.
find_package(console_bridge REQUIRED)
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
  scene/FamilyObjects.cpp
  scene/FrameObject.cpp
  scene/PlacementRules.cpp
  scene/TrussObject.cpp
  scene/PlacedObjects.cpp
  scene/UrdfMount.cpp
  scene/SceneExport.cpp
  scene/Primitives.cpp
  scene/SceneFile.cpp)
target_link_libraries(trellis_scene PUBLIC trellis_core PRIVATE assimp::assimp ${urdfdom_LIBRARIES} console_bridge::console_bridge trellis_warnings)
target_include_directories(trellis_scene SYSTEM PRIVATE ${urdfdom_INCLUDE_DIRS})

add_library(trellis_raycast
  raycast/EmbreeScene.cpp
  raycast/Scanner.cpp
  raycast/ScanOptionNames.cpp)
target_link_libraries(trellis_raycast PUBLIC trellis_scene trellis_sensor embree TBB::tbb
  PRIVATE trellis_warnings)

# Benchmark code (`trellis bench`), kept out of the production libraries.
add_library(trellis_bench bench/RayFloor.cpp)
target_link_libraries(trellis_bench PUBLIC trellis_raycast PRIVATE trellis_warnings)

find_package(OpenSSL REQUIRED)
add_library(trellis_dataset
  dataset/CloudFactory.cpp
  dataset/DatasetRun.cpp
  dataset/FolderLock.cpp
  dataset/KittiFiles.cpp
  dataset/PaperCut.cpp
  dataset/DatasetSensor.cpp
  dataset/ScanPixels.cpp
  dataset/Previews.cpp
  dataset/Sha256.cpp)
target_link_libraries(trellis_dataset PUBLIC trellis_core trellis_io trellis_picture trellis_raycast PRIVATE OpenSSL::Crypto trellis_warnings)

add_executable(trellis
  cli/main.cpp
  cli/AppSetup.cpp
  cli/GenerateCommand.cpp
  cli/GenerateRun.cpp
  cli/SegmentCommand.cpp
  cli/EvaluateCommand.cpp
  cli/BenchCommand.cpp
  cli/SceneCommand.cpp
  cli/DatasetCommand.cpp
  cli/ExportCommand.cpp)
target_link_libraries(trellis PRIVATE trellis_raycast trellis_bench trellis_io trellis_dataset trellis_segmenter
  trellis_segment_run trellis_evaluation CLI11::CLI11 TBB::tbb trellis_warnings)
target_compile_definitions(trellis PRIVATE TRELLIS_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  TRELLIS_VERSION="${PROJECT_VERSION}")

# Pictures of drawn scenes (`trellis scene render`), ray cast through the scanner's Embree scene.
add_library(trellis_render
  render/SceneRender.cpp)
target_link_libraries(trellis_render PUBLIC trellis_raycast trellis_picture PRIVATE trellis_warnings)
target_link_libraries(trellis PRIVATE trellis_render)

# Measurement statistics of real and simulated organized scans side by side (`trellis realism`).
add_library(trellis_realism
  realism/ScanImage.cpp
  realism/RealismStats.cpp
  realism/RealismPlots.cpp)
target_link_libraries(trellis_realism PUBLIC trellis_io PRIVATE trellis_picture trellis_warnings)
target_sources(trellis PRIVATE cli/RealismCommand.cpp)
target_link_libraries(trellis PRIVATE trellis_realism)
