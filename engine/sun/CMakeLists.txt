# komorebi_sun: the sun model (direction and observer frame, shapes, kernels and their
# separable / span decompositions). Pure CPU, no Vulkan.
add_library(komorebi_sun
  src/frame.cpp
  src/shape.cpp
  src/rasterize.cpp
  src/separable.cpp
  src/spans.cpp
  src/solar_position.cpp)
add_library(komorebi::sun ALIAS komorebi_sun)
target_include_directories(komorebi_sun PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>)
target_link_libraries(komorebi_sun
  PUBLIC glm::glm komorebi::base
  PRIVATE Eigen3::Eigen)
# libnova (Debian libnova-dev) for the solar ephemeris, komorebi::nova (cmake/KomorebiSystemLibraries.cmake).
target_link_libraries(komorebi_sun PRIVATE komorebi::nova)
komorebi_warnings(komorebi_sun)

# Generator of the small shaped-sun assets shipped in samples/assets and tests/data.
add_executable(komorebi_sun_images tools/make_sun_images.cpp)
target_link_libraries(komorebi_sun_images PRIVATE komorebi::oiio)
komorebi_warnings(komorebi_sun_images)
