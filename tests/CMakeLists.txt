find_package(GTest REQUIRED)
include(GoogleTest)
file(GLOB_RECURSE _test_src CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
add_executable(gaplan_tests ${_test_src})
target_link_libraries(gaplan_tests PRIVATE gaplan::gaplan GTest::gtest GTest::gtest_main fmt::fmt nlohmann_json::nlohmann_json)
target_compile_definitions(gaplan_tests PRIVATE GAPLAN_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data"
                           GAPLAN_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
# The map tests write PNGs with stb_image_write (in Debian's libstb).
target_include_directories(gaplan_tests PRIVATE ${GAPLAN_STB_INCLUDE_DIR})
target_link_libraries(gaplan_tests PRIVATE ${GAPLAN_STB_LIBRARY})
gtest_discover_tests(gaplan_tests DISCOVERY_TIMEOUT 60)
# The GA's no-allocation contract: a replaced operator new, so a binary of its own.
add_executable(gaplan_alloc_tests ${CMAKE_CURRENT_SOURCE_DIR}/alloc/ga_allocation.cpp)
target_link_libraries(gaplan_alloc_tests PRIVATE gaplan::gaplan GTest::gtest GTest::gtest_main)
gtest_discover_tests(gaplan_alloc_tests DISCOVERY_TIMEOUT 60)

# Command-line tests: bad input, determinism, the documented examples.
add_test(NAME cli_tests COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/run_cli_tests.sh $<TARGET_FILE:gaplan_cli>
         ${CMAKE_CURRENT_SOURCE_DIR}/data)
# merge against hostile shards (issue 14.7).
add_test(NAME merge_cli_tests COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/run_merge_tests.sh $<TARGET_FILE:gaplan_cli>)
# Outputs (devices, FIFOs, symlinks, clashes, signals) and one-line messages: issue 14.
add_test(NAME cli_output_tests COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/run_output_tests.sh $<TARGET_FILE:gaplan_cli>)
set_tests_properties(cli_output_tests PROPERTIES TIMEOUT 300)
# The loader's limits on inputs made in the test (strings, values, track points) and
# the seed flags: issue 14.6, 14.8.
add_test(NAME loader_limit_tests COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/run_loader_limit_tests.sh $<TARGET_FILE:gaplan_cli>)
set_tests_properties(loader_limit_tests PROPERTIES TIMEOUT 300)
# The resource budget: the oracle's memory and time, steps, outputs (issue 14.4, 14.6).
add_test(NAME cli_budget_tests COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/run_budget_tests.sh $<TARGET_FILE:gaplan_cli>)
set_tests_properties(cli_budget_tests PROPERTIES TIMEOUT 400)

# Ecosystem: pictures, the replay page in a browser, the installed package, Python, docs.
find_program(GAPLAN_SYSTEM_PYTHON NAMES python3 PATHS /usr/bin NO_DEFAULT_PATH)
if(GAPLAN_SYSTEM_PYTHON)
  add_test(NAME render_pictures COMMAND ${GAPLAN_SYSTEM_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/render/check_pictures.py
           $<TARGET_FILE:gaplan_cli>)
endif()
# Skips (77) without /usr/bin/chromium, node or playwright-core (scripts/setup.sh installs them).
add_test(NAME browser_replay COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/browser/run_browser_test.sh $<TARGET_FILE:gaplan_cli>)
set_tests_properties(browser_replay PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 180)
# The installed package and the doc examples build plain programs against the
# libraries, which cannot link a sanitized build (presets asan, tsan).
option(GAPLAN_SANITIZED "Built with sanitizers (presets asan, tsan)" OFF)
if(NOT GAPLAN_SANITIZED)
  add_test(NAME install_consumer COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/install/test_install.sh ${PROJECT_BINARY_DIR}
           ${PROJECT_SOURCE_DIR})
  set_tests_properties(install_consumer PROPERTIES TIMEOUT 300 RUN_SERIAL TRUE)
  # The installed prefix from an empty folder: every suite's gen and bench, the Python
  # package's crowd window, the lookup's messages, a clone with nothing beside it (issue 24).
  add_test(NAME install_data COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/install/test_install_data.sh ${PROJECT_BINARY_DIR}
           ${PROJECT_SOURCE_DIR})
  set_tests_properties(install_data PROPERTIES TIMEOUT 120)
endif()
if(TARGET gaplan_python AND GAPLAN_SYSTEM_PYTHON)
  add_test(NAME python_tests COMMAND ${GAPLAN_SYSTEM_PYTHON} -m pytest -q -p no:cacheprovider
           ${PROJECT_SOURCE_DIR}/python/tests)
  set_tests_properties(python_tests PROPERTIES ENVIRONMENT
                       "PYTHONPATH=${PROJECT_BINARY_DIR}/python;GAPLAN_CLI=$<TARGET_FILE:gaplan_cli>;GAPLAN_BUILD_DIR=${PROJECT_BINARY_DIR}")
  # test_install_paths.py installs with pip and cmake --install from this build tree.
  set_tests_properties(python_tests PROPERTIES TIMEOUT 300)
endif()
if(GAPLAN_SYSTEM_PYTHON AND NOT GAPLAN_SANITIZED)
  set(_doc_libs)
  foreach(m IN LISTS GAPLAN_MODULES)
    list(PREPEND _doc_libs $<TARGET_FILE:gaplan_${m}>)
  endforeach()
  add_test(NAME docs_examples COMMAND ${GAPLAN_SYSTEM_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/docs/run_doc_examples.py
           --gaplan $<TARGET_FILE:gaplan_cli> --python-path ${PROJECT_BINARY_DIR}/python
           --include ${PROJECT_SOURCE_DIR}/include --libs "${_doc_libs}" ${PROJECT_SOURCE_DIR}/docs)
  set_tests_properties(docs_examples PROPERTIES TIMEOUT 300)
  # docs/cli.md names every subcommand and every option that --help lists, and no other.
  add_test(NAME cli_doc_matches_help COMMAND ${GAPLAN_SYSTEM_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/docs/check_cli_doc.py
           $<TARGET_FILE:gaplan_cli> ${PROJECT_SOURCE_DIR}/docs/cli.md)
endif()

# The architecture (STYLE.md): module order, who knows JSON and flags, the umbrella
# header complete; and the umbrella header compiles alone (a build failure fails make test).
if(GAPLAN_SYSTEM_PYTHON)
  add_test(NAME architecture COMMAND ${GAPLAN_SYSTEM_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/arch/check_architecture.py
           ${PROJECT_SOURCE_DIR})
endif()
add_executable(gaplan_umbrella_alone arch/umbrella_alone.cpp)
target_link_libraries(gaplan_umbrella_alone PRIVATE gaplan::gaplan)
add_test(NAME umbrella_alone COMMAND gaplan_umbrella_alone)

# docs/cluster.md's Slurm array job and GNU parallel command, run as written on a
# one-node Slurm and on this machine; skips (77) without munge, slurm-wlm, parallel (issue 13.4).
# It tests the schedulers and the doc, not memory: plain builds only.
if(NOT GAPLAN_SANITIZED)
  add_test(NAME sweep_schedulers COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cluster/run_sweep_test.sh $<TARGET_FILE:gaplan_cli>
           ${PROJECT_SOURCE_DIR}/docs/cluster.md)
  set_tests_properties(sweep_schedulers PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 300 RUN_SERIAL TRUE)
endif()
