# komorebi_reference: CPU ray-traced ground truth (Embree 3) for the sun-kernel pass.
add_library(komorebi_reference
  src/embree_scene.cpp
  src/visibility.cpp)
add_library(komorebi::reference ALIAS komorebi_reference)
target_include_directories(komorebi_reference PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>)
target_link_libraries(komorebi_reference
  PUBLIC komorebi::scene komorebi::sun
  PRIVATE embree Threads::Threads)
komorebi_warnings(komorebi_reference)
