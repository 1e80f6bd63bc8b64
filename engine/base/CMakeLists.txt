# Header-only basics every module shares (error types, the version).
configure_file(version.hpp.in ${PROJECT_BINARY_DIR}/generated/include/komorebi/version.hpp @ONLY)
add_library(komorebi_base INTERFACE)
add_library(komorebi::base ALIAS komorebi_base)
target_include_directories(komorebi_base INTERFACE
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<BUILD_INTERFACE:${PROJECT_BINARY_DIR}/generated/include>)
