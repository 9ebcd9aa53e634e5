# millimap_mapping: occupancy grids, map I/O, patches, metrics, baselines, localisation.
# It sees only sim/core and the Recording types of sim, never the simulator's internals.
millimap_library(millimap_mapping ${CMAKE_CURRENT_SOURCE_DIR}
  PUBLIC_DEPS millimap_sim opencv_core opencv_imgproc opencv_imgcodecs)
