#pragma once
// Loading sun images (private to komorebi_sun).

#include <string>
#include <vector>

namespace kmr::sun::detail {

/// Reads a square image as linear luminance (0.2126 R + 0.7152 G + 0.0722 B for RGB(A),
/// the first channel otherwise; alpha ignored, no sRGB decode). Row 0 = top of the file.
/// Throws kmr::InputError naming image_path when unreadable, empty, not square, negative,
/// non-finite or all black.
std::vector<float> load_sun_image(const std::string& path, int& size);

} // namespace kmr::sun::detail
