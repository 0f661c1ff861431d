# sensorplan::urdfdom: urdfdom (the URDF parser of sensorplan::arm) as pkg-config finds it, since
# Debian's liburdfdom-dev ships urdfdom.pc but no CMake package. Used by this build and by the
# installed sensorplanConfig.cmake (the path of this machine is not baked into the exported targets).
# Sets sensorplan_urdfdom_FOUND.
# urdfdom.pc's -I is an unnormalised /usr/include ("<prefix>/lib/<arch>/pkgconfig/../../../include"):
# as an imported target's -isystem it would reorder the compiler's own search path and break
# libstdc++'s #include_next, so folders the compiler searches anyway are left out.
set(sensorplan_urdfdom_FOUND FALSE)
if(NOT TARGET sensorplan::urdfdom)
  find_package(PkgConfig QUIET)
  if(PKG_CONFIG_FOUND)
    pkg_check_modules(_sensorplan_urdfdom QUIET urdfdom)
  endif()
  if(_sensorplan_urdfdom_FOUND)
    set(_sensorplan_urdfdom_dirs "")
    foreach(_sensorplan_d IN LISTS _sensorplan_urdfdom_INCLUDE_DIRS)
      get_filename_component(_sensorplan_d "${_sensorplan_d}" REALPATH)
      if(NOT _sensorplan_d IN_LIST CMAKE_CXX_IMPLICIT_INCLUDE_DIRECTORIES)
        list(APPEND _sensorplan_urdfdom_dirs "${_sensorplan_d}")
      endif()
    endforeach()
    add_library(sensorplan::urdfdom INTERFACE IMPORTED)
    set_target_properties(sensorplan::urdfdom PROPERTIES
      INTERFACE_INCLUDE_DIRECTORIES "${_sensorplan_urdfdom_dirs}"
      INTERFACE_LINK_LIBRARIES "${_sensorplan_urdfdom_LINK_LIBRARIES}")
  endif()
endif()
if(TARGET sensorplan::urdfdom)
  set(sensorplan_urdfdom_FOUND TRUE)
endif()
