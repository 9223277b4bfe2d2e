# The Python package `trellis`: a pybind11 module (`trellis._trellis`, bindings/) over the C++
# libraries and the pure-Python package around it (trellis/). The build tree holds an importable
# copy in build/python (PYTHONPATH=build/python); `cmake --install` puts it in site-packages.
pybind11_add_module(trellis_python MODULE NO_EXTRAS
  bindings/Module.cpp
  bindings/CloudArrays.cpp
  bindings/ReadBindings.cpp
  bindings/GeneratorBinding.cpp
  bindings/SegmentBindings.cpp)
target_link_libraries(trellis_python PRIVATE trellis_dataset trellis_raycast trellis_io trellis_sensor
  trellis_segmenter trellis_segment_run trellis_evaluation trellis_warnings)
target_compile_definitions(trellis_python PRIVATE TRELLIS_VERSION="${PROJECT_VERSION}")
# Its headers are included as "trellis/python/X.hpp", as every library's are.
file(CREATE_LINK ${CMAKE_CURRENT_SOURCE_DIR}/bindings ${TRELLIS_INCLUDE_ROOT}/trellis/python SYMBOLIC)

set(TRELLIS_PYTHON_BUILD_DIR ${PROJECT_BINARY_DIR}/python)
set(package_dir ${TRELLIS_PYTHON_BUILD_DIR}/trellis)
set_target_properties(trellis_python PROPERTIES OUTPUT_NAME _trellis LIBRARY_OUTPUT_DIRECTORY ${package_dir})

# The pure-Python files are linked, not copied, so an edit needs no rebuild; the bundled sensors
# and segmenter configs go with the package (trellis.bundled_file).
file(MAKE_DIRECTORY ${package_dir}/data)
file(GLOB package_sources RELATIVE ${CMAKE_CURRENT_SOURCE_DIR}/trellis CONFIGURE_DEPENDS trellis/*.py)
foreach(source ${package_sources})
  file(CREATE_LINK ${CMAKE_CURRENT_SOURCE_DIR}/trellis/${source} ${package_dir}/${source} SYMBOLIC)
endforeach()
file(CREATE_LINK ${PROJECT_SOURCE_DIR}/sensors ${package_dir}/data/sensors SYMBOLIC)
file(CREATE_LINK ${PROJECT_SOURCE_DIR}/segmenter/configs ${package_dir}/data/configs SYMBOLIC)

# Installed where Debian's Python looks for site packages under the prefix.
set(TRELLIS_PYTHON_INSTALL_DIR "lib/python${Python3_VERSION_MAJOR}.${Python3_VERSION_MINOR}/dist-packages"
    CACHE STRING "Where `cmake --install` puts the trellis package, relative to the prefix")
install(TARGETS trellis_python LIBRARY DESTINATION ${TRELLIS_PYTHON_INSTALL_DIR}/trellis)
install(DIRECTORY trellis/ DESTINATION ${TRELLIS_PYTHON_INSTALL_DIR}/trellis FILES_MATCHING PATTERN "*.py")
install(DIRECTORY ${PROJECT_SOURCE_DIR}/sensors/ DESTINATION ${TRELLIS_PYTHON_INSTALL_DIR}/trellis/data/sensors
        PATTERN "README.md" EXCLUDE)
install(DIRECTORY ${PROJECT_SOURCE_DIR}/segmenter/configs/ DESTINATION ${TRELLIS_PYTHON_INSTALL_DIR}/trellis/data/configs)

if(TRELLIS_BUILD_TESTS)
  # pytest over the build tree's package; the tests run the CLI to compare with it.
  add_test(NAME python_pytest
           COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/tests)
  set_tests_properties(python_pytest PROPERTIES
    ENVIRONMENT "PYTHONPATH=${TRELLIS_PYTHON_BUILD_DIR};TRELLIS_BINARY=$<TARGET_FILE:trellis>;TRELLIS_SOURCE_DIR=${PROJECT_SOURCE_DIR};TRELLIS_BUILD_DIR=${PROJECT_BINARY_DIR};TRELLIS_CMAKE=${CMAKE_COMMAND};TRELLIS_PYTHON_INSTALL_DIR=${TRELLIS_PYTHON_INSTALL_DIR};PYTHONDONTWRITEBYTECODE=1"
    TIMEOUT 600)
endif()
