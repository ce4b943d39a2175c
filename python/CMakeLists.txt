# The `mjnav` Python package (docs/PYTHON.md): a pybind11 extension over the libraries without
# torch, built into build/python/mjnav/ beside the package's Python files, so that
# PYTHONPATH=build/python /usr/bin/python3 -c 'import mjnav' works from the build tree.
# Debian's Python: /usr/bin/python3 (another python3 earlier on PATH lacks Debian's numpy).
set(Python3_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "the Python the package is built for")
find_package(Python3 REQUIRED COMPONENTS Interpreter Development)
find_package(pybind11 2.6 REQUIRED CONFIG)

# A shared module links these static libraries: their objects must be position independent.
set_target_properties(mjnav_core mjnav_scenes mjnav_dataset mjnav_benchmark mjnav_results
                      PROPERTIES POSITION_INDEPENDENT_CODE ON)

pybind11_add_module(mjnav_python
  mjnav_module.cpp
  error_binding.cpp
  dataset_binding.cpp
  split_binding.cpp
  bench_binding.cpp
  env_binding.cpp
  env_columns.cpp
)
set(MJNAV_PYTHON_DIR ${CMAKE_BINARY_DIR}/python/mjnav)
set_target_properties(mjnav_python PROPERTIES OUTPUT_NAME _mjnav LIBRARY_OUTPUT_DIRECTORY ${MJNAV_PYTHON_DIR})
target_include_directories(mjnav_python PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(mjnav_python PRIVATE mjnav::results mjnav::benchmark mjnav::dataset mjnav::core)

# The package's Python files next to the extension (copied at build time, so an edit shows up).
set(MJNAV_PYTHON_SOURCES __init__.py env.py spaces.py)
foreach(file ${MJNAV_PYTHON_SOURCES})
  add_custom_command(TARGET mjnav_python POST_BUILD
    COMMAND ${CMAKE_COMMAND} -E copy_if_different ${CMAKE_CURRENT_SOURCE_DIR}/mjnav/${file} ${MJNAV_PYTHON_DIR}/${file})
endforeach()

# `cmake --install build` (./run.sh install): the package where Debian's Python looks,
# PREFIX/lib/python3.X/dist-packages (with the default prefix /usr/local, on sys.path).
set(MJNAV_PYTHON_INSTALL_DIR "lib/python${Python3_VERSION_MAJOR}.${Python3_VERSION_MINOR}/dist-packages"
    CACHE STRING "where `cmake --install` puts the mjnav Python package, relative to the prefix")
install(TARGETS mjnav_python LIBRARY DESTINATION ${MJNAV_PYTHON_INSTALL_DIR}/mjnav)
foreach(file ${MJNAV_PYTHON_SOURCES})
  install(FILES mjnav/${file} DESTINATION ${MJNAV_PYTHON_INSTALL_DIR}/mjnav)
endforeach()
