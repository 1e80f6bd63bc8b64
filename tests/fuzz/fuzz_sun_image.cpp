// libFuzzer target: a sun shape from an image file (kmr::sun::Shape::create with
// ShapeKind::Image, decoded by OpenImageIO), then the rasterized kernel the passes use.
// The only acceptable failure is kmr::InputError; a shape that loads must give finite,
// non-negative kernel weights summing to 1.

#include "fuzz_input_file.hpp"
#include "komorebi/base/error.hpp"
#include "komorebi/harness/sun_image_file.hpp"
#include "komorebi/sun/shape.hpp"

#include <cmath>
#include <cstdint>
#include <cstdlib>

namespace {

const char* extension_for(const uint8_t* data, size_t size) {
    using kmr::fuzz::starts_with;
    if (starts_with(data, size, "\x89PNG", 4)) return ".png";
    if (starts_with(data, size, "\x76\x2f\x31\x01", 4)) return ".exr";
    if (starts_with(data, size, "#?", 2)) return ".hdr";
    if (starts_with(data, size, "II*\0", 4) || starts_with(data, size, "MM\0*", 4)) return ".tif";
    if (starts_with(data, size, "\xff\xd8", 2)) return ".jpg";
    if (starts_with(data, size, "P", 1)) return ".pnm";
    return ".png";
}

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    kmr::sun::ShapeDesc desc;
    desc.kind = kmr::sun::ShapeKind::Image;
    try {
        desc.image = kmr::load_sun_image(kmr::fuzz::write_input(data, size, extension_for(data, size)));
        const kmr::sun::Shape shape = kmr::sun::Shape::create(desc);
        const kmr::sun::KernelImage k = shape.rasterize(16, 2);
        double total = 0;
        for (float w : k.weights) {
            if (!std::isfinite(w) || w < 0) std::abort();
            total += w;
        }
        if (std::abs(total - 1.0) > 1e-3) std::abort();
    } catch (const kmr::InputError&) {
    }
    return 0;
}
