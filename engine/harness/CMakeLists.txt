# komorebi_harness: what our own apps, tests and benchmark need around the module and a host
# would bring itself: the lit view (depth pre-pass and lighting of the scene), the headless
# renderer, the one-command-buffer frame submitter, and image files through OpenImageIO
# (maps, pictures, sun images). Not installed: an engine has its own of each.
file(GLOB harness_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(komorebi_harness ${harness_sources})
add_library(komorebi::harness ALIAS komorebi_harness)
target_include_directories(komorebi_harness PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(komorebi_harness PUBLIC komorebi::core_internal komorebi::profile PRIVATE komorebi::oiio)
komorebi_warnings(komorebi_harness)
