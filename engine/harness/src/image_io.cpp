#include "komorebi/harness/image_io.hpp"

#include "komorebi/base/error.hpp"

#include <OpenImageIO/imageio.h>

namespace kmr {

namespace {

void write(const std::string& path, const OIIO::ImageSpec& spec, OIIO::TypeDesc type, const void* data) {
    auto out = OIIO::ImageOutput::create(path);
    if (!out) throw InputError("cannot write '" + path + "': " + OIIO::geterror());
    if (!out->open(path, spec) || !out->write_image(type, data) || !out->close())
        throw InputError("cannot write '" + path + "': " + out->geterror());
}

} // namespace

void write_exr(const std::string& path, const FloatImage& image) {
    OIIO::ImageSpec spec(static_cast<int>(image.width), static_cast<int>(image.height), 1, OIIO::TypeDesc::FLOAT);
    spec.channelnames = {"V"};
    write(path, spec, OIIO::TypeDesc::FLOAT, image.values.data());
}

void write_view_exr(const std::string& path, const FloatImage& visibility, const std::vector<float>& positions) {
    const size_t n = size_t(visibility.width) * visibility.height;
    if (visibility.values.size() != n || positions.size() != 4 * n)
        throw RuntimeError("write_view_exr: " + std::to_string(n) + " pixels, but the channels do not match");
    constexpr size_t kChannels = 6;
    std::vector<float> out(kChannels * n);
    for (size_t i = 0; i < n; ++i) {
        float* pixel = &out[kChannels * i];
        const float* xyzw = &positions[4 * i];
        const bool surface = xyzw[3] > 0.5f;
        pixel[0] = visibility.values[i];
        for (size_t c = 0; c < 3; ++c)
            pixel[1 + c] = xyzw[c];
        pixel[4] = surface ? 1.0f : 0.0f;
        pixel[5] = surface ? xyzw[3] - 1.0f : -1.0f; // w = 1 + the level on a surface
    }
    OIIO::ImageSpec spec(int(visibility.width), int(visibility.height), int(kChannels), OIIO::TypeDesc::FLOAT);
    spec.channelnames = {"V", "X", "Y", "Z", "A", "L"};
    spec.alpha_channel = -1; // A marks surfaces; it is not a coverage to premultiply by
    write(path, spec, OIIO::TypeDesc::FLOAT, out.data());
}

FloatImage read_float_image(const std::string& path) {
    auto in = OIIO::ImageInput::open(path);
    if (!in) throw InputError("cannot read '" + path + "': " + OIIO::geterror());
    const OIIO::ImageSpec& spec = in->spec();
    FloatImage image;
    image.width = static_cast<uint32_t>(spec.width);
    image.height = static_cast<uint32_t>(spec.height);
    std::vector<float> all(size_t(spec.width) * spec.height * spec.nchannels);
    if (!in->read_image(0, 0, 0, spec.nchannels, OIIO::TypeDesc::FLOAT, all.data()))
        throw InputError("cannot read '" + path + "': " + in->geterror());
    image.values.resize(size_t(spec.width) * spec.height);
    for (size_t i = 0; i < image.values.size(); ++i)
        image.values[i] = all[i * spec.nchannels];
    return image;
}

void write_png(const std::string& path, uint32_t width, uint32_t height, const uint8_t* rgba) {
    OIIO::ImageSpec spec(static_cast<int>(width), static_cast<int>(height), 4, OIIO::TypeDesc::UINT8);
    write(path, spec, OIIO::TypeDesc::UINT8, rgba);
}

} // namespace kmr
