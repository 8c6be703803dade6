# Shared by legik's own build and its installed package config (one implementation of the fix).
# Debian 12's mujocoConfig.cmake (libmujoco-dev 2.2.2) lists /usr/include/libqhull_r/ among
# mujoco::mujoco's include directories; without libqhull-dev that directory does not exist and
# CMake refuses every target linking mujoco::mujoco. MuJoCo's public headers do not include
# qhull, so keeping only the directories that exist is safe. (Its config also needs OpenGL,
# i.e. libgl-dev, through find_dependency(OpenGL).)
function(legik_prune_mujoco_include_dirs)
  get_target_property(_mj_inc mujoco::mujoco INTERFACE_INCLUDE_DIRECTORIES)
  if(NOT _mj_inc)
    return()
  endif()
  set(_mj_keep)
  foreach(_d IN LISTS _mj_inc)
    if(EXISTS "${_d}")
      list(APPEND _mj_keep "${_d}")
    endif()
  endforeach()
  set_target_properties(mujoco::mujoco PROPERTIES INTERFACE_INCLUDE_DIRECTORIES "${_mj_keep}")
endfunction()
