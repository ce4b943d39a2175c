cmake_minimum_required(VERSION 3.18)
project(mjnav VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)

find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM)
  set(CMAKE_CXX_COMPILER_LAUNCHER ${CCACHE_PROGRAM})
endif()

add_compile_options(-Wall -Wextra -Wno-unused-parameter)

# AddressSanitizer + UndefinedBehaviorSanitizer (docs/RELIABILITY.md): a second build folder
# for the corpus and the core, scenes and dataset tests. Every finding stops the program.
# vptr is off: LibTorch's and HDF5's classes cross shared-library boundaries without the
# instrumented type info.
option(MJNAV_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
if(MJNAV_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-sanitize=vptr -fno-sanitize-recover=undefined
                      -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined -fno-sanitize=vptr)
endif()

# libFuzzer (docs/RELIABILITY.md): a clang build folder for the fuzz targets in tests/fuzz, with
# every library instrumented for coverage, ASan and UBSan.
option(MJNAV_FUZZ "Build the libFuzzer targets (clang)" OFF)
if(MJNAV_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "MJNAV_FUZZ needs clang: -DCMAKE_CXX_COMPILER=clang++ -DCMAKE_C_COMPILER=clang")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize=vptr
                      -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined -fno-sanitize=vptr)
endif()

find_package(Eigen3 REQUIRED NO_MODULE)
find_package(nlohmann_json REQUIRED)
find_package(mujoco REQUIRED)
find_package(assimp REQUIRED)
# libzip's CMake config needs the zipcmp tools installed; its pkg-config file does not.
find_package(PkgConfig REQUIRED)
pkg_check_modules(LIBZIP REQUIRED IMPORTED_TARGET libzip)
# RE2: user-given patterns (scenes import --exclude, --objects) in linear time.
pkg_check_modules(RE2 REQUIRED IMPORTED_TARGET re2)
find_package(meshoptimizer REQUIRED)
find_package(CLI11 REQUIRED)
find_library(STB_LIBRARY stb REQUIRED)
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
pkg_check_modules(MATIO REQUIRED IMPORTED_TARGET matio)
pkg_check_modules(LIBPNG REQUIRED IMPORTED_TARGET libpng)
find_package(HDF5 REQUIRED COMPONENTS C CXX)
# LibTorch: Debian's CPU build by default; a CUDA build through -DTorch_DIR=... (the device is
# picked at run time).
find_package(Torch REQUIRED)
separate_arguments(TORCH_CXX_FLAGS_LIST UNIX_COMMAND "${TORCH_CXX_FLAGS}")

# The folders in dependency order (DESIGN.md section 1): each links only to those above it.
add_subdirectory(core)
add_subdirectory(scenes)
add_subdirectory(dataset)
add_subdirectory(renderer)
add_subdirectory(benchmark)
add_subdirectory(agent)
add_subdirectory(bench)
add_subdirectory(results)
add_subdirectory(study)
add_subdirectory(cli)
add_subdirectory(python)

option(MJNAV_BUILD_TESTS "Build the Catch2 test executables" ON)
if(MJNAV_BUILD_TESTS)
  enable_testing()
  find_package(Catch2 2 REQUIRED)
  include(Catch)
  add_subdirectory(tests)
endif()
if(MJNAV_FUZZ)
  add_subdirectory(tests/fuzz)
endif()
