# Every stage file in shaders/passes, shaders/methods (mirroring engine/komorebi/src), shaders/harness
# (our lit view) and shaders/vk (the device self-test) is compiled at build time and embedded into
# the komorebi_shaders library by its file name, so programs and installed consumers never look for
# .spv files on disk. Shared code lives in shaders/common/ and is pulled in with #include.
set(stage_sources)
foreach(dir passes methods harness vk)
  file(GLOB dir_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/*.comp
    ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/*.vert ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/*.frag)
  list(APPEND stage_sources ${dir_sources})
endforeach()
komorebi_add_shaders(TARGET komorebi_spirv SOURCES ${stage_sources}
  # komorebi/limits.h: the limits C++ and GLSL share
  INCLUDE_DIRS ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_CURRENT_SOURCE_DIR}/common ${PROJECT_SOURCE_DIR}/engine/komorebi/include)

set(spv_files)
foreach(src IN LISTS stage_sources)
  get_filename_component(name ${src} NAME)
  list(APPEND spv_files ${PROJECT_BINARY_DIR}/shaders/${name}.spv)
endforeach()
set(embedded ${CMAKE_CURRENT_BINARY_DIR}/embedded_shaders.cpp)
add_custom_command(
  OUTPUT ${embedded}
  COMMAND ${CMAKE_COMMAND} -DOUTPUT=${embedded} "-DINPUTS=${spv_files}"
          -P ${PROJECT_SOURCE_DIR}/cmake/EmbedSpirv.cmake
  DEPENDS ${spv_files} ${PROJECT_SOURCE_DIR}/cmake/EmbedSpirv.cmake
  COMMENT "Embedding SPIR-V"
  VERBATIM)

add_library(komorebi_shaders ${embedded} src/registry.cpp)
add_library(komorebi::shaders ALIAS komorebi_shaders)
target_include_directories(komorebi_shaders PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>)
add_dependencies(komorebi_shaders komorebi_spirv)
