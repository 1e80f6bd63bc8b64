// Receivers off the ground (a table top 0.76 m high under a pinhole plate at 2 m) find their
// own distance to the occluders (view_visibility.comp, off_ground_visibility): the spot on the top
// is the sun image of t = (2 - 0.76) / sin e, not the ground's, and V stays within a stated
// error of the Embree reference. The errors are printed: they measure the approximation.

#include "gpu_test.hpp"
#include "komorebi/harness/headless_renderer.hpp"
#include "komorebi/reference/reference.hpp"
#include "komorebi/scene/procedural.hpp"
#include "komorebi/sun/frame.hpp"

#include <cmath>
#include <cstdio>
#include <gtest/gtest.h>

using namespace kmr;
using kmr::test::GpuTest;

namespace {

constexpr double kPlate = 2.0, kTop = 0.76, kHole = 0.004;

struct BoxTopView {
    Camera camera;
    uint32_t size = 96;
    /// World point on the box top seen at continuous pixel coordinates (x, y).
    glm::dvec3 at(double px, double py) const {
        const glm::dvec3 f = glm::normalize(camera.target - camera.position);
        const glm::dvec3 r = glm::normalize(glm::cross(f, glm::dvec3(0, 1, 0)));
        const glm::dvec3 u = glm::cross(r, f);
        const double t = std::tan(camera.vertical_fov_deg * M_PI / 360.0);
        const double x = (2.0 * px / size - 1.0) * t, y = (1.0 - 2.0 * py / size) * t;
        const glm::dvec3 dir = f + x * r + y * u;
        return camera.position + dir * ((kTop - camera.position.y) / dir.y);
    }
    glm::dvec3 point(uint32_t i, uint32_t j) const { return at(i + 0.5, j + 0.5); }
    /// Area on the box top that pixel (i, j) covers (the view is tilted, so it varies).
    double area(uint32_t i, uint32_t j) const {
        return glm::length(glm::cross(at(i + 1, j) - at(i, j), at(i, j + 1) - at(i, j)));
    }
};

} // namespace

TEST_F(GpuTest, TableTopReceiverFindsItsOwnDistance) {
    for (double e : {90.0, 70.0}) {
        const sun::SunFrame sun = sun::make_sun_frame(e, 180);
        const sun::SpotPrediction spot = sun::predict_spot(sun, {0, kPlate - kTop, 0});
        // The spot on the box top, relative to the hole's position.
        const glm::dvec3 centre(spot.centre.x, kTop, spot.centre.z);
        scene::Scene s = scene::pinhole_plate(float(kPlate), 0.6f, {scene::HoleShape::Square, float(kHole), 0, 0});
        s.append(scene::box({0, kTop / 2, 0}, {0.6, kTop / 2, 0.6}));

        BoxTopView view;
        // Tilted 5 degrees (lookAt degenerates looking straight down), aimed at the spot.
        view.camera.position = centre + glm::dvec3(0, 0.12, 0.01);
        view.camera.target = centre;
        view.camera.vertical_fov_deg = 2.0 * std::atan(2.2 * spot.semi_along / 0.12) * 180 / M_PI;

        const sun::Shape shape = sun::Shape::disk();
        HeadlessRenderer renderer(*ctx, s, shape, glm::dvec3(0));
        HeadlessRequest r;
        r.settings.sun_elevation_deg = e;
        r.settings.sun_azimuth_deg = 180;
        // Ground receivers under the box top's rays, so the map covers them.
        const glm::dvec3 g = centre - (kTop / sun.L.y) * sun.L;
        r.settings.receivers = {g.x - 0.05, g.z - 0.05, g.x + 0.05, g.z + 0.05};
        r.settings.ground_texel = 0.1 / 256;
        r.view_width = r.view_height = view.size;
        r.view_visibility = true;
        r.camera = view.camera;
        // A close-up: level 0 reaches 0.15 m, so its texel (the pixel footprint there, 0.3 mm)
        // draws the 4 mm hole 12 texels across.
        r.cascades.levels = 2;
        r.cascades.first_distance = 0.15;
        r.cascades.max_distance = 6.0;
        const HeadlessResult result = renderer.run(r);
        const FloatImage& v = result.view_visibility;
        ASSERT_EQ(v.values.size(), size_t(view.size) * view.size);

        reference::ReferenceScene ref(s);
        reference::Options options;
        options.samples = 144;
        double err2 = 0, energy = 0, energy_ref = 0, peak = 0;
        glm::dvec2 centroid(0.0), centroid_ref(0.0);
        for (uint32_t j = 0; j < view.size; ++j)
            for (uint32_t i = 0; i < view.size; ++i) {
                const glm::dvec3 p = view.point(i, j);
                const double truth = ref.visibility(p + glm::dvec3(0, 1e-4, 0), shape, sun, options, j * view.size + i);
                const double got = v.at(i, j);
                const double pixel_area = view.area(i, j);
                err2 += (got - truth) * (got - truth);
                energy += got * pixel_area;
                energy_ref += truth * pixel_area;
                centroid += got * pixel_area * glm::dvec2(p.x, p.z);
                centroid_ref += truth * pixel_area * glm::dvec2(p.x, p.z);
                peak = std::max(peak, truth);
            }
        centroid /= energy;
        centroid_ref /= energy_ref;
        const double rmse = std::sqrt(err2 / double(v.values.size()));
        std::printf("[ measured ] table-top receiver, e %.0f: rmse %.4f (peak %.3f, %.1f %% of it), energy %.3g vs "
                    "reference %.3g, "
                    "centroid %.2f mm from the reference's\n",
                    e, rmse, peak, 100 * rmse / peak, energy, energy_ref, 1e3 * glm::length(centroid - centroid_ref));
        // A wrong t (the ground's, 2 m instead of 1.24 m) would shift the spot by
        // 0.76 / tan e and spread it by 60 %: both show in these bounds.
        EXPECT_LT(glm::length(centroid_ref - glm::dvec2(centre.x, centre.z)), 0.1 * spot.semi_along)
            << "the reference itself must see the predicted spot";
        EXPECT_LT(glm::length(centroid - centroid_ref), 0.15 * spot.semi_along);
        EXPECT_NEAR(energy / energy_ref, 1.0, 0.1);
        EXPECT_LT(rmse, 0.1 * peak); // measured 5 %: 64 rotated taps of a uniform disk
    }
}
