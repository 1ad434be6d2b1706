# Shared by every package of the LLAMA stack (installed with llama_description).
#
# llama_core_libraries(<out_var> <pkg>...)
#   Collects the ROS-free core libraries (<pkg>_core) that the given catkin
#   packages export, without their ROS libraries, so that a package's own
#   <pkg>_core target links no catkin library. Call after
#   find_package(catkin REQUIRED COMPONENTS <pkg>...).
function(llama_core_libraries out_var)
  set(result "")
  foreach(pkg ${ARGN})
    foreach(lib ${${pkg}_LIBRARIES})
      if(lib MATCHES "/lib${pkg}_core\\.(so|a)$")
        list(APPEND result ${lib})
      endif()
    endforeach()
  endforeach()
  list(REMOVE_DUPLICATES result)
  set(${out_var} ${result} PARENT_SCOPE)
endfunction()

# The warning and language settings every package of the stack builds with.
macro(llama_default_build_settings)
  if(NOT CMAKE_BUILD_TYPE)
    set(CMAKE_BUILD_TYPE Release)
  endif()
  set(CMAKE_CXX_STANDARD 17)
  set(CMAKE_CXX_STANDARD_REQUIRED ON)
  add_compile_options(-Wall -Wextra)
  # Installed executables find the stack's libraries (their own package's and their
  # dependencies' install lib dirs) without relying on LD_LIBRARY_PATH, e.g. when a
  # test runs an installed tool from catkin's devel-space environment.
  set(CMAKE_INSTALL_RPATH "${CMAKE_INSTALL_PREFIX}/lib")
  set(CMAKE_INSTALL_RPATH_USE_LINK_PATH TRUE)
endmacro()
