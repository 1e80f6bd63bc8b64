// Stable cascades: with the sun and the wind still, moving or turning the camera leaves V at a
// static ground point where it was, outside the blend bands between levels; the bands are
// shells around the eye, so a turn in place moves none of them.
//
// Eye level in the glade (two dense trees on a ground mesh), sun 60 / 160 degrees, 640 x 360.
// For each motion the first camera's pixels are lit again by the cascades fitted around the
// moved camera (HeadlessRequest::cascade_camera): both frames' V at the very same world
// points, with no interpolation between pixels in the way. Outside the bands (the pixel's
// level L a whole number in both) at most 0.1 % of the points may change by more than 0.002,
// and at least 95 % must not change at all (float rounding of the window's position is the
// rest). The levels' own content is what is judged: the view does not move.

#include "gpu_test.hpp"
#include "komorebi/harness/headless_renderer.hpp"
#include "komorebi/scene/procedural.hpp"
#include "scene_setup.hpp"
#include "view_comparison.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <glm/gtc/matrix_transform.hpp>
#include <gtest/gtest.h>
#include <vector>

using namespace kmr;
using namespace kmr::test;
using kmr::test::GpuTest;

namespace {

constexpr uint32_t kWidth = 640, kHeight = 360;
constexpr double kChanged = 0.002; ///< a change of V that counts
/// Distance bands from the eye (metres), as the stability measurements report them.
constexpr std::array<double, 5> kBandEdges = {2.0, 4.0, 6.0, 8.0, 15.0};

ViewSetup glade_setup(const scene::Scene& s) {
    ViewSetup setup;
    setup.width = kWidth;
    setup.height = kHeight;
    setup.elevation = 60.0;
    setup.azimuth = 160.0;
    setup.camera =
        samples::close_up_camera(samples::canopy_view(s, sun::make_sun_frame(setup.elevation, setup.azimuth)));
    setup.camera.vertical_fov_deg = 60.0;
    return setup;
}

/// The pixel's level and blend (ViewFrame::positions' w - 1) and whether no band touches it.
double level_of(const ViewPixels& v, size_t i) {
    return double(v.xyza[4 * i + 3]) - 1.0;
}
bool outside_bands(double level) {
    return level == std::floor(level);
}

/// The level and blend a position `d` metres from the eye must get from the view's levels:
/// the first level whose shell it has not passed, plus the share the next ones take.
double expected_level(const ViewFrame& frame, double d) {
    for (size_t k = 0; k < frame.plan.size(); ++k) {
        const CascadeLevel& level = frame.plan[k];
        const double band = CascadeOptions::kBlendTexels * level.ground_texel;
        const double w = std::clamp((level.distance - d) / band, 0.0, 1.0);
        if (w > 0.0) return double(k) + (1.0 - w);
    }
    return double(frame.plan.size());
}

/// |dV| at static points outside the bands, per distance band.
struct BandChange {
    size_t points = 0, changed = 0, identical = 0;
    double sum2 = 0.0, worst = 0.0;
    double rmse() const { return points ? std::sqrt(sum2 / double(points)) : 0.0; }
    double changed_share() const { return points ? double(changed) / double(points) : 0.0; }
    double identical_share() const { return points ? double(identical) / double(points) : 0.0; }
};
using Bands = std::array<BandChange, kBandEdges.size() - 1>;

/// The first frame's pixels, lit by the cascades of `moved` (fitted around that camera and
/// drawn from it) instead of its own: both frames' V at the very same world points.
ViewPixels lit_by(HeadlessRenderer& renderer, ViewSetup first, const Camera& moved) {
    first.cascade_camera = moved;
    return render_view(renderer, first);
}

/// Surface pixels that no band touches in either frame, at the same level in both, by their
/// distance from the moved eye.
Bands compare_static_points(const ViewPixels& first, const ViewPixels& moved, const glm::dvec3& moved_eye) {
    Bands bands;
    for (size_t i = 0; i < first.v.size(); ++i) {
        if (!first.surface(i)) continue;
        const double level = level_of(first, i);
        if (!outside_bands(level) || level_of(moved, i) != level) continue;
        const double d = glm::length(first.position(i) - moved_eye);
        const auto band = std::upper_bound(kBandEdges.begin(), kBandEdges.end(), d);
        if (band == kBandEdges.begin() || band == kBandEdges.end()) continue;
        BandChange& b = bands[size_t(band - kBandEdges.begin() - 1)];
        const double diff = std::abs(double(first.v[i]) - double(moved.v[i]));
        ++b.points;
        b.identical += first.v[i] == moved.v[i] ? 1 : 0;
        b.changed += diff > kChanged ? 1 : 0;
        b.sum2 += diff * diff;
        b.worst = std::max(b.worst, diff);
    }
    return bands;
}

Camera turned(const Camera& c, double degrees) {
    const glm::dmat4 turn = glm::rotate(glm::dmat4(1.0), glm::radians(degrees), glm::dvec3(0, 1, 0));
    Camera out = c;
    out.target = c.position + glm::dvec3(turn * glm::dvec4(c.target - c.position, 0.0));
    return out;
}

Camera moved_by(const Camera& c, const glm::dvec3& step) {
    return {c.position + step, c.target + step, c.vertical_fov_deg};
}

} // namespace

TEST_F(GpuTest, BandsAreShellsAroundTheEyeThatATurnDoesNotMove) {
    const scene::Scene s = scene::builtin_scene("glade");
    HeadlessRenderer renderer(*ctx, s, sun::Shape::disk(), glm::dvec3(0.0));
    ViewSetup setup = glade_setup(s);
    for (double turn : {0.0, 10.0}) {
        setup.camera = turned(glade_setup(s).camera, turn);
        const ViewPixels view = render_view(renderer, setup);
        ASSERT_GE(view.frame.plan.size(), 2u);
        size_t surfaces = 0, in_bands = 0;
        double worst = 0.0;
        for (size_t i = 0; i < view.v.size(); ++i) {
            if (!view.surface(i)) continue;
            const double d = glm::length(view.position(i) - setup.camera.position);
            const double level = level_of(view, i);
            worst = std::max(worst, std::abs(level - expected_level(view.frame, d)));
            ++surfaces;
            in_bands += outside_bands(level) ? 0 : 1;
        }
        std::printf("[ measured ] turn %.0f deg: %zu surface pixels, %zu in a blend band; the pixels' level and "
                    "blend against their distance from the eye: largest difference %.2g\n",
                    turn, surfaces, in_bands, worst);
        EXPECT_GT(in_bands, 100u) << "the view must cross a band";
        EXPECT_LT(worst, 2e-3) << "every pixel's level follows its distance from the eye alone";
    }
}

TEST_F(GpuTest, StaticPointsKeepTheirVisibilityAsTheCameraWalksAndTurns) {
    const scene::Scene s = scene::builtin_scene("glade");
    HeadlessRenderer renderer(*ctx, s, sun::Shape::disk(), glm::dvec3(0.0));
    const ViewSetup setup = glade_setup(s);
    const Camera start = setup.camera;
    const ViewPixels first = lit_by(renderer, setup, start);
    glm::dvec3 forward = start.target - start.position;
    forward = glm::normalize(glm::dvec3(forward.x, 0.0, forward.z));
    const glm::dvec3 side = glm::cross(forward, glm::dvec3(0, 1, 0));
    const struct Motion {
        const char* name;
        Camera camera;
    } motions[] = {
        {"3 cm forward", moved_by(start, 0.03 * forward)},
        {"10 cm sideways", moved_by(start, 0.10 * side)},
        {"5 cm up", moved_by(start, glm::dvec3(0, 0.05, 0))},
        {"1 deg turn", turned(start, 1.0)},
        {"10 deg turn", turned(start, 10.0)},
    };
    for (const Motion& m : motions) {
        const ViewPixels moved = lit_by(renderer, setup, m.camera);
        const Bands bands = compare_static_points(first, moved, m.camera.position);
        for (size_t b = 0; b < bands.size(); ++b) {
            const BandChange& c = bands[b];
            std::printf("[ measured ] %-14s %2.0f-%2.0f m: %6zu points, %7.3f %% bit for bit, |dV| RMSE %.2g, largest "
                        "%.2g, %.3f %% over %.3f\n",
                        m.name, kBandEdges[b], kBandEdges[b + 1], c.points, 100.0 * c.identical_share(), c.rmse(),
                        c.worst, 100.0 * c.changed_share(), kChanged);
            EXPECT_GT(c.points, 200u) << m.name << ", band " << b;
            EXPECT_LE(c.changed_share(), 0.001) << m.name << ", band " << b;
            // The rest of the float rounding: a window's vertices and sampling coordinates
            // differ from another's by whole texels only as far as float allows.
            EXPECT_GE(c.identical_share(), 0.95) << m.name << ", band " << b;
        }
    }
}
