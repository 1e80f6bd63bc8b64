add_library(komorebi_samples_common STATIC common/scene_setup.cpp common/option_values.cpp common/window.cpp)
target_include_directories(komorebi_samples_common PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/common)
target_link_libraries(komorebi_samples_common PUBLIC komorebi::harness komorebi::scene glfw)
komorebi_warnings(komorebi_samples_common)

add_executable(komorebi-render render/main.cpp render/render_options.cpp)
target_link_libraries(komorebi-render PRIVATE komorebi_samples_common komorebi::harness komorebi::graph
  komorebi::profile komorebi::reference komorebi::scene CLI11::CLI11)
komorebi_warnings(komorebi-render)

# The walkthrough's parts as a library, so tests/walkthrough can check them without a window.
add_library(komorebi_walkthrough STATIC
  walkthrough/options.cpp walkthrough/walk_settings.cpp walkthrough/sun_setup.cpp walkthrough/stage.cpp
  walkthrough/camera_path.cpp walkthrough/camera_controller.cpp walkthrough/frame_stats.cpp
  walkthrough/readback.cpp walkthrough/contact_sheet.cpp walkthrough/scene_renderer.cpp walkthrough/hud.cpp
  walkthrough/window_app.cpp walkthrough/headless_app.cpp walkthrough/animation.cpp)
target_include_directories(komorebi_walkthrough PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/walkthrough)
target_link_libraries(komorebi_walkthrough PUBLIC komorebi_samples_common komorebi_imgui_backends komorebi::harness
  komorebi::graph komorebi::profile PRIVATE CLI11::CLI11 komorebi::oiio)
target_compile_definitions(komorebi_walkthrough PRIVATE KOMOREBI_ASSETS_DIR="${CMAKE_CURRENT_SOURCE_DIR}/assets")
komorebi_warnings(komorebi_walkthrough)

add_executable(komorebi-walkthrough walkthrough/main.cpp)
target_link_libraries(komorebi-walkthrough PRIVATE komorebi_walkthrough)
komorebi_warnings(komorebi-walkthrough)
