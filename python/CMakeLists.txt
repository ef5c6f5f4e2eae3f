# The Python module: `PYTHONPATH=<build>/python python3 -c 'import gaplan'`.
pybind11_add_module(gaplan_python MODULE gaplan_py.cpp)
target_link_libraries(gaplan_python PRIVATE gaplan::gaplan)
set_target_properties(gaplan_python PROPERTIES OUTPUT_NAME gaplan
                      LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/python)
