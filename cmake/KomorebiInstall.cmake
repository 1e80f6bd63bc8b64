# install() rules and the package config, so that an engine can use an installed tree:
#   find_package(komorebi 0.1 REQUIRED)
#   target_link_libraries(app PRIVATE komorebi::komorebi)
# The libraries are static; their private dependencies (Debian packages) are found again
# by komorebiConfig.cmake (third_party/dependencies.cmake finds them for the build). Every
# exported target requires cxx_std_20 of its users. The CPU reference (Embree) is a test
# tool and is not installed, nor is the harness (engine/harness: our apps' lit view,
# headless renderer and image files) or the module's private headers (engine/komorebi/src).
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

set(komorebi_install_targets
  komorebi_base komorebi_shaders komorebi_vk komorebi_graph_core komorebi_graph
  komorebi_profile komorebi_scene komorebi_sun komorebi_core)

# komorebi::komorebi: everything an engine links.
add_library(komorebi_all INTERFACE)
target_link_libraries(komorebi_all INTERFACE komorebi_core)
add_library(komorebi::komorebi ALIAS komorebi_all)
list(APPEND komorebi_install_targets komorebi_all)

foreach(target IN LISTS komorebi_install_targets)
  string(REGEX REPLACE "^komorebi_" "" export_name ${target})
  if(target STREQUAL "komorebi_all")
    set(export_name komorebi)
  endif()
  set_target_properties(${target} PROPERTIES EXPORT_NAME ${export_name})
  get_target_property(type ${target} TYPE)
  if(type STREQUAL "INTERFACE_LIBRARY")
    set(scope INTERFACE)
  else()
    set(scope PUBLIC)
  endif()
  target_include_directories(${target} ${scope} $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
  # The public headers are C++20 (defaulted operator== and operator<=>): the exported
  # targets carry the standard, so a consumer that sets none still compiles them.
  target_compile_features(${target} ${scope} cxx_std_20)
endforeach()

install(TARGETS ${komorebi_install_targets} EXPORT komorebiTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
  RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
# The libraries' headers; the embedded SPIR-V's registry (komorebi/shaders.hpp) is read only
# inside komorebi_vk and is not installed.
foreach(module base vk graph profile scene sun komorebi)
  install(DIRECTORY ${PROJECT_SOURCE_DIR}/engine/${module}/include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
endforeach()
install(FILES ${PROJECT_BINARY_DIR}/generated/include/komorebi/version.hpp DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/komorebi)
# The GLSL a receiver's shader includes to read dappled sun visibility.
install(FILES ${PROJECT_SOURCE_DIR}/engine/komorebi/include/komorebi/limits.h DESTINATION ${CMAKE_INSTALL_DATADIR}/komorebi/glsl/komorebi)
set(komorebi_glsl komorebi_visibility.glsl komorebi_cascades.glsl cascade_bindings.glsl cascade_blend.glsl
  off_ground_visibility.glsl slab_visibility.glsl light_space.glsl)
list(TRANSFORM komorebi_glsl PREPEND ${PROJECT_SOURCE_DIR}/shaders/common/)
install(FILES ${komorebi_glsl}
  DESTINATION ${CMAKE_INSTALL_DATADIR}/komorebi/glsl)

install(EXPORT komorebiTargets NAMESPACE komorebi:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/komorebi)
configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/komorebiConfig.cmake.in
  ${PROJECT_BINARY_DIR}/komorebiConfig.cmake INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/komorebi
  PATH_VARS CMAKE_INSTALL_DATADIR)
write_basic_package_version_file(${PROJECT_BINARY_DIR}/komorebiConfigVersion.cmake
  VERSION ${PROJECT_VERSION} COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/komorebiConfig.cmake ${PROJECT_BINARY_DIR}/komorebiConfigVersion.cmake
  ${PROJECT_SOURCE_DIR}/cmake/KomorebiSystemLibraries.cmake DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/komorebi)
