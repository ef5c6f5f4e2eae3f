# The Python package gaplan: <build>/python/gaplan/{__init__.py, __init__.pyi, py.typed,
# _gaplan.*.so}, so `PYTHONPATH=<build>/python python3 -c 'import gaplan'` works.
pybind11_add_module(gaplan_python MODULE gaplan_py.cpp)
target_link_libraries(gaplan_python PRIVATE gaplan::gaplan)
set_target_properties(gaplan_python PROPERTIES OUTPUT_NAME _gaplan
                      LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/python/gaplan)
set(_gaplan_py_files __init__.py __init__.pyi py.typed)
foreach(f IN LISTS _gaplan_py_files)
  configure_file(${CMAKE_CURRENT_SOURCE_DIR}/gaplan/${f} ${CMAKE_BINARY_DIR}/python/gaplan/${f} COPYONLY)
endforeach()

# Installed into the interpreter's own site directory under the prefix, asked of its
# sysconfig here: Debian's python3 searches P/lib/python3.11/dist-packages for P = /usr/local
# and /usr (not P/lib/python3/dist-packages, which it searches only for /usr). Debian's
# default scheme (posix_local) puts "local/" in front for any base; that part is dropped,
# as the prefix is chosen at install time (cmake --install --prefix P).
# A build tree configured before this rule holds the old default (lib/python3/dist-packages,
# with the old help text): that value is recomputed, a value given with -D is kept.
get_property(_gaplan_pyhelp CACHE GAPLAN_INSTALL_PYTHONDIR PROPERTY HELPSTRING)
if(_gaplan_pyhelp STREQUAL "Where cmake --install puts the Python module")
  unset(GAPLAN_INSTALL_PYTHONDIR CACHE)
endif()
if(NOT DEFINED GAPLAN_INSTALL_PYTHONDIR)
  execute_process(
    COMMAND ${Python_EXECUTABLE} -c
            "import os, sysconfig; b = '/gaplan-base'; p = os.path.relpath(sysconfig.get_path('platlib', vars={'base': b, 'platbase': b}), b); print(p[len('local/'):] if p.startswith('local/') else p)"
    OUTPUT_VARIABLE _gaplan_pydir OUTPUT_STRIP_TRAILING_WHITESPACE RESULT_VARIABLE _gaplan_pyrc)
  if(NOT _gaplan_pyrc EQUAL 0 OR _gaplan_pydir STREQUAL "")
    message(FATAL_ERROR "gaplan: cannot ask ${Python_EXECUTABLE} for its site directory")
  endif()
  set(GAPLAN_INSTALL_PYTHONDIR "${_gaplan_pydir}" CACHE STRING
      "Where cmake --install puts the Python package, relative to the prefix")
endif()
message(STATUS "gaplan: the Python package installs into <prefix>/${GAPLAN_INSTALL_PYTHONDIR}")
install(TARGETS gaplan_python LIBRARY DESTINATION ${GAPLAN_INSTALL_PYTHONDIR}/gaplan)
list(TRANSFORM _gaplan_py_files PREPEND ${CMAKE_CURRENT_SOURCE_DIR}/gaplan/)
install(FILES ${_gaplan_py_files} DESTINATION ${GAPLAN_INSTALL_PYTHONDIR}/gaplan)
