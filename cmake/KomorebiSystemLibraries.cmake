# The Debian libraries that ship no CMake config, as imported targets found by name on the
# machine that configures: komorebi::stb (libstb-dev: stb_image_write for the scene's glTF
# images) and komorebi::nova (libnova-dev: the solar ephemeris). Included by the build
# (third_party/dependencies.cmake) and by the installed package's komorebiConfig.cmake, so the
# exported static libraries name these targets, never a path of the machine that built them.
include_guard(GLOBAL)

function(komorebi_system_library target library header package)
  if(TARGET ${target})
    return()
  endif()
  string(MAKE_C_IDENTIFIER "${target}" var)
  find_library(${var}_LIBRARY NAMES ${library})
  find_path(${var}_INCLUDE_DIR ${header})
  if(NOT ${var}_LIBRARY OR NOT ${var}_INCLUDE_DIR)
    message(FATAL_ERROR "komorebi needs lib${library} (${header}); on Debian: apt-get install ${package}")
  endif()
  add_library(${target} UNKNOWN IMPORTED)
  set_target_properties(${target} PROPERTIES IMPORTED_LOCATION "${${var}_LIBRARY}"
                                             INTERFACE_INCLUDE_DIRECTORIES "${${var}_INCLUDE_DIR}")
endfunction()

komorebi_system_library(komorebi::stb stb stb/stb_image_write.h libstb-dev)
komorebi_system_library(komorebi::nova nova libnova/solar.h libnova-dev)
