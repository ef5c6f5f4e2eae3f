add_executable(gaplan_microbench micro_bench.cpp static_bench.cpp laser_bench.cpp)
target_link_libraries(gaplan_microbench PRIVATE gaplan::gaplan benchmark::benchmark)
# The maps the map benchmarks prepare (bench/static_bench.cpp).
target_compile_definitions(gaplan_microbench PRIVATE GAPLAN_MAPS_DIR="${PROJECT_SOURCE_DIR}/data/maps")
# gaplan_node's cycle (the bridge's NodeCore: scan, perception, plan) without ROS.
add_executable(gaplan_nodebench node_bench.cpp)
target_link_libraries(gaplan_nodebench PRIVATE gaplan_ros_bridge benchmark::benchmark)
target_compile_definitions(gaplan_nodebench PRIVATE GAPLAN_MAPS_DIR="${PROJECT_SOURCE_DIR}/data/maps")
