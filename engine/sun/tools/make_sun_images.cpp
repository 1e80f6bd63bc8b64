// Writes the small shaped-sun assets: a crescent and a five-pointed star (64x64) for the
// samples, and an asymmetric letter F (16x16) for orientation tests. Single-channel
// 8-bit PNG holding linear radiance (1 = full sun); image top = zenith side, right = the
// observer's right (docs/design.md#sun-image-files).
//
//   komorebi_sun_images <crescent.png> <star.png> <F.png>

#include <OpenImageIO/imageio.h>
#include <cmath>
#include <cstdio>
#include <functional>
#include <string>
#include <vector>

namespace {

constexpr double kPi = 3.14159265358979323846;

// Coverage-averaged image of an inside() test over [-1, 1]^2 (x right, y up).
std::vector<unsigned char> render(int n, const std::function<bool(double, double)>& inside) {
    constexpr int kSub = 8;
    std::vector<unsigned char> px(static_cast<size_t>(n) * n);
    for (int row = 0; row < n; ++row)
        for (int col = 0; col < n; ++col) {
            int hits = 0;
            for (int sy = 0; sy < kSub; ++sy)
                for (int sx = 0; sx < kSub; ++sx) {
                    const double x = -1.0 + 2.0 * (col + (sx + 0.5) / kSub) / n;
                    const double y = 1.0 - 2.0 * (row + (sy + 0.5) / kSub) / n;
                    hits += inside(x, y) ? 1 : 0;
                }
            px[static_cast<size_t>(row) * n + col] =
                static_cast<unsigned char>(std::lround(255.0 * hits / (kSub * kSub)));
        }
    return px;
}

bool write(const std::string& path, int n, const std::vector<unsigned char>& px) {
    auto out = OIIO::ImageOutput::create(path);
    if (!out || !out->open(path, OIIO::ImageSpec(n, n, 1, OIIO::TypeDesc::UINT8)) ||
        !out->write_image(OIIO::TypeDesc::UINT8, px.data())) {
        std::fprintf(stderr, "cannot write %s: %s\n", path.c_str(), OIIO::geterror().c_str());
        return false;
    }
    return out->close();
}

// Five-pointed star, one point toward the zenith (+y).
bool in_star(double x, double y) {
    const double r = std::hypot(x, y);
    if (r > 0.97) return false;
    const double a = std::atan2(x, y); // 0 = up, clockwise
    const double sector = 2.0 * kPi / 5.0;
    const double phi = std::abs(std::remainder(a, sector)); // 0 at a point, sector/2 between
    // Edge from the outer point (R, 0) to the inner vertex (r_in, sector/2), in polar form.
    const double R = 0.97, rin = 0.39;
    const double px = R, py = 0.0;
    const double qx = rin * std::cos(sector / 2), qy = rin * std::sin(sector / 2);
    const double cx = r * std::cos(phi), cy = r * std::sin(phi);
    // Inside when on the origin's side of the line through P and Q.
    const double side = (qx - px) * (cy - py) - (qy - py) * (cx - px);
    return side >= 0.0;
}

// Letter F on a 16x16 grid: stem on the left, top bar reaching the top-right pixel,
// shorter middle bar; no mirror or rotation maps it onto itself.
bool in_f(int row, int col) {
    const bool stem = col >= 3 && col <= 5;
    const bool top = row <= 2 && col >= 3;
    const bool mid = row >= 7 && row <= 8 && col >= 3 && col <= 11;
    return stem || top || mid;
}

} // namespace

int main(int argc, char** argv) {
    if (argc != 4) {
        std::fprintf(stderr, "usage: %s <crescent.png> <star.png> <F.png>\n", argv[0]);
        return 2;
    }
    // Crescent: the sun's disk minus a moon offset toward the upper right.
    const auto crescent = render(
        64, [](double x, double y) { return x * x + y * y < 0.97 * 0.97 && std::hypot(x - 0.45, y - 0.25) >= 0.97; });
    std::vector<unsigned char> f(16 * 16);
    for (int row = 0; row < 16; ++row)
        for (int col = 0; col < 16; ++col)
            f[static_cast<size_t>(row) * 16 + col] = in_f(row, col) ? 255 : 0;
    const bool ok = write(argv[1], 64, crescent) && write(argv[2], 64, render(64, in_star)) && write(argv[3], 16, f);
    return ok ? 0 : 1;
}
