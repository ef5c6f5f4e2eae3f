# The Python package gaplan: <build>/python/gaplan/{__init__.py, __init__.pyi, py.typed,
# _gaplan.*.so}, so `PYTHONPATH=<build>/python python3 -c 'import gaplan'` works.
pybind11_add_module(gaplan_python MODULE gaplan_py.cpp robot_py.cpp)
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

# The installed package finds the data installed beside it (cmake/install.cmake:
# <prefix>/share/gaplan) through _where.py, the path from its folder to share/gaplan;
# relative, so a prefix that is moved still works. The build tree's package has no
# _where.py and finds the source tree's data/ (python/gaplan/__init__.py, _data_dir).
if(IS_ABSOLUTE "${GAPLAN_INSTALL_PYTHONDIR}")
  set(GAPLAN_PY_SHARE "${CMAKE_INSTALL_FULL_DATADIR}/gaplan")
else()
  file(RELATIVE_PATH GAPLAN_PY_SHARE "/p/${GAPLAN_INSTALL_PYTHONDIR}/gaplan" "/p/${CMAKE_INSTALL_DATADIR}/gaplan")
endif()
configure_file(${CMAKE_CURRENT_SOURCE_DIR}/gaplan/_where.py.in ${CMAKE_BINARY_DIR}/python-install/_where.py @ONLY)
install(FILES ${CMAKE_BINARY_DIR}/python-install/_where.py DESTINATION ${GAPLAN_INSTALL_PYTHONDIR}/gaplan)
