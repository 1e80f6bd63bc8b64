cmake_minimum_required(VERSION 3.25)
project(komorebi VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/lib)
set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/lib)

option(KOMOREBI_BUILD_TESTS "Build the test suite" ON)
option(KOMOREBI_BUILD_SAMPLES "Build the sample programs" ON)
option(KOMOREBI_BUILD_BENCHMARKS "Build komorebi-bench (needs the samples: their cameras)" ON)

find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM)
  set(CMAKE_CXX_COMPILER_LAUNCHER ${CCACHE_PROGRAM})
  set(CMAKE_C_COMPILER_LAUNCHER ${CCACHE_PROGRAM})
endif()

# Every dependency is a Debian 12 package, found in third_party/dependencies.cmake (the
# manifest: third_party/README.md).
include(third_party/dependencies.cmake)
include(cmake/KomorebiWarnings.cmake)
include(cmake/KomorebiShaders.cmake)

add_subdirectory(shaders)
add_subdirectory(engine/base)
add_subdirectory(engine/vk)
add_subdirectory(engine/profile)
add_subdirectory(engine/graph)
add_subdirectory(engine/scene)
add_subdirectory(engine/sun)
add_subdirectory(engine/reference)
add_subdirectory(engine/komorebi)
add_subdirectory(engine/harness)

if(KOMOREBI_BUILD_SAMPLES)
  add_subdirectory(samples)
  add_subdirectory(samples/integration)
endif()
if(KOMOREBI_BUILD_BENCHMARKS)
  if(NOT KOMOREBI_BUILD_SAMPLES)
    message(FATAL_ERROR "KOMOREBI_BUILD_BENCHMARKS needs KOMOREBI_BUILD_SAMPLES: the view rows stand where the samples' cameras do")
  endif()
  add_subdirectory(benchmarks)
endif()

include(cmake/KomorebiInstall.cmake)

if(KOMOREBI_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
