#include "komorebi/base/error.hpp"
#include "plan/light_space.hpp"
#include "plan/view_footprint.hpp"

#include <cmath>
#include <gtest/gtest.h>

using namespace kmr;

namespace {

LightSpaceRequest request(double elevation, double azimuth) {
    LightSpaceRequest q;
    q.sun = sun::make_sun_frame(elevation, azimuth);
    q.receivers = {-2, -3, 2, 1};
    q.ground_texel = 0.01;
    q.casters.extend({-1, 0, -1});
    q.casters.extend({1, 6, 1});
    return q;
}

bool inside(const LightSpace& ls, const glm::dvec3& world) {
    glm::dvec3 l = ls.to_light(world);
    glm::dvec2 t = ls.to_texel(l.x, l.y);
    return t.x >= 0 && t.y >= 0 && t.x <= ls.width && t.y <= ls.height && l.z >= ls.d_min - 1e-9 &&
           l.z <= ls.d_max + 1e-9;
}

} // namespace

TEST(LightSpace, CoversReceiversAndCasterDepths) {
    for (double e : {90.0, 60.0, 35.0, 15.0, 0.5})
        for (double a : {0.0, 123.0, 180.0, 270.0}) {
            LightSpace ls = fit_light_space(request(e, a));
            for (double x : {-2.0, 2.0})
                for (double z : {-3.0, 1.0})
                    EXPECT_TRUE(inside(ls, {x, 0, z})) << e << " " << a;
            // Casters only need to be inside the depth range.
            EXPECT_LE(ls.d_min, ls.to_light({0, 0, 0}).z);
            EXPECT_GE(ls.d_max + 1e-9, ls.to_light({1, 6, 1}).z) << e << " " << a;
        }
}

TEST(LightSpace, TexelFollowsSinElevationSoLowSunsStaySharp) {
    for (double e : {90.0, 45.0, 15.0}) {
        LightSpaceRequest q = request(e, 180);
        q.max_map_size = 100000;
        LightSpace ls = fit_light_space(q);
        EXPECT_NEAR(ls.texel, 0.01 * std::sin(e * M_PI / 180), 1e-12) << e;
        EXPECT_FALSE(ls.capped);
    }
}

TEST(LightSpace, SnapsToWholeTexelsSoMovingReceiversDoNotSwim) {
    LightSpaceRequest q = request(50, 200);
    q.forced_map_size = 0;
    LightSpace a = fit_light_space(q);
    q.receivers.x0 += 0.123456;
    q.receivers.x1 += 0.123456;
    LightSpace b = fit_light_space(q);
    ASSERT_DOUBLE_EQ(a.texel, b.texel);
    for (const LightSpace* ls : {&a, &b}) {
        EXPECT_NEAR(std::remainder(ls->a0 / ls->texel, 1.0), 0.0, 1e-6);
        EXPECT_NEAR(std::remainder(ls->b0 / ls->texel, 1.0), 0.0, 1e-6);
    }
    // A world point falls on the same sub-texel position in both maps.
    glm::dvec3 p(0.3, 0.0, -0.7);
    glm::dvec3 la = a.to_light(p), lb = b.to_light(p);
    glm::dvec2 ta = a.to_texel(la.x, la.y), tb = b.to_texel(lb.x, lb.y);
    EXPECT_NEAR(ta.x - std::floor(ta.x), tb.x - std::floor(tb.x), 1e-6);
    EXPECT_NEAR(ta.y - std::floor(ta.y), tb.y - std::floor(tb.y), 1e-6);
}

TEST(LightSpace, CapsTheMapSizeAndSaysSo) {
    LightSpaceRequest q = request(15, 180);
    q.ground_texel = 1e-4;
    q.max_map_size = 2048;
    LightSpace ls = fit_light_space(q);
    EXPECT_TRUE(ls.capped);
    EXPECT_LE(ls.width, 2049u);
    EXPECT_LE(ls.height, 2049u);
}

TEST(LightSpace, AGroundMapResolvesTheSunImagesItsPixelsCanShow) {
    for (double e : {90.0, 30.0}) {
        LightSpaceRequest q = request(e, 180);
        q.ground_texel = 0.02; // the 6 m crown's widest sun image: 1.4-2.8 ground pixels
        const double plain = fit_light_space(q).max_kernel_radius_texels;
        ASSERT_GT(plain, 1.0) << e;
        ASSERT_LT(plain, 8.0) << e;
        q.min_kernel_texels = 8.0;
        const LightSpace ls = fit_light_space(q);
        EXPECT_NEAR(ls.max_kernel_radius_texels, 8.0, 1e-9) << e;
        EXPECT_FALSE(ls.capped) << e; // the ground's own sampling is kept
        // Sun images under a ground texel: the ground cannot show them, no refinement.
        q.ground_texel = 0.2;
        EXPECT_NEAR(fit_light_space(q).texel, 0.2 * std::sin(e * M_PI / 180), 1e-12) << e;
        // A ground texel finer than the sun images ask for is kept as it is.
        q.ground_texel = 1e-3;
        q.max_map_size = 1u << 20;
        EXPECT_NEAR(fit_light_space(q).texel, 1e-3 * std::sin(e * M_PI / 180), 1e-15) << e;
    }
    // The size cap gives up the sun images before the ground's sampling, and says so
    // only when it gives up the latter.
    LightSpaceRequest q = request(60, 180);
    q.ground_texel = 0.02;
    q.min_kernel_texels = 8.0;
    q.max_map_size = 300;
    const LightSpace ls = fit_light_space(q);
    EXPECT_LT(ls.max_kernel_radius_texels, 8.0);
    EXPECT_FALSE(ls.capped);
    q.max_map_size = 100;
    EXPECT_TRUE(fit_light_space(q).capped);
}

TEST(LightSpace, GroundDepthLiesOnTheGround) {
    LightSpace ls = fit_light_space(request(33, 77));
    for (double a : {-1.0, 0.5})
        for (double b : {-0.7, 1.2})
            EXPECT_NEAR(ls.to_world(a, b, ls.ground_depth(a, b)).y, 0.0, 1e-12);
}

TEST(LightSpace, RejectsSunsBelowTheHorizonAndBadRectangles) {
    EXPECT_THROW(fit_light_space(request(0, 180)), InputError);
    EXPECT_THROW(fit_light_space(request(-5, 180)), InputError);
    LightSpaceRequest q = request(45, 180);
    q.receivers = {1, 0, 0, 1};
    EXPECT_THROW(fit_light_space(q), InputError);
    q = request(45, 180);
    q.ground_texel = 0;
    EXPECT_THROW(fit_light_space(q), InputError);
}

TEST(ViewGroundRect, LookingStraightDownSeesTheFrustumFootprint) {
    Camera c;
    c.position = {1, 10, 2};
    c.target = {1, 0, 2.000001};
    c.vertical_fov_deg = 60;
    auto rect = view_ground_rect(c, 2.0, 1000);
    ASSERT_TRUE(rect);
    const double half_v = 10 * std::tan(M_PI / 6), half_h = 2 * half_v;
    EXPECT_NEAR(rect->width(), 2 * half_h, 1e-3);
    EXPECT_NEAR(rect->depth(), 2 * half_v, 1e-3);
    EXPECT_NEAR(0.5 * (rect->x0 + rect->x1), 1, 1e-3);
}

TEST(ViewGroundRect, HorizonIsCutAtTheMaximumDistanceAndTheSkyIsNone) {
    Camera c;
    c.position = {0, 2, 0};
    c.target = {0, 2, -10}; // level: the upper half of the view is sky
    auto rect = view_ground_rect(c, 16.0 / 9.0, 50);
    ASSERT_TRUE(rect);
    EXPECT_GE(rect->z0, -50.0 - 1e-9);
    EXPECT_LT(rect->z0, -40.0);
    c.target = {0, 12, -1}; // looking up: no ground
    EXPECT_FALSE(view_ground_rect(c, 1.0, 50));
    c.position.y = -1;
    EXPECT_FALSE(view_ground_rect(c, 1.0, 50));
}

TEST(LightSpace, CoarsensTheTexelRatherThanCutAKernelShort) {
    LightSpaceRequest q = request(2, 180); // a low sun: t of ~170 m for the 6 m caster
    q.ground_texel = 0.003;
    q.max_map_size = 100000; // so that only the kernel limit coarsens the texel
    q.max_kernel_radius = 126;
    LightSpace ls = fit_light_space(q);
    EXPECT_TRUE(ls.kernel_capped);
    EXPECT_LE(ls.max_kernel_radius_texels, 126.0 + 1e-9);
    LightSpace high = fit_light_space(request(60, 180));
    EXPECT_FALSE(high.kernel_capped);
}
