find_package(glfw3 3.3 REQUIRED)
add_library(komorebi_samples_common STATIC common/scene_setup.cpp common/window.cpp)
target_include_directories(komorebi_samples_common PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/common)
target_link_libraries(komorebi_samples_common PUBLIC komorebi::core komorebi::scene glfw)
komorebi_warnings(komorebi_samples_common)

find_package(CLI11 REQUIRED)
add_executable(komorebi-render render/main.cpp render/render_options.cpp)
target_link_libraries(komorebi-render PRIVATE komorebi_samples_common komorebi::core komorebi::graph
  komorebi::profile komorebi::reference CLI11::CLI11)
komorebi_warnings(komorebi-render)

add_executable(komorebi-walkthrough walkthrough/main.cpp)
target_link_libraries(komorebi-walkthrough PRIVATE komorebi_samples_common komorebi::core komorebi::graph CLI11::CLI11)
komorebi_warnings(komorebi-walkthrough)
