add_executable(gaplan_microbench micro_bench.cpp static_bench.cpp)
target_link_libraries(gaplan_microbench PRIVATE gaplan::gaplan benchmark::benchmark)
