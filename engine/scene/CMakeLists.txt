# Scene data, glTF input/output and the procedural test scenes.
add_library(komorebi_scene
  src/scene.cpp
  src/gltf_accessor.cpp
  src/gltf_guards.cpp
  src/gltf_load.cpp
  src/gltf_save.cpp
  src/derived_wind.cpp
  src/mesh_build.cpp
  src/leaf_texture.cpp
  src/procedural_plates.cpp
  src/procedural_tree.cpp
  src/lawn.cpp
  src/procedural_garden.cpp
  src/terrain.cpp
  src/procedural_forest.cpp
  src/builtin_scenes.cpp
  src/ground.cpp
)
add_library(komorebi::scene ALIAS komorebi_scene)
target_include_directories(komorebi_scene PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>)
target_link_libraries(komorebi_scene PUBLIC glm::glm komorebi::base
  PRIVATE TinyGLTF::TinyGLTF komorebi::stb)
komorebi_warnings(komorebi_scene)
