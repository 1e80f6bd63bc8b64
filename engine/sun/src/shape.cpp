#include "komorebi/sun/shape.hpp"

#include "komorebi/base/error.hpp"

#include <algorithm>
#include <cmath>
#include <string>

namespace kmr::sun {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kDegToRad = kPi / 180.0;

void require_finite(double v, const char* name) {
    if (!std::isfinite(v)) throw InputError(std::string(name) + ": must be a finite number, got " + std::to_string(v));
}

void require_radius(double v, const char* name) {
    require_finite(v, name);
    if (!(v > 0.0 && v <= 10.0))
        throw InputError(std::string(name) + ": must be in (0, 10] degrees, got " + std::to_string(v));
}

// Limb darkening I(mu)/I(1) = 1 - u (1 - mu) at squared relative radius q = (rho/R)^2.
double limb(double u, double q) {
    return 1.0 - u * (1.0 - std::sqrt(std::max(0.0, 1.0 - q)));
}

// Fraction of the circle of radius rho (about the sun's centre) inside the moon
// (centre distance d, radius m).
double covered_arc(double rho, double d, double m) {
    if (d <= 0.0) return rho < m ? 1.0 : 0.0;
    const double c = (rho * rho + d * d - m * m) / (2.0 * rho * d);
    return c <= -1.0 ? 1.0 : c >= 1.0 ? 0.0 : std::acos(c) / kPi;
}

// Radiance-weighted share of the disk (radius R) outside the moon: ring by ring, the arc
// each circle loses to the moon is analytic. The arc fraction jumps or kinks at
// rho = |d - m| and d + m, so each piece between them is integrated on its own.
double visible_share(double R, double u, double d, double m) {
    constexpr int kRings = 2048; // per piece
    double cuts[4] = {0.0, std::min(R, std::abs(d - m)), std::min(R, d + m), R};
    std::sort(cuts, cuts + 4);
    double total = 0.0;
    double visible = 0.0;
    for (int piece = 0; piece < 3; ++piece) {
        const double a = cuts[piece];
        const double step = (cuts[piece + 1] - a) / kRings;
        if (step <= 0.0) continue;
        for (int i = 0; i < kRings; ++i) {
            const double rho = a + (i + 0.5) * step;
            const double w = limb(u, (rho / R) * (rho / R)) * rho * step;
            total += w;
            visible += w * (1.0 - covered_arc(rho, d, m));
        }
    }
    return visible / total;
}

constexpr int kMaxSunImageSize = 4096;

/// The image's side; throws kmr::InputError naming what is wrong with its pixels.
int require_image(const SunImage& image) {
    const int n = image.size;
    if (n <= 0) throw InputError("image: is empty; a square image of at least 1x1 pixels is required");
    // The kernel is rasterized at 256^2; larger images add nothing.
    if (n > kMaxSunImageSize)
        throw InputError("image: is " + std::to_string(n) + "x" + std::to_string(n) + "; sun images up to " +
                         std::to_string(kMaxSunImageSize) + "x" + std::to_string(kMaxSunImageSize) +
                         " pixels are supported");
    if (image.luminance.size() != size_t(n) * size_t(n))
        throw InputError("image: holds " + std::to_string(image.luminance.size()) + " values, " + std::to_string(n) +
                         "x" + std::to_string(n) + " wanted");
    double total = 0.0;
    for (float y : image.luminance) {
        if (!std::isfinite(y) || y < 0.0f)
            throw InputError("image: pixel values must be finite and >= 0 (linear radiance)");
        total += y;
    }
    if (!(total > 0.0)) throw InputError("image: is all black; some pixel must be > 0");
    return n;
}

} // namespace

Shape Shape::create(const ShapeDesc& desc) {
    require_radius(desc.radius_deg, "radius_deg");
    require_finite(desc.limb_u, "limb_u");
    if (desc.limb_u < 0.0 || desc.limb_u > 1.0)
        throw InputError("limb_u: must be in [0, 1], got " + std::to_string(desc.limb_u));
    require_finite(desc.moon_dx_deg, "moon_dx_deg");
    require_finite(desc.moon_dy_deg, "moon_dy_deg");
    if (desc.moon_radius_deg) require_radius(*desc.moon_radius_deg, "moon_radius_deg");

    Shape s;
    s.desc_ = desc;
    s.half_ = std::tan(desc.radius_deg * kDegToRad);
    if (desc.kind == ShapeKind::Image) {
        s.image_size_ = require_image(desc.image);
        s.image_ = desc.image.luminance;
    } else if (desc.kind == ShapeKind::Eclipse) {
        s.moon_x_ = std::tan(desc.moon_dx_deg * kDegToRad);
        s.moon_y_ = std::tan(desc.moon_dy_deg * kDegToRad);
        s.moon_r_ = std::tan(desc.moon_radius_deg.value_or(desc.radius_deg) * kDegToRad);
        const double d = std::hypot(s.moon_x_, s.moon_y_);
        s.fully_eclipsed_ = d + s.half_ <= s.moon_r_;
        s.visible_fraction_ = s.fully_eclipsed_ ? 0.0 : visible_share(s.half_, desc.limb_u, d, s.moon_r_);
        if (s.fully_eclipsed_) s.warning_ = "eclipse: the moon hides the whole sun (total eclipse); V = 0 everywhere";
    }
    return s;
}

Shape Shape::disk(double radius_deg) {
    ShapeDesc d;
    d.radius_deg = radius_deg;
    return create(d);
}

bool Shape::binary() const {
    switch (desc_.kind) {
    case ShapeKind::Disk:
        return true;
    case ShapeKind::Eclipse:
        return desc_.limb_u == 0.0;
    case ShapeKind::LimbDarkened:
        return desc_.limb_u == 0.0;
    case ShapeKind::Image:
        return false;
    }
    return false;
}

double Shape::disk_radiance(double dr, double du) const {
    const double q = (dr * dr + du * du) / (half_ * half_);
    if (q >= 1.0) return 0.0;
    return desc_.kind == ShapeKind::Disk ? 1.0 : limb(desc_.limb_u, q);
}

double Shape::radiance(double dr, double du) const {
    switch (desc_.kind) {
    case ShapeKind::Disk:
    case ShapeKind::LimbDarkened:
        return disk_radiance(dr, du);
    case ShapeKind::Eclipse: {
        const double mx = dr - moon_x_;
        const double my = du - moon_y_;
        if (mx * mx + my * my < moon_r_ * moon_r_) return 0.0;
        return disk_radiance(dr, du);
    }
    case ShapeKind::Image: {
        // Image top = +U (zenith side), image right = +R (observer's right).
        if (std::abs(dr) > half_ || std::abs(du) > half_) return 0.0;
        const double scale = image_size_ / (2.0 * half_);
        const int col = std::clamp(static_cast<int>((dr + half_) * scale), 0, image_size_ - 1);
        const int row = std::clamp(static_cast<int>((half_ - du) * scale), 0, image_size_ - 1);
        return image_[static_cast<size_t>(row) * image_size_ + col];
    }
    }
    return 0.0;
}

} // namespace kmr::sun
