# Fuzz targets for every reader of user files (tests/fuzz/README.md). Each target is built twice:
# as replay_X, a plain executable that the suite runs over the seeds and the kept crash inputs
# (regressions/X), and, with TRELLIS_FUZZ=ON (clang, tools/fuzz.sh), as fuzz_X linked with libFuzzer.
option(TRELLIS_FUZZ "Also build the libFuzzer targets (needs clang; see tools/fuzz.sh)" OFF)

set(TRELLIS_FUZZ_DIR ${CMAKE_CURRENT_SOURCE_DIR})
# trellis_add_fuzz_target(NAME SOURCE LIBS... SEEDS seed files or folders...)
function(trellis_add_fuzz_target name source)
  cmake_parse_arguments(ARG "" "" "LIBS;SEEDS" ${ARGN})
  foreach(kind replay fuzz)
    if(kind STREQUAL "fuzz" AND NOT TRELLIS_FUZZ)
      continue()
    endif()
    add_executable(${kind}_${name} ${source})
    target_link_libraries(${kind}_${name} PRIVATE ${ARG_LIBS} trellis_warnings)
    target_compile_definitions(${kind}_${name} PRIVATE TRELLIS_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  endforeach()
  target_sources(replay_${name} PRIVATE ${TRELLIS_FUZZ_DIR}/Replay.cpp)
  if(TRELLIS_FUZZ)
    target_compile_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
    target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
  endif()
  # The seeds tools/fuzz.sh starts from, for the script to read back.
  file(WRITE ${CMAKE_BINARY_DIR}/fuzz-seeds/${name}.txt "")
  foreach(seed ${ARG_SEEDS})
    file(APPEND ${CMAKE_BINARY_DIR}/fuzz-seeds/${name}.txt "${seed}\n")
  endforeach()
  add_test(NAME fuzz_replay_${name}
           COMMAND replay_${name} ${ARG_SEEDS} ${TRELLIS_FUZZ_DIR}/regressions/${name})
endfunction()

set(root ${PROJECT_SOURCE_DIR})
trellis_add_fuzz_target(sensor FuzzSensor.cpp LIBS trellis_sensor
  SEEDS ${root}/sensors ${TRELLIS_FUZZ_DIR}/seeds/ouster)
trellis_add_fuzz_target(pcd FuzzPcd.cpp LIBS trellis_io SEEDS ${TRELLIS_FUZZ_DIR}/seeds/pcd)
trellis_add_fuzz_target(manifest FuzzManifest.cpp LIBS trellis_io SEEDS ${TRELLIS_FUZZ_DIR}/seeds/manifest)
trellis_add_fuzz_target(segmenter_config FuzzSegmenterConfig.cpp LIBS trellis_segmenter
  SEEDS ${root}/segmenter/configs)
if(NOT TRELLIS_SEGMENTER_ONLY)
  file(GLOB scene_seeds ${root}/scenes/*.yaml)
  trellis_add_fuzz_target(scene FuzzScene.cpp LIBS trellis_scene SEEDS ${scene_seeds})
endif()
