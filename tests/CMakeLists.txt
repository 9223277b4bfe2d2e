find_package(GTest REQUIRED)
include(GoogleTest)

# trellis_add_test(NAME SOURCES... LIBS...): one GoogleTest executable per concept.
# TRELLIS_BINARY names the CLI when it is built (empty under TRELLIS_SEGMENTER_ONLY; tests that
# run it skip then).
function(trellis_add_test name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} GTest::gtest_main trellis_warnings)
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_FUNCTION_LIST_DIR})
  if(TARGET trellis)
    set(binary "$<TARGET_FILE:trellis>")
  else()
    set(binary "")
  endif()
  target_compile_definitions(${name} PRIVATE TRELLIS_SOURCE_DIR="${PROJECT_SOURCE_DIR}" TRELLIS_BINARY="${binary}")
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60)
endfunction()

add_subdirectory(segmenter)
add_subdirectory(evaluation)
add_subdirectory(io)
add_subdirectory(core)
# Every reader of user files replayed over its fuzz seeds and kept crash inputs (tests/fuzz).
add_subdirectory(fuzz)

trellis_add_test(test_sensor SOURCES test_sensor.cpp LIBS trellis_sensor)
# segmentDataset on folders it writes itself; with the CLI built, also on generated datasets.
trellis_add_test(test_segment_run SOURCES test_segment_run.cpp LIBS trellis_segment_run trellis_io trellis_sensor)
if(TARGET trellis)
  add_dependencies(test_segment_run trellis)
endif()

if(TRELLIS_SEGMENTER_ONLY)
  return()
endif()

trellis_add_test(test_scan SOURCES test_scan.cpp LIBS trellis_raycast)
trellis_add_test(test_scene SOURCES test_scene.cpp LIBS trellis_scene)
# Runs the built CLI; also links PCL's io to read what it wrote.
trellis_add_test(test_generate_cli SOURCES test_generate_cli.cpp LIBS trellis_io)
add_dependencies(test_generate_cli trellis)
trellis_add_test(test_dataset SOURCES test_dataset.cpp LIBS trellis_dataset)
# A dataset folder never mixes runs: ownership, lock, verify, merge, listing, full disk (CLI).
trellis_add_test(test_dataset_folder_cli SOURCES test_dataset_folder_cli.cpp LIBS trellis_io)
add_dependencies(test_dataset_folder_cli trellis)
trellis_add_test(test_scene_authoring SOURCES test_scene_authoring.cpp LIBS trellis_raycast)
trellis_add_test(test_render SOURCES test_render.cpp LIBS trellis_render)
trellis_add_test(test_realism SOURCES test_realism.cpp LIBS trellis_realism)
# `trellis realism` on a generated dataset.
trellis_add_test(test_realism_cli SOURCES test_realism_cli.cpp LIBS trellis_core)
add_dependencies(test_realism_cli trellis)
trellis_add_test(test_scene_builders SOURCES test_scene_builders.cpp LIBS trellis_raycast)
trellis_add_test(test_scene_cli SOURCES test_scene_cli.cpp LIBS trellis_core)
add_dependencies(test_scene_cli trellis)
# `trellis segment` (and evaluate) from the CLI on generated and authors'-layout clouds.
trellis_add_test(test_segment_cli SOURCES test_segment_cli.cpp LIBS trellis_io)
add_dependencies(test_segment_cli trellis)
# The manifest pose, SemanticKITTI layout and Ouster metadata of generated datasets.
trellis_add_test(test_pose_cli SOURCES test_pose_cli.cpp LIBS trellis_io)
add_dependencies(test_pose_cli trellis)
trellis_add_test(OusterMetadataWriterTest SOURCES sensor/OusterMetadataWriterTest.cpp LIBS trellis_sensor)
add_dependencies(OusterMetadataWriterTest trellis)
trellis_add_test(test_kitti_cli SOURCES test_kitti_cli.cpp LIBS trellis_io)
add_dependencies(test_kitti_cli trellis)
trellis_add_test(test_export_cli SOURCES test_export_cli.cpp LIBS trellis_io)
add_dependencies(test_export_cli trellis)
trellis_add_test(test_cli_app SOURCES test_cli_app.cpp LIBS trellis_core)
add_dependencies(test_cli_app trellis)
