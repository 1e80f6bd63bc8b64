// Analytic shapes: disk, limb darkening, eclipse; their kernels and input validation.
#include "komorebi/base/error.hpp"
#include "komorebi/sun/shape.hpp"

#include <cmath>
#include <gtest/gtest.h>
#include <numeric>
#include <string>

namespace {

using kmr::sun::KernelImage;
using kmr::sun::Shape;
using kmr::sun::ShapeDesc;
using kmr::sun::ShapeKind;

constexpr double kTanAlpha = 4.653e-3; // docs/design.md#kernel-radius: tan(0.2666 deg)

double sum(const std::vector<double>& v) {
    return std::accumulate(v.begin(), v.end(), 0.0);
}

// Area of the lens where circles of radii R and m, centres d apart, overlap.
double lens_area(double R, double m, double d) {
    if (d >= R + m) return 0.0;
    if (d <= std::abs(R - m)) return M_PI * std::min(R, m) * std::min(R, m);
    const double a = R * R * std::acos((d * d + R * R - m * m) / (2 * d * R));
    const double b = m * m * std::acos((d * d + m * m - R * R) / (2 * d * m));
    const double c = 0.5 * std::sqrt((-d + R + m) * (d + R - m) * (d - R + m) * (d + R + m));
    return a + b - c;
}

ShapeDesc eclipse(double dx, double dy, double moon_r) {
    ShapeDesc d;
    d.kind = ShapeKind::Eclipse;
    d.moon_dx_deg = dx;
    d.moon_dy_deg = dy;
    d.moon_radius_deg = moon_r;
    return d;
}

TEST(Shape, DiskHalfExtentIsTanAlpha) {
    EXPECT_NEAR(Shape::disk().half_extent(), kTanAlpha, 1e-6);
    const Shape s = Shape::disk();
    EXPECT_EQ(s.radiance(0, 0), 1.0);
    EXPECT_EQ(s.radiance(0.99 * kTanAlpha, 0), 1.0);
    EXPECT_EQ(s.radiance(0.75 * kTanAlpha, 0.75 * kTanAlpha), 0.0); // corner of the square
    EXPECT_EQ(s.visible_fraction(), 1.0);
    EXPECT_FALSE(s.fully_eclipsed());
    EXPECT_TRUE(s.binary());
}

TEST(Shape, DiskKernelSumsToOneAndIsSymmetric) {
    for (int n : {1, 2, 7, 32, 33}) {
        const KernelImage k = Shape::disk().rasterize(n);
        ASSERT_EQ(k.values.size(), static_cast<size_t>(n * n));
        EXPECT_NEAR(sum(k.values), 1.0, 1e-12);
        EXPECT_NEAR(k.weight_sum, 1.0, 1e-9) << n;
        for (int r = 0; r < n; ++r)
            for (int c = 0; c < n; ++c) {
                EXPECT_NEAR(k.at(r, c), k.at(c, r), 1e-15);
                EXPECT_NEAR(k.at(r, c), k.at(n - 1 - r, c), 1e-15);
                EXPECT_NEAR(k.at(r, c), k.at(r, n - 1 - c), 1e-15);
            }
    }
}

TEST(Shape, DiskKernelCoversPiOverFour) {
    const int n = 64;
    const KernelImage k = Shape::disk().rasterize(n);
    const double peak = *std::max_element(k.values.begin(), k.values.end());
    // Interior cells are fully covered, so value / peak is each cell's coverage.
    EXPECT_NEAR(1.0 / (peak * n * n), M_PI / 4.0, 2e-4);
    EXPECT_DOUBLE_EQ(k.cell, 2 * Shape::disk().half_extent() / n);
}

TEST(Shape, LimbDarkeningProfile) {
    ShapeDesc d;
    d.kind = ShapeKind::LimbDarkened;
    d.limb_u = 0.6;
    const Shape s = Shape::create(d);
    const double R = s.half_extent();
    EXPECT_FALSE(s.binary());
    EXPECT_DOUBLE_EQ(s.radiance(0, 0), 1.0);
    // rho = 0.8 R: mu = 0.6, I = 1 - 0.6 * 0.4 = 0.76.
    EXPECT_NEAR(s.radiance(0.8 * R, 0), 0.76, 1e-12);
    EXPECT_NEAR(s.radiance(0, -0.8 * R), 0.76, 1e-12);
    // At the limb mu -> 0: I -> 1 - u.
    EXPECT_NEAR(s.radiance(0.999999 * R, 0), 0.4, 1e-3);
    // The kernel's centre vs a cell near the edge keeps the ratio.
    const KernelImage k = s.rasterize(101, 1);
    // One sample per cell at its centre: cell (50, 90) sits at rho = 80 / 101 R.
    const double mu = std::sqrt(1.0 - (80.0 / 101) * (80.0 / 101));
    EXPECT_NEAR(k.at(50, 90) / k.at(50, 50), 1.0 - 0.6 * (1.0 - mu), 1e-9);
    EXPECT_NEAR(k.weight_sum, 1.0, 1e-9);
}

TEST(Shape, EclipseVisibleFractionMatchesLens) {
    const double a = 0.2666;
    for (double m_ratio : {1.0, 0.8, 1.05})
        for (double d_ratio : {0.0, 0.1, 0.5, 1.0, 1.6, 2.2}) {
            const double m = m_ratio * a;
            const Shape s = Shape::create(eclipse(0.6 * d_ratio * a, 0.8 * d_ratio * a, m));
            const double R = std::tan(a * M_PI / 180);
            const double mr = std::tan(m * M_PI / 180);
            const double dist =
                std::hypot(std::tan(0.6 * d_ratio * a * M_PI / 180), std::tan(0.8 * d_ratio * a * M_PI / 180));
            const double expected = 1.0 - lens_area(R, mr, dist) / (M_PI * R * R);
            EXPECT_NEAR(s.visible_fraction(), expected, 2e-5) << m_ratio << " " << d_ratio;
            EXPECT_EQ(s.fully_eclipsed(), d_ratio * a + a <= m) << d_ratio;
        }
}

TEST(Shape, EclipseHidesTheMoonSide) {
    // Moon offset to the observer's right: the right side is dark, the left lit.
    const Shape s = Shape::create(eclipse(0.2, 0.0, 0.2666));
    const double R = s.half_extent();
    EXPECT_EQ(s.radiance(0.9 * R, 0), 0.0);
    EXPECT_EQ(s.radiance(-0.9 * R, 0), 1.0);
    const KernelImage k = s.rasterize(32);
    EXPECT_NEAR(sum(k.values), 1.0, 1e-12);
    EXPECT_GT(k.at(16, 2), 0.0);
    EXPECT_EQ(k.at(16, 29), 0.0);
}

TEST(Shape, FullEclipseHasZeroWeight) {
    const Shape s = Shape::create(eclipse(0.01, -0.01, 0.3));
    EXPECT_TRUE(s.fully_eclipsed());
    EXPECT_FALSE(s.warning().empty());
    EXPECT_EQ(s.visible_fraction(), 0.0);
    const KernelImage k = s.rasterize(16);
    EXPECT_EQ(sum(k.values), 0.0);
    EXPECT_EQ(k.weight_sum, 0.0);
    // Exactly equal disks, centred: still total.
    EXPECT_TRUE(Shape::create(eclipse(0, 0, 0.2666)).fully_eclipsed());
    EXPECT_TRUE(Shape::disk().warning().empty());
}

std::string error_of(const ShapeDesc& d) {
    try {
        Shape::create(d);
    } catch (const kmr::InputError& e) {
        return e.what();
    }
    return "(no error)";
}

TEST(Shape, RejectsBadParameters) {
    struct Case {
        const char* param;
        ShapeDesc desc;
    };
    std::vector<Case> cases;
    auto add = [&](const char* p, auto edit) {
        ShapeDesc d;
        d.kind = ShapeKind::Eclipse;
        edit(d);
        cases.push_back({p, d});
    };
    add("radius_deg", [](ShapeDesc& d) { d.radius_deg = 0; });
    add("radius_deg", [](ShapeDesc& d) { d.radius_deg = -1; });
    add("radius_deg", [](ShapeDesc& d) { d.radius_deg = 10.5; });
    add("radius_deg", [](ShapeDesc& d) { d.radius_deg = NAN; });
    add("radius_deg", [](ShapeDesc& d) { d.radius_deg = INFINITY; });
    add("limb_u", [](ShapeDesc& d) { d.limb_u = -0.01; });
    add("limb_u", [](ShapeDesc& d) { d.limb_u = 1.01; });
    add("limb_u", [](ShapeDesc& d) { d.limb_u = NAN; });
    add("moon_radius_deg", [](ShapeDesc& d) { d.moon_radius_deg = 0.0; });
    add("moon_radius_deg", [](ShapeDesc& d) { d.moon_radius_deg = 11.0; });
    add("moon_radius_deg", [](ShapeDesc& d) { d.moon_radius_deg = -INFINITY; });
    add("moon_dx_deg", [](ShapeDesc& d) { d.moon_dx_deg = NAN; });
    add("moon_dy_deg", [](ShapeDesc& d) { d.moon_dy_deg = INFINITY; });
    for (const Case& c : cases) {
        const std::string msg = error_of(c.desc);
        EXPECT_NE(msg.find(c.param), std::string::npos) << msg;
    }
    EXPECT_NE(error_of(cases[2].desc).find("(0, 10]"), std::string::npos);
    EXPECT_NE(error_of(cases[6].desc).find("[0, 1]"), std::string::npos);
    EXPECT_THROW(Shape::disk().rasterize(0), kmr::InputError);
    EXPECT_THROW(Shape::disk().rasterize(8, 0), kmr::InputError);
    EXPECT_THROW(Shape::disk().rasterize_texels(-1), kmr::InputError);
    EXPECT_THROW(Shape::disk().rasterize_texels(NAN), kmr::InputError);
}

TEST(Shape, TexelKernelSize) {
    const Shape s = Shape::disk();
    EXPECT_EQ(s.rasterize_texels(0).n, 1);
    EXPECT_EQ(s.rasterize_texels(0.4).n, 1);
    EXPECT_EQ(s.rasterize_texels(0.6).n, 3);
    EXPECT_EQ(s.rasterize_texels(3.0).n, 7);
    EXPECT_EQ(s.rasterize_texels(3.6).n, 9);
    const KernelImage k = s.rasterize_texels(10);
    EXPECT_NEAR(k.cell, s.half_extent() / 10, 1e-15);
    EXPECT_NEAR(sum(k.values), 1.0, 1e-12);
    // Energy of a disk of radius 10 texels: peak coverage 1 -> sum / peak = area.
    const double peak = *std::max_element(k.values.begin(), k.values.end());
    EXPECT_NEAR(1.0 / peak, M_PI * 100, 0.5);
}

} // namespace
