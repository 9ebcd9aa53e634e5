cmake_minimum_required(VERSION 3.25)
project(millimap VERSION 0.1.0 LANGUAGES CXX)

# Simulation and synthetic-data testbed for mmWave-radar indoor mapping.
# Layers, lowest first: sim (with its core), mapping, models (the only user of libtorch), tools.

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()

option(MILLIMAP_WERROR "Treat project warnings as errors (CI turns it on)" OFF)
option(MILLIMAP_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(MILLIMAP_BUILD_TESTS "Build the GoogleTest suites" ON)
option(MILLIMAP_PYTHON "Build the millimap Python module (tools/python) when pybind11 is present"
  ON)

list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)
include(MillimapTargets)

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(embree 3 REQUIRED)
find_package(TBB REQUIRED)
# imgcodecs: only the tests link it, as an independent reader of the PNGs we write with libpng.
# ml: the surface classifier's baselines (models/semantic).
find_package(OpenCV REQUIRED COMPONENTS core imgproc imgcodecs ml)
find_package(PNG REQUIRED)
find_package(assimp REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(spdlog REQUIRED)
find_package(Threads REQUIRED)
find_package(Torch REQUIRED)
find_package(octomap REQUIRED)
# Real recordings: ROS 1 bags (Debian's rosbag_storage), MCAP chunks (zstd, lz4), ROS 2 .db3.
find_package(Ros1Bag REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(ZSTD REQUIRED IMPORTED_TARGET libzstd)
pkg_check_modules(LZ4 REQUIRED IMPORTED_TARGET liblz4)
find_package(SQLite3 REQUIRED)
# Debian's python3: the tests' ROS 1 fixture writer (python3-rosbag) and the Python module's
# interpreter, not whatever python3 comes first on PATH.
find_program(MILLIMAP_DEBIAN_PYTHON3 python3 PATHS /usr/bin NO_DEFAULT_PATH REQUIRED)

add_subdirectory(sim)
add_subdirectory(mapping)
add_subdirectory(models)
add_subdirectory(tools)

if(MILLIMAP_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  add_subdirectory(tests)
endif()
