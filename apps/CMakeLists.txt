file(GLOB _app_src CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(gaplan_cli ${_app_src})
set_target_properties(gaplan_cli PROPERTIES OUTPUT_NAME gaplan)
target_link_libraries(gaplan_cli PRIVATE gaplan::gaplan CLI11::CLI11 fmt::fmt nlohmann_json::nlohmann_json)
find_package(Threads REQUIRED)
target_link_libraries(gaplan_cli PRIVATE Threads::Threads)
# `gaplan run --bag` (ros/: writes bags when built with rosbag, else refuses).
target_link_libraries(gaplan_cli PRIVATE gaplan_ros_bridge)
# Where the data gaplan ships is, beside an installed gaplan (apps/data_lookup.hpp): the path
# from the install's bin to share/gaplan, as cmake/install.cmake lays them out.
include(GNUInstallDirs)
file(RELATIVE_PATH GAPLAN_SHARE_FROM_BIN "/p/${CMAKE_INSTALL_BINDIR}" "/p/${CMAKE_INSTALL_DATADIR}/gaplan")
set_property(SOURCE ${CMAKE_CURRENT_SOURCE_DIR}/data_lookup.cpp APPEND PROPERTY COMPILE_DEFINITIONS
             GAPLAN_SHARE_FROM_BIN="${GAPLAN_SHARE_FROM_BIN}")
