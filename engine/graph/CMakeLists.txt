# komorebi_graph: the frame graph. Two libraries, so the graph logic builds and is tested
# without a GPU:
#   komorebi_graph_core  declarations, compile steps (validate, cull, order, lifetimes,
#                        aliasing, barriers), text/DOT dumps. Vulkan headers only.
#   komorebi_graph       core + the executor that creates transients, binds aliased memory
#                        and records passes (links komorebi::vk).
add_library(komorebi_graph_core
  src/access.cpp
  src/formats.cpp
  src/graph.cpp
  src/compile.cpp
  src/validate.cpp
  src/aliasing.cpp
  src/barriers.cpp
  src/names.cpp
  src/dump.cpp
  src/traffic.cpp
  src/pass_context.cpp)
add_library(komorebi::graph_core ALIAS komorebi_graph_core)
target_include_directories(komorebi_graph_core PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>)
target_link_libraries(komorebi_graph_core PUBLIC komorebi::base Vulkan::Headers)
komorebi_warnings(komorebi_graph_core)

add_library(komorebi_graph src/executor.cpp)
add_library(komorebi::graph ALIAS komorebi_graph)
target_link_libraries(komorebi_graph PUBLIC komorebi_graph_core komorebi::vk)
komorebi_warnings(komorebi_graph)
