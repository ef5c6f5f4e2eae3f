cmake_minimum_required(VERSION 3.25)
project(gaplan VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

option(GAPLAN_BUILD_TESTS "Build the tests" ON)
option(GAPLAN_BUILD_BENCH "Build the micro-benchmarks" ON)

find_package(fmt REQUIRED)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(CLI11 REQUIRED)

add_compile_options(-Wall -Wextra)
# The One Definition Rule across every object of a program (scripts/check_odr.sh): link-time
# optimisation lets GCC compare each type's definition in every object that uses it, and
# -Werror=odr turns what it finds (a struct compiled to two layouts) into a failed link.
option(GAPLAN_ODR_CHECK "Build with -flto and fail the link on an ODR violation (-Werror=odr)" OFF)
if(GAPLAN_ODR_CHECK)
  add_compile_options(-flto=auto -fno-fat-lto-objects)
  add_link_options(-flto=auto -Wodr -Werror=odr -Wlto-type-mismatch -Werror=lto-type-mismatch)
endif()

# Modules, each its own target, each using only those before it:
# geometry -> world -> costmap -> planning -> ga, baselines -> registry -> sim -> suite (scenario
# generators, the bench harness) -> io (JSON) -> render -> apps
set(GAPLAN_MODULES geometry world costmap planning ga baselines registry sim suite io render)
set(_prev "")
foreach(m IN LISTS GAPLAN_MODULES)
  file(GLOB _src CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/${m}/*.cpp)
  add_library(gaplan_${m} STATIC ${_src})
  add_library(gaplan::${m} ALIAS gaplan_${m})
  target_include_directories(gaplan_${m} PUBLIC
    $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:include>)
  target_compile_features(gaplan_${m} PUBLIC cxx_std_20)
  set_target_properties(gaplan_${m} PROPERTIES EXPORT_NAME ${m})
  if(_prev)
    target_link_libraries(gaplan_${m} PUBLIC ${_prev})
  endif()
  set(_prev gaplan_${m})
endforeach()
target_compile_definitions(gaplan_geometry PRIVATE GAPLAN_VERSION="${PROJECT_VERSION}")
target_link_libraries(gaplan_planning PUBLIC fmt::fmt)
target_link_libraries(gaplan_io PRIVATE nlohmann_json::nlohmann_json)
# ROS maps (io/map_io): YAML through yaml-cpp, PGM and PNG through stb (Debian's
# libstb builds the implementations into libstb). Private: only io reads files, but
# the static library still needs both at link time (gaplanConfig.cmake finds them).
find_package(yaml-cpp REQUIRED)
find_path(GAPLAN_STB_INCLUDE_DIR stb_image.h PATH_SUFFIXES stb REQUIRED)
find_library(GAPLAN_STB_LIBRARY stb REQUIRED)
target_include_directories(gaplan_io PRIVATE ${GAPLAN_STB_INCLUDE_DIR})
target_link_libraries(gaplan_io PRIVATE yaml-cpp ${GAPLAN_STB_LIBRARY})

add_library(gaplan INTERFACE)
add_library(gaplan::gaplan ALIAS gaplan)
target_link_libraries(gaplan INTERFACE ${_prev})

# ROS 1 beside the library, never in it (docs/ros.md): the bridge always, the node
# and bag output when Debian's ROS packages are found. Before apps: `gaplan run --bag`.
add_subdirectory(ros)
add_subdirectory(apps)
include(cmake/install.cmake)

# Python bindings, by default when pybind11 is there. Debian's python3 unless told
# otherwise (a pyenv python3 first on PATH has no numpy or pytest from Debian).
option(GAPLAN_BUILD_PYTHON "Build the Python module (needs pybind11)" ON)
if(GAPLAN_BUILD_PYTHON)
  if(NOT DEFINED Python_EXECUTABLE AND EXISTS /usr/bin/python3)
    set(Python_EXECUTABLE /usr/bin/python3)
  endif()
  set(PYBIND11_FINDPYTHON ON)
  find_package(pybind11 CONFIG QUIET)
  if(pybind11_FOUND)
    add_subdirectory(python)
  else()
    message(STATUS "gaplan: pybind11 not found; the Python module is not built")
  endif()
endif()
if(GAPLAN_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
  add_subdirectory(ros/tests)
endif()
if(GAPLAN_BUILD_BENCH)
  find_package(benchmark QUIET)
  if(benchmark_FOUND)
    add_subdirectory(bench)
  endif()
endif()
