#pragma once
// Files the module writes and reads, through OpenImageIO: ground visibility maps as
// single-channel float OpenEXR (docs/design.md#ground-visibility-maps), pictures as PNG.

#include <cstdint>
#include <string>
#include <vector>

namespace kmr {

/// A W x H single-channel float raster, row 0 first (the north edge for ground maps).
struct FloatImage {
    uint32_t width = 0;
    uint32_t height = 0;
    std::vector<float> values;
    float at(uint32_t x, uint32_t y) const { return values[size_t(y) * width + x]; }
};

/// Writes `image` as one-channel float OpenEXR ("V"). Throws kmr::InputError naming the
/// path when it cannot be written.
void write_exr(const std::string& path, const FloatImage& image);
/// Writes a view's per-pixel visibility as float OpenEXR channels V, X, Y, Z, A, L: V (before
/// n.L), the world position (metres) of the surface each pixel centre sees, A = 1 there, and
/// L the cascade level that served it plus the next level's share (1.25: level 1 with a
/// quarter of level 2; the level count: the far field alone); the sky has V = 1,
/// X = Y = Z = 0, A = 0 and L = -1. `positions` holds x, y, z, w per pixel as
/// ViewFrame::positions does (w = 0 sky, 1 + L on a surface).
void write_view_exr(const std::string& path, const FloatImage& visibility, const std::vector<float>& positions);
/// Reads channel 0 of any image OpenImageIO reads, as float. Throws kmr::InputError.
FloatImage read_float_image(const std::string& path);
/// Writes tightly packed RGBA8 pixels as PNG. Throws kmr::InputError.
void write_png(const std::string& path, uint32_t width, uint32_t height, const uint8_t* rgba);

} // namespace kmr
