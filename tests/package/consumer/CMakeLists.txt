# A tiny engine outside the tree that uses an installed Komorebi.
cmake_minimum_required(VERSION 3.25)
project(komorebi_consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
find_package(komorebi 0.1 REQUIRED)
add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE komorebi::komorebi)
target_compile_definitions(consumer PRIVATE KOMOREBI_GLSL_DIR="${KOMOREBI_GLSL_DIR}")
