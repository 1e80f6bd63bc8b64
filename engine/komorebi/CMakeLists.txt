# komorebi_core: the dappled-light passes (sun map, summed-area tables, sun kernel,
# ground map) and the light-space fit. Depends on vk, sun and scene.
# Each sun-kernel method is one file of src/methods/ (kernel_method.hpp lists them).
file(GLOB method_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/methods/*.cpp)
add_library(komorebi_core
  ${method_sources}
  src/light_space.cpp
  src/camera.cpp
  src/module.cpp
  src/frame_reuse.cpp
  src/level_reuse.cpp
  src/frame_submitter.cpp
  src/copy_pass.cpp
  src/work_list.cpp
  src/wind.cpp
  src/gpu_scene.cpp
  src/sun_map_pass.cpp
  src/sun_kernel_pass.cpp
  src/choose_method.cpp
  src/ground_map_pass.cpp
  src/cascades.cpp
  src/view_tiles_pass.cpp
  src/view_visibility_pass.cpp
  src/dappled_light.cpp
  src/lighting_pass.cpp
  src/image_io.cpp
  src/headless_renderer.cpp)
add_library(komorebi::core ALIAS komorebi_core)
target_include_directories(komorebi_core PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  # kernel_push.h: the compute shaders' push constants, shared with GLSL
  PRIVATE ${PROJECT_SOURCE_DIR}/shaders/common)
target_link_libraries(komorebi_core PUBLIC komorebi::vk komorebi::graph komorebi::profile komorebi::sun komorebi::scene glm::glm PRIVATE komorebi::oiio)
komorebi_warnings(komorebi_core)
