# The bridge's unit tests (always), and the tests against real ROS processes and a
# real scheduler (each skips with exit 77 and says why when its packages are missing).
find_package(GTest REQUIRED)
include(GoogleTest)
add_executable(gaplan_ros_tests bridge_test.cpp)
target_link_libraries(gaplan_ros_tests PRIVATE gaplan_ros_bridge GTest::gtest GTest::gtest_main)
target_compile_definitions(gaplan_ros_tests PRIVATE GAPLAN_ROS_PARAMS_YAML="${PROJECT_SOURCE_DIR}/ros/config/params.yaml")
gtest_discover_tests(gaplan_ros_tests DISCOVERY_TIMEOUT 60)
# gaplan_node against a real rosmaster, driven by a simulator script (issue 13.2).
find_program(GAPLAN_ROS_PYTHON NAMES python3 PATHS /usr/bin NO_DEFAULT_PATH)
if(TARGET gaplan_node AND GAPLAN_ROS_PYTHON)
  add_test(NAME ros_node COMMAND ${GAPLAN_ROS_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/run_ros_test.py $<TARGET_FILE:gaplan_node>)
  # Serial: the simulator runs in wall time, and its margins should not depend on the load.
  set_tests_properties(ros_node PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 120 RUN_SERIAL TRUE)
  # The node as a navigation stack uses it (issue 26, item 2), against a kinematic base:
  # tf frames, the move_base action with a unicycle, stale odometry, simulated time.
  foreach(case IN ITEMS frames action stale simtime)
    add_test(NAME ros_${case} COMMAND ${GAPLAN_ROS_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/run_ros_nav_test.py ${case}
             $<TARGET_FILE:gaplan_node>)
    set_tests_properties(ros_${case} PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 90 RUN_SERIAL TRUE)
  endforeach()
  # gaplan_sim_node playing suite scenarios, gaplan_node driving them with only a laser
  # (issue 26, items 1 and 3), under simulated time faster than the wall's.
  foreach(case IN ITEMS clutter crowd rooms frames)
    add_test(NAME ros_sim_${case} COMMAND ${GAPLAN_ROS_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/run_ros_sim_test.py ${case}
             $<TARGET_FILE:gaplan_sim_node> $<TARGET_FILE:gaplan_node> $<TARGET_FILE:gaplan_cli>)
    set_tests_properties(ros_sim_${case} PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 120 RUN_SERIAL TRUE)
  endforeach()
  # The package gaplan_ros installed into a temporary prefix and launched (issue 26, item 4).
  add_test(NAME ros_install COMMAND ${GAPLAN_ROS_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/run_install_test.py
           ${CMAKE_COMMAND} ${PROJECT_BINARY_DIR})
  set_tests_properties(ros_install PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 90)
else()
  add_test(NAME ros_node COMMAND sh -c "echo 'SKIP: gaplan_node not built: no Debian ROS 1 packages (scripts/setup.sh installs them), or a sanitized build'; exit 77")
  set_tests_properties(ros_node PROPERTIES SKIP_RETURN_CODE 77)
endif()
# gaplan run --bag, read back with the rosbag API and played with rosbag play (issue 13.3).
if(GAPLAN_ROS_PYTHON)
  add_test(NAME ros_bag COMMAND ${GAPLAN_ROS_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/run_bag_test.py $<TARGET_FILE:gaplan_cli>
           $<TARGET_FILE:gaplan_ros_tests>)
  set_tests_properties(ros_bag PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 120)
endif()
