#include "komorebi/harness/sun_image_file.hpp"

#include "header_checks.hpp"
#include "komorebi/base/error.hpp"

#include <OpenImageIO/imageio.h>
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <memory>

namespace kmr {

namespace {

constexpr int kMaxSunImageSize = 4096;

} // namespace

sun::SunImage load_sun_image(const std::string& path) {
    const std::string what = "sun image '" + path + "': ";
    detail::check_declared_sizes(path, what);
    // Keep alpha unassociated: OIIO would otherwise premultiply RGB by alpha on read.
    OIIO::ImageSpec config;
    config.attribute("oiio:UnassociatedAlpha", 1);
    auto in = OIIO::ImageInput::open(path, &config);
    if (!in) throw InputError(what + "cannot be read (" + OIIO::geterror() + ")");
    const OIIO::ImageSpec& spec = in->spec();
    if (spec.width <= 0 || spec.height <= 0 || spec.nchannels <= 0)
        throw InputError(what + "is empty; a square image of at least 1x1 pixels is required");
    if (spec.width != spec.height)
        throw InputError(what + "must be square (it covers 2 alpha x 2 alpha), got " + std::to_string(spec.width) +
                         "x" + std::to_string(spec.height));
    // The header alone decides the allocation: a 23 kB PNG can claim 40000 x 40000 pixels
    // (18 GB as float), so the size is checked before anything is read. The kernel is
    // rasterized at 256^2; larger images add nothing.
    if (spec.width > kMaxSunImageSize)
        throw InputError(what + "is " + std::to_string(spec.width) + "x" + std::to_string(spec.height) +
                         "; sun images up to " + std::to_string(kMaxSunImageSize) + "x" +
                         std::to_string(kMaxSunImageSize) + " pixels are supported");
    const int w = spec.width;
    const int nc = spec.nchannels >= 3 ? 3 : 1; // luminance needs RGB at most; alpha and extras are ignored
    std::vector<float> pixels(static_cast<size_t>(w) * w * nc);
    if (!in->read_image(0, 0, 0, nc, OIIO::TypeDesc::FLOAT, pixels.data()))
        throw InputError(what + "cannot be decoded (" + in->geterror() + ")");
    in->close();

    std::vector<float> lum(static_cast<size_t>(w) * w);
    double total = 0.0;
    for (size_t i = 0; i < lum.size(); ++i) {
        const float* p = &pixels[i * nc];
        const double y = nc >= 3 ? 0.2126 * p[0] + 0.7152 * p[1] + 0.0722 * p[2] : p[0];
        if (!std::isfinite(y) || y < 0.0)
            throw InputError(what + "pixel values must be finite and >= 0 (linear radiance)");
        lum[i] = static_cast<float>(y);
        total += y;
    }
    if (!(total > 0.0)) throw InputError(what + "is all black; some pixel must be > 0");
    return {w, std::move(lum)};
}

sun::ShapeDesc sun_image_shape(const std::string& path, double radius_deg) {
    sun::ShapeDesc d;
    d.kind = sun::ShapeKind::Image;
    d.radius_deg = radius_deg;
    d.image = load_sun_image(path);
    return d;
}

} // namespace kmr
