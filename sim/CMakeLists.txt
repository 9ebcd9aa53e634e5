# millimap_core: errors, YAML access, JSON, logging, progress, atomic files, images (libpng),
# seeded random numbers, the parallel loop, the ROS map format.
millimap_library(millimap_core ${CMAKE_CURRENT_SOURCE_DIR}/core
  PUBLIC_DEPS yaml-cpp spdlog::spdlog Eigen3::Eigen Threads::Threads nlohmann_json::nlohmann_json
  opencv_core PNG::PNG)

# Version and git hash, regenerated at every build but rewritten only when they change.
add_custom_target(millimap_version
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
          -DOUT=${PROJECT_BINARY_DIR}/generated/millimap_version.h
          -DVERSION=${PROJECT_VERSION} -P ${PROJECT_SOURCE_DIR}/cmake/WriteVersion.cmake
  BYPRODUCTS ${PROJECT_BINARY_DIR}/generated/millimap_version.h
  COMMENT "Writing version header")

# millimap_recording: the Recording types, its on-disk format and the importers of real data.
# Everything downstream of a Recording (mapping, models) needs this and core, not the simulator.
# zstd and lz4: MCAP chunks; sqlite3: ROS 2 .db3 bags.
file(GLOB_RECURSE recording_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/recording/*.cpp)
list(FILTER recording_sources EXCLUDE REGEX "/recording/import/ros1/")
add_library(millimap_recording STATIC ${recording_sources})
target_include_directories(millimap_recording PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(millimap_recording PUBLIC millimap_core
  PRIVATE PkgConfig::ZSTD PkgConfig::LZ4 SQLite::SQLite3)
millimap_configure_target(millimap_recording)

# millimap_ros1_import: ROS 1 bags through Debian's rosbag_storage. Apart, so that only the
# programs that import bags load the ROS libraries (about 20 shared libraries, Python's among
# them) at start-up.
millimap_library(millimap_ros1_import ${CMAKE_CURRENT_SOURCE_DIR}/recording/import/ros1
  PUBLIC_DEPS millimap_recording PRIVATE_DEPS Ros1Bag::Ros1Bag)

# millimap_sim: scenes, materials, Embree, radar, lidar, smoke, trajectories, simulation runs.
file(GLOB_RECURSE sim_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
list(FILTER sim_sources EXCLUDE REGEX "/sim/(core|recording)/")
add_library(millimap_sim STATIC ${sim_sources})
target_include_directories(millimap_sim PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(millimap_sim
  PUBLIC millimap_recording millimap_core embree TBB::tbb opencv_core opencv_imgproc
  PRIVATE assimp::assimp)
millimap_configure_target(millimap_sim)

# The radar's per-path synthesis loops and its FFTs are the simulator's hottest arithmetic: -O3
# lets GCC vectorise them (its -O2 cost model leaves loops of run-time length scalar), and
# -fcx-limited-range drops the NaN/infinity recovery of complex products and quotients (every
# value there is finite), which otherwise serialises each product behind a branch.
set_source_files_properties(
  ${CMAKE_CURRENT_SOURCE_DIR}/radar/synthesis/range_domain_synthesis.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/radar/synthesis/range_doppler_synthesis.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/radar/synthesis/chirp_range_synthesis.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/radar/synthesis/layered_range_spectra.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/radar/synthesis/window_tone_spectrum.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/radar/synthesis/synthesis_planes.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/radar/synthesis/if_synthesis.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/radar/detection/fft.cpp
  PROPERTIES COMPILE_OPTIONS "-O3;-fcx-limited-range")
