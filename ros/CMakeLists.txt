# gaplan beside ROS 1 (docs/ros.md). The bridge (messages <-> PlanningProblem, the
# node's logic, the bag adapter) has no ROS in it and is always built and tested; what
# includes ROS headers is built only when Debian's ROS packages are found: gaplan_node
# (roscpp) and the bag writer (rosbag_storage). Without them BagWriter refuses, and
# `gaplan run --bag` says so. Everything is C++20, as gaplan is: the few ROS headers that
# are not C++20 are rewritten into the build tree (cmake/ros_cxx20_headers.cmake), so no
# program mixes objects of two standards (scripts/check_odr.sh checks it).

find_package(PkgConfig QUIET)
if(PkgConfig_FOUND)
  pkg_check_modules(GAPLAN_ROSCPP QUIET IMPORTED_TARGET roscpp tf2_ros tf2_geometry_msgs actionlib)
endif()
find_path(GAPLAN_ROS_MSGS_DIR NAMES nav_msgs/OccupancyGrid.h sensor_msgs/PointCloud2.h
          visualization_msgs/MarkerArray.h geometry_msgs/Twist.h)
find_path(GAPLAN_MOVE_BASE_MSGS_DIR NAMES move_base_msgs/MoveBaseAction.h)
# rosbag_storage.pc names a pluginlib.pc that Debian does not ship: found by hand.
find_path(GAPLAN_ROSBAG_DIR NAMES rosbag/bag.h)
find_path(GAPLAN_TF2_MSGS_DIR NAMES tf2_msgs/TFMessage.h)
find_path(GAPLAN_PLUGINLIB_DIR NAMES pluginlib/class_loader.hpp PATH_SUFFIXES pluginlib)
find_path(GAPLAN_CLASS_LOADER_DIR NAMES class_loader/class_loader.hpp PATH_SUFFIXES class_loader)
find_path(GAPLAN_RCUTILS_DIR NAMES rcutils/logging_macros.h PATH_SUFFIXES rcutils)
find_path(GAPLAN_RCPPUTILS_DIR NAMES rcpputils/shared_library.hpp PATH_SUFFIXES rcpputils)
find_path(GAPLAN_AMENT_INDEX_DIR NAMES ament_index_cpp/get_package_prefix.hpp PATH_SUFFIXES ament_index_cpp)
find_library(GAPLAN_ROSBAG_STORAGE_LIB rosbag_storage)
find_library(GAPLAN_ROSLZ4_LIB roslz4)
find_library(GAPLAN_CONSOLE_BRIDGE_LIB console_bridge)
find_library(GAPLAN_ROSTIME_LIB rostime)
find_library(GAPLAN_ROS_SERIALIZATION_LIB roscpp_serialization)
find_library(GAPLAN_CPP_COMMON_LIB cpp_common)

option(GAPLAN_BUILD_ROS "Build gaplan_node and bag output when Debian's ROS 1 packages are found" ON)
set(GAPLAN_HAVE_ROS OFF)
set(GAPLAN_HAVE_ROSBAG OFF)
# Not in sanitized builds (presets asan, tsan): the ROS libraries are not built with
# the sanitizers, and their leaks at exit would be reported as ours. The bridge, all
# of gaplan's own code here, is still built and tested there.
if(GAPLAN_SANITIZED)
  set(GAPLAN_BUILD_ROS OFF)
endif()
if(GAPLAN_BUILD_ROS AND GAPLAN_ROSCPP_FOUND AND GAPLAN_ROS_MSGS_DIR AND GAPLAN_MOVE_BASE_MSGS_DIR)
  set(GAPLAN_HAVE_ROS ON)
endif()
if(GAPLAN_BUILD_ROS AND GAPLAN_ROSBAG_DIR AND GAPLAN_PLUGINLIB_DIR AND GAPLAN_CLASS_LOADER_DIR AND GAPLAN_RCUTILS_DIR
   AND GAPLAN_RCPPUTILS_DIR AND GAPLAN_AMENT_INDEX_DIR AND GAPLAN_ROSBAG_STORAGE_LIB AND GAPLAN_ROSLZ4_LIB
   AND GAPLAN_CONSOLE_BRIDGE_LIB AND GAPLAN_ROSTIME_LIB AND GAPLAN_ROS_SERIALIZATION_LIB AND GAPLAN_CPP_COMMON_LIB
   AND GAPLAN_ROS_MSGS_DIR AND GAPLAN_TF2_MSGS_DIR)
  set(GAPLAN_HAVE_ROSBAG ON)
endif()
if(GAPLAN_HAVE_ROS OR GAPLAN_HAVE_ROSBAG)
  include(${PROJECT_SOURCE_DIR}/cmake/ros_cxx20_headers.cmake)
  set(GAPLAN_ROS_CXX20_DIR ${CMAKE_CURRENT_BINARY_DIR}/cxx20_include)
  gaplan_ros_cxx20_headers(${GAPLAN_ROS_MSGS_DIR} ${GAPLAN_ROS_CXX20_DIR})
endif()
set(GAPLAN_HAVE_ROS ${GAPLAN_HAVE_ROS} PARENT_SCOPE)
set(GAPLAN_HAVE_ROSBAG ${GAPLAN_HAVE_ROSBAG} PARENT_SCOPE)
message(STATUS "gaplan: ROS node ${GAPLAN_HAVE_ROS}, bag output ${GAPLAN_HAVE_ROSBAG}")

# The bag writer: the rosbag one, or the one that refuses.
if(GAPLAN_HAVE_ROSBAG)
  add_library(gaplan_bag STATIC bag/bag_writer_rosbag.cpp)
  target_compile_features(gaplan_bag PRIVATE cxx_std_20)
  target_include_directories(gaplan_bag SYSTEM BEFORE PRIVATE ${GAPLAN_ROS_CXX20_DIR})
  target_include_directories(gaplan_bag SYSTEM PRIVATE ${GAPLAN_ROSBAG_DIR} ${GAPLAN_ROS_MSGS_DIR}
    ${GAPLAN_PLUGINLIB_DIR} ${GAPLAN_CLASS_LOADER_DIR} ${GAPLAN_RCUTILS_DIR} ${GAPLAN_RCPPUTILS_DIR}
    ${GAPLAN_AMENT_INDEX_DIR})
  target_include_directories(gaplan_bag PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/msgs/include)
  target_link_libraries(gaplan_bag PRIVATE ${GAPLAN_ROSBAG_STORAGE_LIB} ${GAPLAN_ROSLZ4_LIB}
    ${GAPLAN_CONSOLE_BRIDGE_LIB} ${GAPLAN_ROS_SERIALIZATION_LIB} ${GAPLAN_ROSTIME_LIB} ${GAPLAN_CPP_COMMON_LIB})
else()
  add_library(gaplan_bag STATIC bag/bag_writer_none.cpp)
endif()
target_include_directories(gaplan_bag PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/bridge/include)

add_library(gaplan_ros_bridge STATIC bridge/src/settings.cpp bridge/src/messages.cpp bridge/src/node_core.cpp
            bridge/src/run_bag.cpp bridge/src/sim_core.cpp)
target_include_directories(gaplan_ros_bridge PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/bridge/include)
target_link_libraries(gaplan_ros_bridge PUBLIC gaplan::gaplan gaplan_bag fmt::fmt)

if(GAPLAN_HAVE_ROS)
  add_executable(gaplan_node node/gaplan_node.cpp)
  target_include_directories(gaplan_node SYSTEM BEFORE PRIVATE ${GAPLAN_ROS_CXX20_DIR})
  target_include_directories(gaplan_node SYSTEM PRIVATE ${GAPLAN_ROS_MSGS_DIR})
  target_include_directories(gaplan_node PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/msgs/include)
  target_link_libraries(gaplan_node PRIVATE gaplan_ros_bridge PkgConfig::GAPLAN_ROSCPP)
  # The scenario player (SimCore): /clock, tf, odom, scan and map out, cmd_vel in.
  add_executable(gaplan_sim_node node/gaplan_sim_node.cpp)
  target_include_directories(gaplan_sim_node SYSTEM BEFORE PRIVATE ${GAPLAN_ROS_CXX20_DIR})
  target_include_directories(gaplan_sim_node SYSTEM PRIVATE ${GAPLAN_ROS_MSGS_DIR})
  target_include_directories(gaplan_sim_node PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/msgs/include)
  target_link_libraries(gaplan_sim_node PRIVATE gaplan_ros_bridge PkgConfig::GAPLAN_ROSCPP)
endif()


# The package gaplan_ros (ros/package.xml), for `make install`: the node in bin (beside
# gaplan), and under share/gaplan_ros the package files and a link to the node, where
# rospack, rosrun and roslaunch look for a package's nodes once ROS_PACKAGE_PATH names
# PREFIX/share (roslaunch searches the package's folder; catkin's lib/<package> is
# searched only in catkin workspaces). Component gaplan_ros: ros_install installs it alone.
if(GAPLAN_HAVE_ROS)
  include(GNUInstallDirs)
  set(_share ${CMAKE_INSTALL_DATADIR}/gaplan_ros)
  install(TARGETS gaplan_node gaplan_sim_node RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR} COMPONENT gaplan_ros)
  install(FILES package.xml DESTINATION ${_share} COMPONENT gaplan_ros)
  install(DIRECTORY launch config DESTINATION ${_share} COMPONENT gaplan_ros)
  # A relative link, so the install can move (cmake --install --prefix, DESTDIR).
  file(RELATIVE_PATH _to_bin /p/${_share}/nodes /p/${CMAKE_INSTALL_BINDIR})
  install(CODE "
    set(_nodes \"\$ENV{DESTDIR}\${CMAKE_INSTALL_PREFIX}/${_share}/nodes\")
    file(MAKE_DIRECTORY \"\${_nodes}\")
    foreach(_n gaplan_node gaplan_sim_node)
      file(CREATE_LINK \"${_to_bin}/\${_n}\" \"\${_nodes}/\${_n}\" SYMBOLIC)
      message(STATUS \"Installing: \${_nodes}/\${_n} -> ${_to_bin}/\${_n}\")
    endforeach()"
    COMPONENT gaplan_ros)
endif()
