cmake_minimum_required(VERSION 3.22)
# C is declared too: PCL's VTK dependency asks for MPI::MPI_C at generate time on Debian 12.
project(trellis VERSION 0.1.0 LANGUAGES C CXX)

option(TRELLIS_BUILD_TESTS "Build the GoogleTest suite" ON)
option(TRELLIS_WARNINGS_AS_ERRORS "Treat compiler warnings as errors" OFF)
# The segmenter and the evaluator (with core, sensor and io, and their tests) without the
# generator and the CLI: no Embree, assimp, urdfdom, OpenSSL or CLI11 needed.
option(TRELLIS_SEGMENTER_ONLY "Build only the segmenter and the evaluator" OFF)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

# What every part needs; each library's own dependencies are found beside it (src/CMakeLists.txt).
find_package(Eigen3 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)
find_package(TBB REQUIRED)
find_package(PCL 1.13 REQUIRED COMPONENTS common io kdtree search features filters segmentation sample_consensus)
# Debian's FLANN headers call LZ4 inline but its CMake target does not link it.
find_library(LZ4_LIBRARY lz4 REQUIRED)
list(APPEND PCL_KDTREE_LIBRARIES ${LZ4_LIBRARY})
list(APPEND PCL_SEARCH_LIBRARIES ${LZ4_LIBRARY})

# Strict warnings for our own targets only (third-party headers are included as SYSTEM).
add_library(trellis_warnings INTERFACE)
target_compile_options(trellis_warnings INTERFACE -Wall -Wextra -Wpedantic -Wconversion -Wshadow
  $<$<BOOL:${TRELLIS_WARNINGS_AS_ERRORS}>:-Werror>)

# One include root with a project prefix: every header is included as "trellis/<library>/X.hpp".
# The libraries stay where the layout puts them (src/<library>, segmenter/); the build tree links
# them under include/trellis/.
set(TRELLIS_INCLUDE_ROOT ${PROJECT_BINARY_DIR}/include)
file(MAKE_DIRECTORY ${TRELLIS_INCLUDE_ROOT}/trellis)
foreach(library core sensor scene raycast io picture dataset bench render realism cli)
  file(CREATE_LINK ${PROJECT_SOURCE_DIR}/src/${library} ${TRELLIS_INCLUDE_ROOT}/trellis/${library} SYMBOLIC)
endforeach()
file(CREATE_LINK ${PROJECT_SOURCE_DIR}/segmenter ${TRELLIS_INCLUDE_ROOT}/trellis/segmenter SYMBOLIC)
add_library(trellis_headers INTERFACE)
target_include_directories(trellis_headers INTERFACE ${TRELLIS_INCLUDE_ROOT})

# The Python package (src/python/): on when pybind11 and Python's headers are found. Debian's
# /usr/bin/python3 is preferred (it has python3-numpy and python3-torch), not whichever python3
# is first on PATH.
if(NOT TRELLIS_SEGMENTER_ONLY)
  if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
    set(Python3_EXECUTABLE /usr/bin/python3)
  endif()
  find_package(Python3 COMPONENTS Interpreter Development.Module)
  if(Python3_FOUND)
    find_package(pybind11 CONFIG QUIET)
  endif()
endif()
if(Python3_FOUND AND pybind11_FOUND)
  set(trellis_python_default ON)
else()
  set(trellis_python_default OFF)
endif()
option(TRELLIS_PYTHON "Build the Python package (needs python3-dev and pybind11-dev)" ${trellis_python_default})
if(TRELLIS_PYTHON)
  if(NOT (Python3_FOUND AND pybind11_FOUND) OR TRELLIS_SEGMENTER_ONLY)
    message(FATAL_ERROR "TRELLIS_PYTHON=ON needs python3-dev and pybind11-dev (tools/install-deps.sh) "
                        "and the generator (TRELLIS_SEGMENTER_ONLY=OFF)")
  endif()
  # The extension module links the static libraries into a shared object.
  set(CMAKE_POSITION_INDEPENDENT_CODE ON)
endif()

add_subdirectory(src)
add_subdirectory(segmenter)

if(TRELLIS_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()

if(TRELLIS_PYTHON)
  add_subdirectory(src/python)
endif()
