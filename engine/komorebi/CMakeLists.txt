# komorebi_core: the dappled-light module. include/komorebi/ is its public API (what a host
# includes, and all that is installed); src/ holds its layers, each including only those after
# it (src/README.md): module/ (kmr::Module, what it keeps between frames), frame/ (the passes
# one frame declares), methods/ (one file per sun-kernel method, listed by KMR_KERNEL_METHODS in
# settings.hpp), passes/ (each pass's pipelines and recording), casters/ (the uploaded scene and
# its levels of detail) and plan/ (the CPU-side plan: light spaces, cascades, methods, slabs).
file(GLOB_RECURSE core_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(komorebi_core ${core_sources})
add_library(komorebi::core ALIAS komorebi_core)
target_include_directories(komorebi_core
  PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src
  # kernel_push.h: the compute shaders' push constants, shared with GLSL
  ${PROJECT_SOURCE_DIR}/shaders/common)
target_link_libraries(komorebi_core
  PUBLIC komorebi::graph komorebi::vk komorebi::sun komorebi::scene glm::glm
  PRIVATE komorebi::profile komorebi::shaders meshoptimizer::meshoptimizer)
komorebi_warnings(komorebi_core)

# komorebi::core_internal: the private headers of src/, for our harness, tests and
# benchmark (never installed, never for a host).
add_library(komorebi_core_internal INTERFACE)
add_library(komorebi::core_internal ALIAS komorebi_core_internal)
target_include_directories(komorebi_core_internal INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/src ${PROJECT_SOURCE_DIR}/shaders/common)
target_link_libraries(komorebi_core_internal INTERFACE komorebi_core komorebi::vk komorebi::profile komorebi::scene komorebi::shaders)
