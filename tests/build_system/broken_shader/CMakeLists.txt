# A project with one broken shader, built by tests/build_system/broken_shader_test.sh:
# the build must fail and name the file and the line.
cmake_minimum_required(VERSION 3.25)
project(broken_shader NONE)
find_program(GLSLANG_VALIDATOR glslangValidator REQUIRED)
include(${KOMOREBI_SOURCE_DIR}/cmake/KomorebiShaders.cmake)
komorebi_add_shaders(TARGET broken SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/broken.comp)
