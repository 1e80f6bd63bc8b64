# komorebi_sun: the sun model (direction and observer frame, shapes, kernels and their
# separable / span decompositions). Pure CPU, no Vulkan.
# Debian's OpenImageIO::OpenImageIO lists the absent /usr/include/opencv4 as an include
# directory, which CMake rejects; link its library file plus OpenImageIO_Util (which carries
# the real usage requirements) instead. The headers live in /usr/include.
if(NOT TARGET komorebi_sun_oiio)
  add_library(komorebi_sun_oiio INTERFACE)
  target_link_libraries(komorebi_sun_oiio INTERFACE
    $<TARGET_FILE:OpenImageIO::OpenImageIO> OpenImageIO::OpenImageIO_Util)
endif()

add_library(komorebi_sun
  src/frame.cpp
  src/shape.cpp
  src/image_io.cpp
  src/rasterize.cpp
  src/separable.cpp
  src/spans.cpp)
add_library(komorebi::sun ALIAS komorebi_sun)
target_include_directories(komorebi_sun PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
target_link_libraries(komorebi_sun
  PUBLIC glm::glm komorebi::base
  PRIVATE Eigen3::Eigen komorebi_sun_oiio)
komorebi_warnings(komorebi_sun)

# Generator of the small shaped-sun assets shipped in samples/assets and tests/data.
add_executable(komorebi_sun_images tools/make_sun_images.cpp)
target_link_libraries(komorebi_sun_images PRIVATE komorebi_sun_oiio)
komorebi_warnings(komorebi_sun_images)
