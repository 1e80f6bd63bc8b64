// Numerical stress on the sun: directions at and past the zenith and the horizon, azimuths
// far outside [0, 360), sun radii from a point (1e-4 degrees: V must be the hard shadow T)
// to 10 degrees, and kernel radii from 0 to wider than the whole map. Every frame checks
// the invariants (frame_driver.hpp): no NaN or Inf in the sun map, the caster depths, the
// light-space V or the ground map, and 0 <= V <= 1. Energy: a pinhole plate larger than the
// map keeps every spot inside it, so mean V over the light-space map equals mean T (the
// correlation with a normalised kernel at one depth preserves the mean) to 0.1 %.

#include "frame_driver.hpp"
#include "gpu_test.hpp"
#include "komorebi/base/error.hpp"
#include "komorebi/scene/procedural.hpp"
#include "komorebi/sun/frame.hpp"

#include <cmath>
#include <cstdio>
#include <gtest/gtest.h>

using namespace kmr;
using kmr::test::GpuTest;

namespace {

struct Sun {
    double elevation, azimuth, radius_deg = 0.2666;
};

/// A square hole in a plate at height h that covers the receivers and everything between
/// them and the sun, and a ground rectangle around the hole's spot. (A larger plate would
/// only widen the fitted depth range, and with it the kernel margin and the texel.)
struct PinholeCase {
    scene::Scene plate;
    DappledSettings settings;
    double height = 0, hole = 0;
};

PinholeCase pinhole_case(const Sun& sun, double height, double hole = 0) {
    // 2 cm, or a fifth of the spot's radius for wide suns, so the coarser texel still sees it.
    if (hole == 0)
        hole = std::max(0.02, 0.2 * height / std::max(std::sin(sun.elevation * M_PI / 180), 0.1) *
                                  std::tan(sun.radius_deg * M_PI / 180));
    PinholeCase c;
    c.height = height;
    c.hole = hole;
    c.settings.sun_elevation_deg = sun.elevation;
    c.settings.sun_azimuth_deg = sun.azimuth;
    c.settings.skip_unneeded = false; // every pass runs, even where a skip rule would apply
    double half = 1.5;
    if (sun.elevation > 0) {
        const double sin_e = std::sin(sun.elevation * M_PI / 180);
        const sun::SpotPrediction spot =
            sun::predict_spot(sun::make_sun_frame(sun.elevation, sun.azimuth), {0, height, 0});
        const double reach = 1.2 * (spot.t * std::tan(sun.radius_deg * M_PI / 180) / sin_e + hole / 2) + 0.01;
        c.settings.receivers = {spot.centre.x - reach, spot.centre.z - reach, spot.centre.x + reach,
                                spot.centre.z + reach};
        c.settings.ground_texel = 2 * reach / 48;
        half = std::max(half, 1.5 * (reach + spot.centre_offset));
    } else {
        c.settings.receivers = {-1, -1, 1, 1};
        c.settings.ground_texel = 2.0 / 48;
    }
    c.plate = scene::pinhole_plate(float(height), float(half), {scene::HoleShape::Square, float(hole), 0, 0});
    return c;
}

const test::PassImage& pass(const test::FrameOutputs& out, const char* name) {
    for (const test::PassImage& p : out.passes)
        if (p.name == name) return p;
    throw RuntimeError(std::string("no pass image ") + name);
}

/// Sums of T (the sun map's channel 3) and of the light-space V over a window around the
/// hole: the bounding box of the hole's texels grown by the spot's kernel radius (t tan(alpha) / texel, t from the
/// plate's height) plus two texels. Inside the window and outside the hole T must be 0, so the
/// window holds the whole spot and nothing else: sum V = sum T if the kernel keeps energy.
struct Energy {
    double sum_t = 0, sum_v = 0;
    size_t hole_texels = 0;
    double relative() const { return sum_t > 0 ? std::abs(sum_v - sum_t) / sum_t : 1.0; }
};

Energy spot_energy(const test::FrameOutputs& out, const PinholeCase& c, double radius_deg) {
    const test::PassImage& map = pass(out, "sun_map");
    const test::PassImage& v = pass(out, "visibility");
    const LightSpace& ls = out.frame.ls;
    const uint32_t w = map.width, h = map.height;
    auto t_at = [&](uint32_t i, uint32_t j) { return double(map.values[4 * (size_t(j) * w + i) + 3]); };
    // The hole: the open texels connected to the one its centre projects to.
    const glm::dvec3 centre = ls.to_light({0.0, c.height, 0.0});
    const glm::dvec2 texel = ls.to_texel(centre.x, centre.y);
    Energy e;
    if (texel.x < 0 || texel.y < 0 || texel.x >= w || texel.y >= h) return e;
    std::vector<uint8_t> in_hole(size_t(w) * h, 0);
    std::vector<std::pair<uint32_t, uint32_t>> stack{{uint32_t(texel.x), uint32_t(texel.y)}};
    uint32_t i0 = w, j0 = h, i1 = 0, j1 = 0;
    while (!stack.empty()) {
        const auto [i, j] = stack.back();
        stack.pop_back();
        if (in_hole[size_t(j) * w + i] || t_at(i, j) <= 0) continue;
        in_hole[size_t(j) * w + i] = 1;
        ++e.hole_texels;
        i0 = std::min(i0, i), i1 = std::max(i1, i), j0 = std::min(j0, j), j1 = std::max(j1, j);
        if (i > 0) stack.push_back({i - 1, j});
        if (j > 0) stack.push_back({i, j - 1});
        if (i + 1 < w) stack.push_back({i + 1, j});
        if (j + 1 < h) stack.push_back({i, j + 1});
    }
    if (e.hole_texels == 0) return e;
    const double t = c.height / std::sin(c.settings.sun_elevation_deg * M_PI / 180);
    const uint32_t grow = uint32_t(std::ceil(t * std::tan(radius_deg * M_PI / 180) / ls.texel)) + 2;
    if (i0 < grow || j0 < grow || i1 + grow >= w || j1 + grow >= h) {
        ADD_FAILURE() << "the spot's window leaves the map";
        return e;
    }
    size_t stray = 0;
    for (uint32_t j = j0 - grow; j <= j1 + grow; ++j)
        for (uint32_t i = i0 - grow; i <= i1 + grow; ++i) {
            if (!in_hole[size_t(j) * w + i] && t_at(i, j) != 0) ++stray;
            e.sum_t += t_at(i, j);
            e.sum_v += v.values[size_t(j) * v.width + i];
        }
    EXPECT_EQ(stray, 0u) << "open texels near the hole: the window holds more than one spot";
    return e;
}

/// How far the occluder's depth strays across the largest kernel footprint, relative to t:
/// a horizontal plate seen from elevation e tilts by 1 / tan(e) in light space. Printed: past
/// a spread of ~0.5 a blocker search on depths relative to the receiver was biased near the
/// hole (energy off by 3-5 %); on each caster's own height above the ground it is not.
double depth_spread(const test::FrameOutputs& out, const PinholeCase& c) {
    const double e = c.settings.sun_elevation_deg * M_PI / 180;
    const double footprint = out.frame.ls.max_kernel_radius_texels * out.frame.ls.texel;
    return footprint / std::tan(e) / (c.height / std::sin(e));
}

/// The invariant: sum V = sum T over the spot within 0.1 %, whatever the tilt.
constexpr double kEnergyTolerance = 1e-3;

std::string name_of(const Sun& s) {
    char buf[96];
    std::snprintf(buf, sizeof buf, "e %g a %g radius %g", s.elevation, s.azimuth, s.radius_deg);
    return buf;
}

} // namespace

// Elevations 90, 89.999 and 0.5 (a grazing sun: the plate is 1 cm up, so the spot, 1.1 m
// away, stays in a small map, and the hole is 1 m wide, so that seen edge-on from the sun it
// still spans texels), with azimuths 0, 360, -720 (whole turns: the
// same map) and 1e6 (= 280 after 2777 turns). At or below the horizon nothing runs and V = 0.
TEST_F(GpuTest, SunDirectionsAtTheLimits) {
    const sun::Shape shape = sun::Shape::create({});
    for (double e : {90.0, 89.999, 0.5}) {
        const double h = e < 1 ? 0.01 : 1.0, hole = e < 1 ? 1.0 : 0.02;
        std::vector<float> first;
        for (double a : {0.0, 360.0, -720.0, 1e6, 280.0}) {
            const Sun sun{e, a};
            PinholeCase c = pinhole_case(sun, h, hole);
            if (a == 1e6 || a == 280.0) c = pinhole_case({e, 280.0}, h, hole); // the same rectangle for both
            c.settings.sun_azimuth_deg = a;
            test::FrameDriver driver(*ctx, c.plate, shape, {0, 0, 0});
            const test::FrameOutputs out = driver.run(c.settings, 48, 48);
            ASSERT_TRUE(out.frame.active) << name_of(sun);
            test::expect_invariants(out, name_of(sun));
            const Energy en = spot_energy(out, c, sun.radius_deg);
            const double spread = depth_spread(out, c);
            std::printf("[ measured ] %s: sun map %ux%u, kernel <= %.2f texels, hole %zu texels, sum T %.4f, "
                        "sum V %.4f (%.2e; depth spread %.2f)\n",
                        name_of(sun).c_str(), out.frame.ls.width, out.frame.ls.height,
                        out.frame.ls.max_kernel_radius_texels, en.hole_texels, en.sum_t, en.sum_v, en.relative(),
                        spread);
            EXPECT_GT(en.hole_texels, 0u) << name_of(sun) << ": the hole is in the map";
            EXPECT_LE(en.relative(), kEnergyTolerance) << name_of(sun) << ": energy";
            if (a == 0.0 || a == 1e6) {
                first = out.ground.values;
            } else {
                EXPECT_LE(test::max_abs_diff(out.ground.values, first), 1e-5)
                    << name_of(sun) << " against " << (a == 280.0 ? "1e6" : "0");
            }
        }
    }
    for (double e : {0.0, -5.0})
        for (double a : {0.0, 360.0, -720.0, 1e6}) {
            const Sun sun{e, a};
            PinholeCase c = pinhole_case(sun, 1.0);
            test::FrameDriver driver(*ctx, c.plate, shape, {0, 0, 0});
            const test::FrameOutputs out = driver.run(c.settings, 16, 16);
            EXPECT_FALSE(out.frame.active) << name_of(sun);
            for (float v : out.ground.values)
                ASSERT_EQ(v, 0.0f) << name_of(sun);
        }
}

// A point-like sun (1e-4 degrees) gives the hard shadow: V = T texel for texel, with and
// without the hard-shadow skip; a 10-degree sun spreads a 2 cm hole over a 35 cm disk and
// keeps its energy.
TEST_F(GpuTest, SunRadiusFromAPointToTenDegrees) {
    for (const Sun& sun : {Sun{60, 200, 1e-4}, Sun{60, 200, 10.0}, Sun{90, 0, 10.0}, Sun{20, 100, 10.0},
                           Sun{20, 100, 0.2666}, Sun{20, 100, 2.0}}) {
        sun::ShapeDesc desc;
        desc.radius_deg = sun.radius_deg;
        const sun::Shape shape = sun::Shape::create(desc);
        for (bool skip : {false, true}) {
            PinholeCase c = pinhole_case(sun, 1.0);
            c.settings.skip_unneeded = skip;
            test::FrameDriver driver(*ctx, c.plate, shape, {0, 0, 0});
            const test::FrameOutputs out = driver.run(c.settings, 48, 48);
            const std::string what = name_of(sun) + (skip ? " skip" : " no skip");
            ASSERT_TRUE(out.frame.active) << what;
            test::expect_invariants(out, what);
            const Energy en = spot_energy(out, c, sun.radius_deg);
            double worst = 0; // |V - T| per texel
            const test::PassImage& map = pass(out, "sun_map");
            const test::PassImage& v = pass(out, "visibility");
            for (size_t i = 0; i < v.values.size(); ++i)
                worst = std::max(worst, std::abs(double(v.values[i]) - map.values[4 * i + 3]));
            const double spread = depth_spread(out, c);
            std::printf("[ measured ] %s: method %s, kernel <= %.3g texels, sun map %ux%u, hole %zu texels, "
                        "sum T %.4f, sum V %.4f (%.2e; depth spread %.2f), max |V - T| %.3g\n",
                        what.c_str(), kernel_method_name(out.frame.method), out.frame.ls.max_kernel_radius_texels,
                        out.frame.ls.width, out.frame.ls.height, en.hole_texels, en.sum_t, en.sum_v, en.relative(),
                        spread, worst);
            EXPECT_GT(en.hole_texels, 0u) << what << ": the hole is in the map";
            EXPECT_LE(en.relative(), kEnergyTolerance) << what << ": energy";
            if (sun.radius_deg < 1e-3) {
                EXPECT_LE(worst, 1e-6) << what << ": a point sun gives the hard shadow";
            } else {
                EXPECT_GT(worst, 0.5) << what << ": a wide sun blurs the hole's light out";
            }
        }
    }
}

// Kernel radius ~0 (the plate 1.5 mm above the ground, just above the sun pass's 1 mm floor
// for casters: r = 7 um) up to kernels nine times wider than the receiver patch (10-degree
// sun, plate 5 m up: r = 0.94 m over a 10 cm patch), with the map capped at 4096, 16 and 4
// texels. The fit must grow the map to hold the whole kernel (coarsening the texel when
// capped) rather than truncate it; finite, in [0, 1], energy kept; an open sky stays 1.
TEST_F(GpuTest, KernelRadiiFromZeroToWiderThanTheMap) {
    struct Case {
        double height, radius_deg;
        uint32_t max_map;
    };
    for (const Case& k : {Case{1.5e-3, 0.2666, 4096}, Case{0.05, 0.2666, 4096}, Case{5.0, 10.0, 4096},
                          Case{5.0, 10.0, 16}, Case{5.0, 10.0, 4}}) {
        sun::ShapeDesc desc;
        desc.radius_deg = k.radius_deg;
        const sun::Shape shape = sun::Shape::create(desc);
        const Sun sun{70, 150, k.radius_deg};
        PinholeCase c = pinhole_case(sun, k.height);
        c.settings.max_sun_map_size = k.max_map;
        const double wanted = k.height / std::sin(70 * M_PI / 180) * std::tan(k.radius_deg * M_PI / 180);
        if (k.radius_deg > 1) { // a 10 cm patch in the middle of the spot
            const double cx = 0.5 * (c.settings.receivers.x0 + c.settings.receivers.x1);
            const double cz = 0.5 * (c.settings.receivers.z0 + c.settings.receivers.z1);
            c.settings.receivers = {cx - 0.05, cz - 0.05, cx + 0.05, cz + 0.05};
            c.settings.ground_texel = 0.1 / 32;
            // The map now reaches the kernel's 0.94 m past the patch: a plate that covers it.
            c.plate = scene::pinhole_plate(float(k.height), 4.0f, {scene::HoleShape::Square, float(c.hole), 0, 0});
        }
        test::FrameDriver driver(*ctx, c.plate, shape, {0, 0, 0});
        const test::FrameOutputs out = driver.run(c.settings, 32, 32);
        char what[96];
        std::snprintf(what, sizeof what, "plate %g m, sun radius %g, map <= %u", k.height, k.radius_deg, k.max_map);
        ASSERT_TRUE(out.frame.active) << what;
        test::expect_invariants(out, what);
        const LightSpace& ls = out.frame.ls;
        std::printf("[ measured ] %s: sun map %ux%u, texel %.3g mm, kernel %.3g texels; wanted r %.3g m = %.3g "
                    "receiver patches, map side %.3g m\n",
                    what, ls.width, ls.height, ls.texel * 1e3, ls.max_kernel_radius_texels, wanted,
                    wanted / c.settings.receivers.width(), std::min(ls.width, ls.height) * ls.texel);
        EXPECT_GE(std::min(ls.width, ls.height) * ls.texel, 2 * wanted) << what << ": the map holds the kernel";
        EXPECT_LE(ls.max_kernel_radius_texels, double(SunKernelPass::kMaxRadius)) << what;
        // Maps of 16 and 4 texels cannot resolve the hole (texels of 17 cm and 67 cm): there,
        // only the invariants and the open sky below are checked.
        if (k.max_map >= 4096 && k.radius_deg < 1) {
            const Energy en = spot_energy(out, c, k.radius_deg);
            std::printf("[ measured ] %s: hole %zu texels, sum T %.4f, sum V %.4f (%.2e)\n", what, en.hole_texels,
                        en.sum_t, en.sum_v, en.relative());
            EXPECT_GT(en.hole_texels, 0u) << what;
            EXPECT_LE(en.relative(), kEnergyTolerance) << what << ": energy";
        } else if (k.max_map >= 4096) {
            // The spot (0.94 m) is far larger than the patch, so its energy cannot be summed
            // there; instead V at its centre: the hole's area seen along L over the sun's
            // solid angle, V = n s^2 / (pi (t tan(alpha))^2) for the n texels of side s that
            // the map holds open (the hole subtends 0.2 alpha: well inside the disk).
            const test::PassImage& map = pass(out, "sun_map");
            double open = 0;
            for (size_t i = 3; i < map.values.size(); i += 4)
                open += map.values[i];
            const double expected = open * ls.texel * ls.texel / (M_PI * wanted * wanted);
            const double got = test::mean(out.ground.values);
            std::printf("[ measured ] %s: V at the spot's centre %.5f, analytic %.5f (%.2e)\n", what, got, expected,
                        std::abs(got - expected) / expected);
            EXPECT_NEAR(got, expected, 0.01 * expected) << what;
        }

        // The same light space with nothing in the way: exactly 1 everywhere.
        scene::Scene open = scene::box({200, 3, 200}, {0.5, 0.5, 0.5});
        test::FrameDriver sky(*ctx, open, shape, {0, 0, 0});
        const test::FrameOutputs o = sky.run(c.settings, 32, 32);
        for (float v : o.ground.values)
            ASSERT_EQ(v, 1.0f) << what << ": open sky";
        for (const test::PassImage& p : o.passes)
            if (p.name == "visibility") {
                for (float v : p.values)
                    ASSERT_EQ(v, 1.0f) << what << ": open sky, light space";
            }
    }
}
