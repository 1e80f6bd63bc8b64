# komorebi_vk: the Vulkan backend. Stands alone: depends on Vulkan, the embedded shaders
# and the shared error types, nothing else of the engine.
add_library(komorebi_vk
  src/check.cpp
  src/compute_kernel.cpp
  src/context.cpp
  src/deferred_uploads.cpp
  src/device_select.cpp
  src/pipeline.cpp
  src/required_features.cpp
  src/resources.cpp
  src/swapchain.cpp
  src/transfer.cpp)
add_library(komorebi::vk ALIAS komorebi_vk)
target_include_directories(komorebi_vk PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>)
target_link_libraries(komorebi_vk PUBLIC Vulkan::Vulkan komorebi::base PRIVATE komorebi::shaders)
komorebi_warnings(komorebi_vk)
