#include "image_io.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <iterator>
#include <memory>

#include <OpenImageIO/imageio.h>

#include "komorebi/base/error.hpp"

namespace kmr::sun::detail {

namespace {

constexpr int kMaxSunImageSize = 4096;

/// OpenEXR 3.1 allocates and fills each header attribute at the size the file declares before
/// it notices the file is shorter: a 403-byte file made OpenImageIO (and oiiotool) touch 2 GB
/// (found by fuzz_sun_image). Walk the header(s) first and refuse sizes past the end of file.
/// The same trap in PNG: a 234-byte file whose tEXt chunk declares 2 GB made libpng, through
/// OpenImageIO, touch 2 GB. Chunk lengths past the end of file are refused.
void check_png_chunks(const std::vector<char>& bytes, const std::string& what) {
    size_t at = 8;
    while (at + 8 <= bytes.size()) {
        const auto* b = reinterpret_cast<const uint8_t*>(&bytes[at]);
        const uint32_t length = uint32_t(b[0]) << 24 | uint32_t(b[1]) << 16 | uint32_t(b[2]) << 8 | b[3];
        const std::string type(&bytes[at + 4], 4);
        if (length > bytes.size() - at - 8)
            throw InputError(what + "PNG chunk '" + type + "' claims " + std::to_string(length) +
                             " bytes, the file has " + std::to_string(bytes.size() - at - 8) + " left");
        if (type == "IEND") return;
        at += 12 + size_t(length);
    }
}

void check_declared_sizes(const std::string& path, const std::string& what) {
    std::ifstream f(path, std::ios::binary);
    std::vector<char> bytes((std::istreambuf_iterator<char>(f)), std::istreambuf_iterator<char>());
    if (bytes.size() >= 8 && std::memcmp(bytes.data(), "\x89PNG\r\n\x1a\n", 8) == 0) check_png_chunks(bytes, what);
    if (bytes.size() < 8 || std::memcmp(bytes.data(), "\x76\x2f\x31\x01", 4) != 0) return;
    const bool multipart = (uint8_t(bytes[5]) & 0x10) != 0; // version bit 12
    size_t at = 8;
    auto cstring = [&](std::string& out) {
        const auto end = std::find(bytes.begin() + long(at), bytes.end(), '\0');
        if (end == bytes.end()) throw InputError(what + "truncated OpenEXR header");
        out.assign(bytes.begin() + long(at), end);
        at = size_t(end - bytes.begin()) + 1;
    };
    for (;;) { // one header, or for multi-part files a list ended by an empty header
        std::string name, type;
        for (cstring(name); !name.empty(); cstring(name)) {
            cstring(type);
            if (at + 4 > bytes.size()) throw InputError(what + "truncated OpenEXR header");
            int32_t size = 0;
            std::memcpy(&size, &bytes[at], 4); // little-endian, as OpenEXR and x86 are
            at += 4;
            if (size < 0 || size_t(size) > bytes.size() - at)
                throw InputError(what + "OpenEXR attribute '" + name + "' claims " + std::to_string(size) +
                                 " bytes, the file has " + std::to_string(bytes.size() - at) + " left");
            at += size_t(size);
        }
        if (!multipart || at >= bytes.size() || bytes[at] == '\0') return;
    }
}

} // namespace

std::vector<float> load_sun_image(const std::string& path, int& size) {
    const std::string what = "image_path '" + path + "': ";
    // Keep alpha unassociated: OIIO would otherwise premultiply RGB by alpha on read.
    check_declared_sizes(path, what);
    OIIO::ImageSpec config;
    config.attribute("oiio:UnassociatedAlpha", 1);
    auto in = OIIO::ImageInput::open(path, &config);
    if (!in) throw InputError(what + "cannot be read (" + OIIO::geterror() + ")");
    const OIIO::ImageSpec& spec = in->spec();
    if (spec.width <= 0 || spec.height <= 0 || spec.nchannels <= 0)
        throw InputError(what + "is empty; a square image of at least 1x1 pixels is required");
    if (spec.width != spec.height)
        throw InputError(what + "must be square (it covers 2 alpha x 2 alpha), got " +
                         std::to_string(spec.width) + "x" + std::to_string(spec.height));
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
    size = w;
    return lum;
}

} // namespace kmr::sun::detail
