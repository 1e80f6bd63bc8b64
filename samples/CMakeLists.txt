add_library(komorebi_samples_common STATIC common/scene_setup.cpp)
target_include_directories(komorebi_samples_common PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/common)
target_link_libraries(komorebi_samples_common PUBLIC komorebi::core komorebi::scene)
komorebi_warnings(komorebi_samples_common)

find_package(CLI11 REQUIRED)
add_executable(komorebi-render render/main.cpp render/render_options.cpp)
target_link_libraries(komorebi-render PRIVATE komorebi_samples_common komorebi::core komorebi::graph
  komorebi::profile komorebi::reference CLI11::CLI11)
komorebi_warnings(komorebi-render)
