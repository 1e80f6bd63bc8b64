#pragma once
// Reading a sun image file (--sun-image) into the pixels a sun::ShapeDesc takes, through
// OpenImageIO: the module itself reads no files, a host decodes images its own way.

#include "komorebi/sun/shape.hpp"

#include <string>

namespace kmr {

/// Reads a square image as linear luminance (0.2126 R + 0.7152 G + 0.0722 B for RGB(A),
/// the first channel otherwise; alpha ignored, no sRGB decode). Row 0 = top of the file.
/// Throws kmr::InputError naming the file when it is unreadable, empty, not square, larger
/// than 4096^2, or declares in its header more than it holds; sun::Shape::create checks the
/// pixel values.
sun::SunImage load_sun_image(const std::string& path);

/// A ShapeDesc of kind Image with `path`'s pixels and the given angular radius.
sun::ShapeDesc sun_image_shape(const std::string& path, double radius_deg = 0.2666);

} // namespace kmr
