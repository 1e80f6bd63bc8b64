# A tiny engine outside the tree that uses an installed Komorebi. It sets no C++ standard
# on purpose: the exported targets carry cxx_std_20, so the compiler's default (gnu++17 for
# Debian 12's g++) is raised for anything that links komorebi::komorebi.
cmake_minimum_required(VERSION 3.25)
project(komorebi_consumer LANGUAGES CXX)
find_package(komorebi 0.1 REQUIRED)
add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE komorebi::komorebi)
target_compile_definitions(consumer PRIVATE KOMOREBI_GLSL_DIR="${KOMOREBI_GLSL_DIR}")
