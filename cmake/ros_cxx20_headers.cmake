# ROS 1 headers that compile as C++20 (issue 26, item 6: one standard for every object).
#
# Debian's ROS 1 message headers (gencpp 0.6) and ros/serialization.h name an allocator's
# `ContainerAllocator::template rebind<T>::other`, a member C++20 removed from
# std::allocator. gencpp 0.7 writes `std::allocator_traits<ContainerAllocator>::template
# rebind_alloc<T>` instead: the same type (std::allocator<T>) by a name C++20 keeps. This
# makes that one change, at configure time, in a copy of each header that needs it:
#
#   gaplan_ros_cxx20_headers(<include root> <output dir>)
#
# copies every header of the message and service packages (<root>/*_msgs, *_srvs,
# roscpp) and <root>/ros/serialization.h that names `rebind<` into <output dir>, with the
# rebind spelled the C++20 way and its quoted includes of its own folder made <pkg/file.h>
# (the copy is not beside them). The output dir goes first on the include path (SYSTEM,
# BEFORE), so each such header is found there, and every other one in <root> as before.
# The types are unchanged, so objects built with the copies link with Debian's libraries.
# A header whose rebinds are not all of that form stops the configure: a new gencpp is
# then to be looked at, not patched blindly. Files are written only when they change, so
# a re-configure rebuilds nothing.
function(gaplan_ros_cxx20_headers root out)
  file(GLOB _headers ${root}/*_msgs/*.h ${root}/*_srvs/*.h ${root}/roscpp/*.h)
  list(APPEND _headers ${root}/ros/serialization.h)
  set(_count 0)
  foreach(h IN LISTS _headers)
    if(NOT EXISTS ${h})
      continue()
    endif()
    file(READ ${h} _text)
    string(FIND "${_text}" "template rebind<" _at)
    if(_at EQUAL -1)
      continue()
    endif()
    file(RELATIVE_PATH _rel ${root} ${h})
    get_filename_component(_pkg ${_rel} DIRECTORY)
    string(REGEX MATCHALL "template rebind<" _rebinds "${_text}")
    string(REGEX MATCHALL "::other" _others "${_text}")
    list(LENGTH _rebinds _n_rebinds)
    list(LENGTH _others _n_others)
    string(REGEX REPLACE "([A-Za-z_][A-Za-z_0-9]*)::template rebind<"
                         "std::allocator_traits<\\1>::template rebind_alloc<" _text "${_text}")
    string(REGEX MATCHALL "std::allocator_traits<[A-Za-z_][A-Za-z_0-9]*>::template rebind_alloc<"
                          _done "${_text}")
    list(LENGTH _done _n_done)
    if(NOT _n_rebinds EQUAL _n_others OR NOT _n_done EQUAL _n_rebinds)
      message(FATAL_ERROR "gaplan: ${h}: ${_n_rebinds} `template rebind<`, ${_n_others} `::other`, "
                          "${_n_done} rewritten; not the gencpp 0.6 form this rewrite knows")
    endif()
    string(REPLACE "::other" "" _text "${_text}")
    # Quoted includes of the header's own folder: found there no more, so named by package.
    string(REGEX MATCHALL "#include \"[^\"/]+\"" _quoted "${_text}")
    foreach(q IN LISTS _quoted)
      string(REGEX REPLACE "#include \"([^\"/]+)\"" "\\1" _name "${q}")
      if(EXISTS ${root}/${_pkg}/${_name})
        string(REPLACE "${q}" "#include <${_pkg}/${_name}>" _text "${_text}")
      endif()
    endforeach()
    get_filename_component(_dir ${out}/${_rel} DIRECTORY)
    file(MAKE_DIRECTORY ${_dir})
    file(WRITE ${out}/.tmp/${_rel} "${_text}")
    file(COPY_FILE ${out}/.tmp/${_rel} ${out}/${_rel} ONLY_IF_DIFFERENT)
    math(EXPR _count "${_count} + 1")
  endforeach()
  file(REMOVE_RECURSE ${out}/.tmp)
  message(STATUS "gaplan: ${_count} ROS headers rewritten for C++20 into ${out}")
endfunction()
