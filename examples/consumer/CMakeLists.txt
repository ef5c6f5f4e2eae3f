# A program that uses an installed gaplan, the way a robot's own code would:
#   cmake -S examples/consumer -B build/consumer -DCMAKE_PREFIX_PATH=<gaplan prefix>
cmake_minimum_required(VERSION 3.25)
project(gaplan_consumer LANGUAGES CXX)
find_package(gaplan 0.1 CONFIG REQUIRED)
add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE gaplan::gaplan)
