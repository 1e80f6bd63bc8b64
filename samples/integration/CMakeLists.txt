# Engine-integration samples: (a) inside the project's render graph, (b) a host that owns
# its device and records its own command buffers, (d) a host's frame with render passes: its
# depth pre-pass, the module's per-pixel passes on that depth, its lit pass loading it. Both create their device, images and
# read-backs with plain Vulkan (host_vulkan_device.cpp, PNG through stb_image_write) and
# use only the public API; the host's ground shader includes komorebi_visibility.glsl.
komorebi_add_shaders(TARGET komorebi_integration_shaders SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/host_ground.comp
  ${CMAKE_CURRENT_SOURCE_DIR}/host_scene.vert ${CMAKE_CURRENT_SOURCE_DIR}/host_lit.frag
  INCLUDE_DIRS ${PROJECT_SOURCE_DIR}/shaders/common)
add_library(komorebi_integration_common STATIC host_ground.cpp host_renderer.cpp host_vulkan_device.cpp)
target_link_libraries(komorebi_integration_common PUBLIC komorebi::core PRIVATE komorebi::stb)
komorebi_warnings(komorebi_integration_common)
foreach(kind graph host frame)
  add_executable(komorebi-integration-${kind} integration_${kind}.cpp)
  target_link_libraries(komorebi-integration-${kind} PRIVATE komorebi_integration_common)
  target_compile_definitions(komorebi-integration-${kind} PRIVATE KOMOREBI_SAMPLE_SPIRV_DIR="${PROJECT_BINARY_DIR}/shaders")
  add_dependencies(komorebi-integration-${kind} komorebi_integration_shaders)
  komorebi_warnings(komorebi-integration-${kind})
endforeach()
