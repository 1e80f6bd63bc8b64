// A plate with a small square hole: the spot on the ground against the flat-ground geometry of
// docs/design.md#spot-on-flat-ground (centre, energy, ellipse moments) and its orientation
// (the letter F, docs/design.md#orientation).
#include "komorebi/harness/sun_image_file.hpp"
#include "komorebi/reference/reference.hpp"
#include "plates.hpp"

#include <cmath>
#include <cstdlib>
#include <gtest/gtest.h>
#include <string>

namespace {

using kmr::reference::ground_visibility;
using kmr::reference::GroundRect;
using kmr::reference::Options;
using kmr::reference::ReferenceScene;
using kmr::sun::make_sun_frame;
using kmr::sun::predict_spot;
using kmr::sun::Shape;

struct Moments {
    double energy = 0;    // integral of V dA
    glm::dvec2 centre{0}; // (x, z)
    double cxx = 0, czz = 0, cxz = 0;
};

Moments moments(const std::vector<float>& v, const GroundRect& r) {
    const double da = (r.x1 - r.x0) / r.width * (r.z1 - r.z0) / r.height;
    Moments m;
    glm::dvec2 s{0};
    for (int j = 0; j < r.height; ++j)
        for (int i = 0; i < r.width; ++i) {
            const double w = v[static_cast<size_t>(j) * r.width + i] * da;
            const glm::dvec3 p = r.pixel_centre(i, j);
            m.energy += w;
            s += w * glm::dvec2(p.x, p.z);
        }
    m.centre = s / m.energy;
    for (int j = 0; j < r.height; ++j)
        for (int i = 0; i < r.width; ++i) {
            const double w = v[static_cast<size_t>(j) * r.width + i] * da / m.energy;
            const glm::dvec3 p = r.pixel_centre(i, j);
            const double dx = p.x - m.centre.x, dz = p.z - m.centre.y;
            m.cxx += w * dx * dx;
            m.czz += w * dz * dz;
            m.cxz += w * dx * dz;
        }
    return m;
}

struct Case {
    double elevation, azimuth;
};

class Pinhole : public ::testing::TestWithParam<Case> {};

TEST_P(Pinhole, SpotMatchesFlatGroundGeometry) {
    const auto [e, a] = GetParam();
    const double h = 2.0;
    const glm::dvec3 gap{0.3, h, -0.2};
    const auto frame = make_sun_frame(e, a);
    const auto pred = predict_spot(frame, gap);
    const double s = 0.2 * pred.semi_across; // hole side: a tenth of the spot's width
    const kmr::scene::Scene scene = kmr::test::pinhole_plate(h, s, 1.0, gap.x, gap.z);

    // Bounding box of the predicted ellipse (axes R and H), with margin for the hole.
    const glm::dvec3 R = frame.R, H = pred.H;
    const double A = 1.25 * pred.semi_across + s, B = 1.25 * pred.semi_along + s;
    const double hx = std::hypot(A * R.x, B * H.x), hz = std::hypot(A * R.z, B * H.z);
    const int W = static_cast<int>(std::lround(128 * std::sqrt(hx / hz)));
    const int Hpx = static_cast<int>(std::lround(128 * std::sqrt(hz / hx)));
    const GroundRect rect{pred.centre.x - hx, pred.centre.z - hz, pred.centre.x + hx, pred.centre.z + hz, W, Hpx};
    Options o;
    o.samples = 1024; // low suns stretch each stratum along H; keep it under the hole size
    if (const char* env = std::getenv("KMR_PINHOLE_SEED")) o.seed = std::strtoull(env, nullptr, 10);
    const auto v = ground_visibility(ReferenceScene(scene), Shape::disk(), frame, rect, o);
    std::printf("e=%g energy=%.4f\n", e, moments(v, rect).energy / (s * s));
    const Moments m = moments(v, rect);

    // Energy: every direction through the hole lands a hole-sized square on the ground.
    EXPECT_NEAR(m.energy / (s * s), 1.0, 0.015) << "e=" << e;
    // Centre: h / tan e away from the sun, within a texel.
    const double texel = std::max((rect.x1 - rect.x0) / W, (rect.z1 - rect.z0) / Hpx);
    EXPECT_LT(std::hypot(m.centre.x - pred.centre.x, m.centre.y - pred.centre.z), texel) << "e=" << e;
    // Moments: uniform ellipse (semi-axes a, b: variance a^2/4, b^2/4) convolved with the
    // hole's square (s^2 / 12 on every axis).
    auto var_along = [&](const glm::dvec3& d) { return m.cxx * d.x * d.x + 2 * m.cxz * d.x * d.z + m.czz * d.z * d.z; };
    const double hole_var = s * s / 12;
    const double across = pred.semi_across * pred.semi_across / 4 + hole_var;
    const double along = pred.semi_along * pred.semi_along / 4 + hole_var;
    EXPECT_NEAR(var_along(R) / across, 1.0, 0.04) << "e=" << e;
    if (e < 90.0) {
        EXPECT_NEAR(var_along(H) / along, 1.0, 0.04) << "e=" << e;
        const double cross = m.cxx * R.x * H.x + m.cxz * (R.x * H.z + R.z * H.x) + m.czz * R.z * H.z;
        EXPECT_LT(std::abs(cross) / std::sqrt(across * along), 0.03) << "e=" << e;
    } else {
        EXPECT_NEAR(m.czz / across, 1.0, 0.04);
        EXPECT_LT(std::abs(m.cxz) / across, 0.03);
    }
}

INSTANTIATE_TEST_SUITE_P(Elevations, Pinhole, ::testing::Values(Case{90, 0}, Case{45, 120}, Case{15, 180}),
                         [](const ::testing::TestParamInfo<Case>& param_info) {
                             std::string name = "e";
                             name += std::to_string(static_cast<int>(param_info.param.elevation));
                             return name;
                         });

// Pearson correlation of two maps.
double correlation(const std::vector<double>& a, const std::vector<float>& b) {
    double ma = 0, mb = 0;
    for (size_t i = 0; i < a.size(); ++i)
        ma += a[i], mb += b[i];
    ma /= static_cast<double>(a.size());
    mb /= static_cast<double>(b.size());
    double sab = 0, saa = 0, sbb = 0;
    for (size_t i = 0; i < a.size(); ++i) {
        sab += (a[i] - ma) * (b[i] - mb);
        saa += (a[i] - ma) * (a[i] - ma);
        sbb += (b[i] - mb) * (b[i] - mb);
    }
    return sab / std::sqrt(saa * sbb);
}

TEST(PinholeOrientation, LetterFLandsAsDesignSays) {
    kmr::sun::ShapeDesc d;
    d.kind = kmr::sun::ShapeKind::Image;
    const char* dir = std::getenv("KOMOREBI_TEST_DATA");
    d.image = kmr::load_sun_image(std::string(dir ? dir : KOMOREBI_TEST_DATA_DIR) + "/sun_F.png");
    const Shape shape = Shape::create(d);

    // Sun due south at 60 degrees: the F lands upside down, unmirrored, on a north-up map
    // (docs/design.md#orientation).
    const double h = 4.0;
    const auto frame = make_sun_frame(60, 180);
    const auto pred = predict_spot(frame, {0, h, 0});
    const double t = pred.t, sin_e = frame.L.y;
    const double s = 2 * pred.semi_across / 16; // one F pixel across
    const ReferenceScene rs(kmr::test::pinhole_plate(h, s));
    const double hx = 1.2 * pred.semi_across, hz = 1.2 * pred.semi_along;
    const GroundRect rect{pred.centre.x - hx, pred.centre.z - hz, pred.centre.x + hx, pred.centre.z + hz, 64, 64};
    Options o;
    o.samples = 1024;
    const auto v = ground_visibility(rs, shape, frame, rect, o);

    // docs/design.md#orientation: the sun's point (dr, du) through a gap at q lands at
    // g = q - (h / tan e) H - t dr R + (t / sin e) du H. Invert it for each pixel and average
    // the shape over the hole; `flip_r` / `flip_u` build the wrong handednesses.
    auto predicted = [&](bool flip_r, bool flip_u) {
        std::vector<double> p(v.size());
        for (int j = 0; j < rect.height; ++j)
            for (int i = 0; i < rect.width; ++i) {
                double acc = 0;
                for (int qy = 0; qy < 4; ++qy)
                    for (int qx = 0; qx < 4; ++qx) {
                        const glm::dvec3 q{(qx + 0.5) / 4 * s - s / 2, 0, (qy + 0.5) / 4 * s - s / 2};
                        const glm::dvec3 w = rect.pixel_centre(i, j) - (q - pred.centre_offset * pred.H);
                        const double dr = -glm::dot(w, frame.R) / t;
                        const double du = glm::dot(w, pred.H) * sin_e / t;
                        acc += shape.radiance(flip_r ? -dr : dr, flip_u ? -du : du);
                    }
                p[static_cast<size_t>(j) * rect.width + i] = acc;
            }
        return p;
    };
    const double right = correlation(predicted(false, false), v);
    std::printf("correlation: as designed %.3f, mirrored R %.3f, mirrored U %.3f, rotated %.3f\n", right,
                correlation(predicted(true, false), v), correlation(predicted(false, true), v),
                correlation(predicted(true, true), v));
    EXPECT_GT(right, 0.85);
    EXPECT_GT(right, correlation(predicted(true, false), v) + 0.2);
    EXPECT_GT(right, correlation(predicted(false, true), v) + 0.2);
    EXPECT_GT(right, correlation(predicted(true, true), v) + 0.2);

    // Read on the map: the F's top bar (image top, +U) lands toward the sun, south, in the
    // bottom rows; the sun's right lands on the observer's left (east when facing south),
    // so the stem (image left) lands west: upside down, not mirrored.
    double north = 0, south = 0, west = 0, east = 0;
    for (int j = 0; j < 64; ++j)
        for (int i = 0; i < 64; ++i) {
            const double x = v[static_cast<size_t>(j) * 64 + i];
            (j < 32 ? north : south) += x;
            (i < 32 ? west : east) += x;
        }
    EXPECT_GT(south, north); // top bar: upside down on the map
    EXPECT_GT(west, east);   // stem: not mirrored
}

} // namespace
