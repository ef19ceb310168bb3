# ROS 1 (Debian 12's roscpp 1.15, message packages 1.13) found without catkin: find_package() on catkin packages
# pulls catkin's environment hooks and global settings into the host project, so the libraries come from
# pkg-config and find_library and the message packages (header-only) from their headers.
#
# VSNAV_ROS: AUTO builds the node and the bag support when everything is found, ON requires it, OFF skips it.
# Result: VSNAV_ROS_FOUND, and the interface target vsnav_ros_dependencies (include dirs + libraries).
set(VSNAV_ROS AUTO CACHE STRING "Build the ROS node and bag support: AUTO (when found), ON (required), OFF")
set_property(CACHE VSNAV_ROS PROPERTY STRINGS AUTO ON OFF)
if(NOT VSNAV_ROS MATCHES "^(AUTO|ON|OFF)$")
  message(FATAL_ERROR "VSNAV_ROS must be AUTO, ON or OFF (is '${VSNAV_ROS}')")
endif()

set(VSNAV_ROS_FOUND FALSE)
if(VSNAV_ROS STREQUAL "OFF")
  message(STATUS "ROS node and bag support: off (VSNAV_ROS=OFF)")
  return()
endif()

set(vsnav_ros_missing "")
find_package(PkgConfig REQUIRED)
pkg_check_modules(vsnav_roscpp QUIET IMPORTED_TARGET roscpp)
if(NOT vsnav_roscpp_FOUND)
  list(APPEND vsnav_ros_missing "roscpp (pkg-config)")
endif()

# The message and service headers the node and the bag code use, one per package.
foreach(header IN ITEMS sensor_msgs/Image.h nav_msgs/Odometry.h geometry_msgs/Twist.h visualization_msgs/MarkerArray.h
                        tf2_msgs/TFMessage.h std_msgs/String.h std_srvs/Trigger.h rosbag/bag.h rosbag/view.h)
  string(MAKE_C_IDENTIFIER "VSNAV_ROS_HEADER_${header}" header_var)
  find_path(${header_var} NAMES ${header})
  if(NOT ${header_var})
    list(APPEND vsnav_ros_missing "${header}")
  endif()
endforeach()

# rosbag::Bag holds a pluginlib class loader (for encrypted bags): its headers include pluginlib, class_loader,
# rcpputils, rcutils and ament_index_cpp, which Debian installs as ROS 2 packages one folder deeper
# (/usr/include/<package>/<package>/...), and the loader's template instantiates their code in ours.
set(vsnav_ros_include_dirs "")
foreach(header IN ITEMS pluginlib/class_loader.hpp class_loader/class_loader.hpp rcpputils/shared_library.hpp
                        rcutils/types.h ament_index_cpp/get_package_prefix.hpp)
  string(MAKE_C_IDENTIFIER "VSNAV_ROS_NESTED_${header}" header_var)
  string(REGEX REPLACE "/.*" "" package "${header}")
  find_path(${header_var} NAMES ${header} PATH_SUFFIXES ${package})
  if(${header_var})
    list(APPEND vsnav_ros_include_dirs "${${header_var}}")
  else()
    list(APPEND vsnav_ros_missing "${header}")
  endif()
endforeach()
list(REMOVE_DUPLICATES vsnav_ros_include_dirs)

# rosbag's C++ API and what its headers use directly.
set(vsnav_ros_libraries "")
foreach(library IN ITEMS rosbag rosbag_storage roslz4 class_loader console_bridge ament_index_cpp rcpputils rcutils)
  find_library(VSNAV_ROS_LIBRARY_${library} NAMES ${library})
  if(VSNAV_ROS_LIBRARY_${library})
    list(APPEND vsnav_ros_libraries "${VSNAV_ROS_LIBRARY_${library}}")
  else()
    list(APPEND vsnav_ros_missing "lib${library}")
  endif()
endforeach()

if(vsnav_ros_missing)
  list(JOIN vsnav_ros_missing ", " missing_text)
  if(VSNAV_ROS STREQUAL "ON")
    message(FATAL_ERROR "VSNAV_ROS=ON but ROS is incomplete; missing: ${missing_text}. "
                        "Install it with scripts/install-deps.sh --ros")
  endif()
  message(STATUS "ROS node and bag support: not built (missing: ${missing_text}; scripts/install-deps.sh --ros)")
  return()
endif()

add_library(vsnav_ros_dependencies INTERFACE)
target_include_directories(vsnav_ros_dependencies SYSTEM INTERFACE ${vsnav_ros_include_dirs})
target_link_libraries(vsnav_ros_dependencies INTERFACE PkgConfig::vsnav_roscpp ${vsnav_ros_libraries})
set(VSNAV_ROS_FOUND TRUE)
message(STATUS "ROS node and bag support: built (roscpp ${vsnav_roscpp_VERSION})")
