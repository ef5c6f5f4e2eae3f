file(GLOB _app_src CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(gaplan_cli ${_app_src})
set_target_properties(gaplan_cli PROPERTIES OUTPUT_NAME gaplan)
target_link_libraries(gaplan_cli PRIVATE gaplan::gaplan CLI11::CLI11 fmt::fmt nlohmann_json::nlohmann_json)
find_package(Threads REQUIRED)
target_link_libraries(gaplan_cli PRIVATE Threads::Threads)
# `gaplan run --bag` (ros/: writes bags when built with rosbag, else refuses).
target_link_libraries(gaplan_cli PRIVATE gaplan_ros_bridge)
