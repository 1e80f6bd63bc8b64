# Header-only basics every module shares (error types).
add_library(komorebi_base INTERFACE)
add_library(komorebi::base ALIAS komorebi_base)
target_include_directories(komorebi_base INTERFACE $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>)
