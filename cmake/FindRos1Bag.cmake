# Debian's ROS 1 bag reader (librosbag-storage-dev) and the message headers (libsensor-msgs-dev,
# libnav-msgs-dev, libtf2-msgs-dev), as the imported target Ros1Bag::Ros1Bag.
# Found by hand: Debian's rosbag_storageConfig.cmake runs ament's Python package at configure
# time (it fails when the first python3 on PATH is not Debian's), and rosbag_storage.pc requires
# a pluginlib.pc that Debian does not ship. pluginlib and class_loader keep their headers one
# folder deeper (/usr/include/pluginlib/pluginlib/...), ament style.

find_path(Ros1Bag_INCLUDE_DIR rosbag/bag.h)
find_path(Ros1Bag_SENSOR_MSGS_DIR sensor_msgs/PointCloud2.h)
find_path(Ros1Bag_NAV_MSGS_DIR nav_msgs/Odometry.h)
find_path(Ros1Bag_TF2_MSGS_DIR tf2_msgs/TFMessage.h)
find_path(Ros1Bag_PLUGINLIB_DIR pluginlib/class_loader.hpp PATH_SUFFIXES pluginlib)
find_path(Ros1Bag_CLASS_LOADER_DIR class_loader/class_loader.hpp PATH_SUFFIXES class_loader)
find_path(Ros1Bag_RCPPUTILS_DIR rcpputils/shared_library.hpp PATH_SUFFIXES rcpputils)
find_path(Ros1Bag_RCUTILS_DIR rcutils/types.h PATH_SUFFIXES rcutils)
find_path(Ros1Bag_AMENT_INDEX_DIR ament_index_cpp/get_package_prefix.hpp
  PATH_SUFFIXES ament_index_cpp)
set(_ros1bag_libs rosbag_storage roscpp_serialization rostime cpp_common console_bridge
  class_loader)
set(Ros1Bag_LIBRARIES)
foreach(lib ${_ros1bag_libs})
  find_library(Ros1Bag_${lib}_LIBRARY ${lib})
  list(APPEND Ros1Bag_LIBRARIES ${Ros1Bag_${lib}_LIBRARY})
  list(APPEND _ros1bag_lib_vars Ros1Bag_${lib}_LIBRARY)
endforeach()

include(FindPackageHandleStandardArgs)
find_package_handle_standard_args(Ros1Bag REQUIRED_VARS Ros1Bag_INCLUDE_DIR
  Ros1Bag_SENSOR_MSGS_DIR Ros1Bag_NAV_MSGS_DIR Ros1Bag_TF2_MSGS_DIR Ros1Bag_PLUGINLIB_DIR
  Ros1Bag_CLASS_LOADER_DIR Ros1Bag_RCPPUTILS_DIR Ros1Bag_RCUTILS_DIR Ros1Bag_AMENT_INDEX_DIR
  ${_ros1bag_lib_vars})

if(Ros1Bag_FOUND AND NOT TARGET Ros1Bag::Ros1Bag)
  add_library(Ros1Bag::Ros1Bag INTERFACE IMPORTED)
  target_include_directories(Ros1Bag::Ros1Bag SYSTEM INTERFACE ${Ros1Bag_INCLUDE_DIR}
    ${Ros1Bag_PLUGINLIB_DIR} ${Ros1Bag_CLASS_LOADER_DIR} ${Ros1Bag_RCPPUTILS_DIR}
    ${Ros1Bag_RCUTILS_DIR} ${Ros1Bag_AMENT_INDEX_DIR})
  target_link_libraries(Ros1Bag::Ros1Bag INTERFACE ${Ros1Bag_LIBRARIES})
endif()
