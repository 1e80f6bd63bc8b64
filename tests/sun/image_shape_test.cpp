// Image-defined suns: orientation (the asymmetric F), linear luminance, and bad files.
#include "komorebi/base/error.hpp"
#include "komorebi/harness/sun_image_file.hpp"
#include "komorebi/sun/shape.hpp"

#include <OpenImageIO/imageio.h>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <gtest/gtest.h>
#include <iterator>
#include <string>
#include <vector>

namespace {

using kmr::sun::Shape;
using kmr::sun::ShapeDesc;
using kmr::sun::ShapeKind;

// tests/data, compiled in by komorebi_add_test; KOMOREBI_TEST_DATA overrides it.
std::string data_path(const std::string& name) {
    const char* dir = std::getenv("KOMOREBI_TEST_DATA");
    return std::string(dir ? dir : KOMOREBI_TEST_DATA_DIR) + "/" + name;
}

std::string temp_path(const std::string& name) {
    return (std::filesystem::temp_directory_path() / ("kmr_sun_" + name)).string();
}

// Writes float pixels (w x h x nc) to `path` in the format its extension names.
std::string write_image(const std::string& name, int w, int h, int nc, const std::vector<float>& px,
                        OIIO::TypeDesc type = OIIO::TypeDesc::FLOAT) {
    const std::string path = temp_path(name);
    auto out = OIIO::ImageOutput::create(path);
    EXPECT_TRUE(out && out->open(path, OIIO::ImageSpec(w, h, nc, type)) &&
                out->write_image(OIIO::TypeDesc::FLOAT, px.data()) && out->close())
        << path;
    return path;
}

Shape image_shape(const std::string& path) {
    ShapeDesc d;
    d.kind = ShapeKind::Image;
    d.image = kmr::load_sun_image(path);
    return Shape::create(d);
}

TEST(ImageShape, FOrientation) {
    // sun_F.png: 16x16, stem at columns 3-5, top bar rows 0-2 reaching the top-right
    // pixel, middle bar rows 7-8 to column 11. Image top = +U, image right = +R.
    const Shape s = image_shape(data_path("sun_F.png"));
    const double h = s.half_extent();
    const double px = 2 * h / 16;
    auto at = [&](int row, int col) { return s.radiance(-h + (col + 0.5) * px, h - (row + 0.5) * px); };
    EXPECT_EQ(at(0, 15), 1.0); // top-right pixel -> (+R, +U)
    EXPECT_GT(s.radiance(0.95 * h, 0.95 * h), 0.0);
    EXPECT_EQ(s.radiance(-0.95 * h, 0.95 * h), 0.0);  // top-left: empty
    EXPECT_EQ(s.radiance(0.95 * h, -0.95 * h), 0.0);  // bottom-right: empty
    EXPECT_EQ(s.radiance(-0.95 * h, -0.95 * h), 0.0); // bottom-left: empty
    EXPECT_EQ(at(15, 4), 1.0);                        // foot of the stem
    EXPECT_EQ(at(7, 11), 1.0);                        // end of the middle bar
    EXPECT_EQ(at(7, 12), 0.0);
    EXPECT_EQ(s.radiance(1.01 * h, 0.0), 0.0); // outside the 2 alpha square

    // The kernel keeps the image's orientation: row 0 top, columns toward +R.
    const auto k = s.rasterize(16);
    EXPECT_GT(k.at(0, 15), 0.0);
    EXPECT_EQ(k.at(15, 15), 0.0);
    EXPECT_EQ(k.at(0, 0), 0.0);
    EXPECT_NEAR(k.weight_sum, 1.0, 1e-9);
    // 90 lit pixels of equal value: each cell holds 1/90.
    EXPECT_NEAR(k.at(0, 15), 1.0 / 90, 1e-12);
}

TEST(ImageShape, SampleAssetsLoad) {
    const std::string assets = data_path("../../samples/assets/");
    for (const char* name : {"sun_crescent.png", "sun_star.png"}) {
        const Shape s = image_shape(assets + name);
        EXPECT_FALSE(s.binary());
        EXPECT_NEAR(s.rasterize(32).weight_sum, 1.0, 1e-9) << name;
    }
}

TEST(ImageShape, LinearLuminanceWholeSquare) {
    // 2x2 RGB: red, green / blue, grey 8-bit 128. No sRGB decode: 128 -> 128/255.
    const std::vector<float> px = {1, 0, 0, 0, 1, 0, 0, 0, 1, 128.f / 255, 128.f / 255, 128.f / 255};
    const Shape s = image_shape(write_image("rgb.png", 2, 2, 3, px, OIIO::TypeDesc::UINT8));
    const double q = 0.5 * s.half_extent();
    EXPECT_NEAR(s.radiance(-q, q), 0.2126, 1e-6);
    EXPECT_NEAR(s.radiance(q, q), 0.7152, 1e-6);
    EXPECT_NEAR(s.radiance(-q, -q), 0.0722, 1e-6);
    EXPECT_NEAR(s.radiance(q, -q), 128.0 / 255, 1e-6);
    // Corners count: the whole square, not just the inscribed disk.
    EXPECT_GT(s.radiance(0.99 * s.half_extent(), 0.99 * s.half_extent()), 0.0);

    // RGBA: alpha is ignored and does not premultiply the colour.
    const std::vector<float> rgba = {0.5f, 0.5f, 0.5f, 0.0f};
    const Shape a = image_shape(write_image("rgba.exr", 1, 1, 4, rgba));
    EXPECT_NEAR(a.radiance(0, 0), 0.5, 1e-6);
}

std::string error_of(const std::string& path) {
    try {
        image_shape(path);
    } catch (const kmr::InputError& e) {
        return e.what();
    }
    return "(no error)";
}

TEST(ImageShape, RejectsBadImages) {
    const std::string missing = error_of(temp_path("does_not_exist.png"));
    EXPECT_NE(missing.find("sun image"), std::string::npos) << missing;
    EXPECT_NE(missing.find("cannot be read"), std::string::npos) << missing;

    const std::string empty_file = temp_path("empty.png");
    {
        std::FILE* f = std::fopen(empty_file.c_str(), "wb");
        std::fclose(f);
    }
    EXPECT_NE(error_of(empty_file).find("sun image"), std::string::npos);

    const std::string wide = error_of(write_image("wide.png", 8, 4, 1, std::vector<float>(32, 1.0f)));
    EXPECT_NE(wide.find("square"), std::string::npos) << wide;
    EXPECT_NE(wide.find("sun image"), std::string::npos) << wide;

    const std::string black = error_of(write_image("black.png", 4, 4, 3, std::vector<float>(48, 0.0f)));
    EXPECT_NE(black.find("all black"), std::string::npos) << black;

    std::vector<float> neg(16, 1.0f);
    neg[3] = -1.0f;
    EXPECT_NE(error_of(write_image("neg.exr", 4, 4, 1, neg)).find(">= 0"), std::string::npos);
    neg[3] = NAN;
    EXPECT_NE(error_of(write_image("nan.exr", 4, 4, 1, neg)).find("finite"), std::string::npos);
}

// The OpenEXR header walk (header_checks.cpp) passes what OpenImageIO writes and refuses a
// channel list whose declared size is not what OpenEXR reads (it reads up to the empty name).
TEST(ImageShape, RejectsExrHeadersOpenExrWouldReadDifferently) {
    const std::string good = write_image("good.exr", 4, 4, 3, std::vector<float>(48, 1.0f));
    EXPECT_EQ(error_of(good), "(no error)");
    std::ifstream in(good, std::ios::binary);
    std::string bytes((std::istreambuf_iterator<char>(in)), {});
    const size_t chlist = bytes.find(std::string("chlist\0", 7));
    ASSERT_NE(chlist, std::string::npos);
    const size_t size_at = chlist + 7;
    const auto declared = static_cast<uint8_t>(bytes[size_at]); // 3 channels: 55 bytes
    ASSERT_EQ(declared, 3 * 18 + 1);
    bytes[size_at] = static_cast<char>(declared + 1); // one byte more than the list takes
    bytes.insert(size_at + 4 + declared, 1, '\0');
    const std::string bad = temp_path("chlist.exr");
    std::ofstream(bad, std::ios::binary).write(bytes.data(), std::streamsize(bytes.size()));
    const std::string e = error_of(bad);
    EXPECT_NE(e.find("OpenEXR attribute 'channels' of type 'chlist' declares 56 bytes, but its "
                     "value takes 55"),
              std::string::npos)
        << e;
}

} // namespace
