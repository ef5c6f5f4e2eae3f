# The Python module: `PYTHONPATH=<build>/python python3 -c 'import gaplan'`.
pybind11_add_module(gaplan_python MODULE gaplan_py.cpp)
target_link_libraries(gaplan_python PRIVATE gaplan::gaplan)
set_target_properties(gaplan_python PROPERTIES OUTPUT_NAME gaplan
                      LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/python)

# Installed next to Debian's own Python packages under the prefix:
# PYTHONPATH=<prefix>/lib/python3/dist-packages (a /usr prefix needs no PYTHONPATH).
include(GNUInstallDirs)
set(GAPLAN_INSTALL_PYTHONDIR "lib/python3/dist-packages" CACHE STRING "Where cmake --install puts the Python module")
install(TARGETS gaplan_python LIBRARY DESTINATION ${GAPLAN_INSTALL_PYTHONDIR})
