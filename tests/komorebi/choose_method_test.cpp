// kmr::choose_method without a device: each case `auto` distinguishes, checked against the
// kernel radius the geometry gives, r = (h / sin e) tan(alpha) / texel.
#include "komorebi/base/error.hpp"
#include "plan/choose_method.hpp"

#include <cmath>
#include <gtest/gtest.h>

using namespace kmr;

namespace {

constexpr double kTanAlpha = 4.653e-3; // tan(0.2666 deg)

/// Ground receivers of `side` metres under casters between heights lo and hi, sun at 60 deg.
MethodQuery query(double lo, double hi, double ground_texel, double side = 2.0) {
    MethodQuery q;
    q.light.sun = sun::make_sun_frame(60.0, 180.0);
    q.light.receivers = {-side / 2, -side / 2, side / 2, side / 2};
    q.light.ground_texel = ground_texel;
    q.light.casters.extend({-1, lo, -1});
    q.light.casters.extend({1, hi, 1});
    return q;
}

double kernel_texels(double height, const LightSpace& ls) {
    return height / ls.L.y * kTanAlpha / ls.texel;
}

} // namespace

TEST(ChooseMethod, RequestedMethodIsKeptWithTheReceiversMap) {
    MethodQuery q = query(5.0, 5.0, 0.01);
    q.requested = KernelMethod::Separable;
    const MethodChoice c = choose_method(q);
    EXPECT_EQ(c.method, KernelMethod::Separable);
    EXPECT_EQ(c.texel_scale, 1.0);
    EXPECT_EQ(c.reason, "requested");
    EXPECT_EQ(c.ls.texel, fit_light_space(q.light).texel);
}

TEST(ChooseMethod, KernelsOfATexelOrLessRunBrute) {
    const MethodChoice c = choose_method(query(0.5, 0.5, 0.01)); // r ~ 0.27 texels
    ASSERT_LE(kernel_texels(0.5, c.ls), 1.0);
    EXPECT_EQ(c.method, KernelMethod::Brute) << c.reason;
    EXPECT_EQ(c.texel_scale, 1.0);
}

TEST(ChooseMethod, OneDepthRunsSatAndLargeKernelsKeepTheMap) {
    const MethodChoice c = choose_method(query(5.0, 5.0, 0.002)); // r ~ 13 texels: no refinement
    EXPECT_GT(kernel_texels(5.0, c.ls), kAutoMinKernelTexels);
    EXPECT_EQ(c.method, KernelMethod::Sat) << c.reason;
    EXPECT_EQ(c.texel_scale, 1.0);
    EXPECT_NE(c.reason.find("one depth"), std::string::npos) << c.reason;
}

TEST(ChooseMethod, KernelsOfAFewTexelsGetAFinerMapUnlessTheSizeIsForced) {
    MethodQuery q = query(5.0, 5.0, 0.01); // r ~ 2.7 texels at the receivers' density
    const LightSpace coarse = fit_light_space(q.light);
    const double r = kernel_texels(5.0, coarse);
    ASSERT_GE(r, kAutoRefineFrom);
    ASSERT_LT(r, kAutoMinKernelTexels);
    const MethodChoice c = choose_method(q);
    // At most 2x finer: r / 10 = 0.27 is below the 0.5 floor.
    EXPECT_DOUBLE_EQ(c.texel_scale, 0.5);
    EXPECT_NEAR(c.ls.texel / coarse.texel, 0.5, 1e-9);
    EXPECT_NE(c.reason.find("2.00x finer"), std::string::npos) << c.reason;
    EXPECT_EQ(c.method, KernelMethod::Sat);

    q.light.forced_map_size = 512;
    const MethodChoice forced = choose_method(q);
    EXPECT_EQ(forced.texel_scale, 1.0);
    EXPECT_EQ(forced.ls.width, fit_light_space(q.light).width);
}

TEST(ChooseMethod, ARefinedMapStaysWithin1024Texels) {
    MethodQuery q = query(5.0, 5.0, 0.01, 7.0); // a map of ~700 texels: 2x would pass 1024
    const LightSpace coarse = fit_light_space(q.light);
    const double side = std::max(coarse.width, coarse.height);
    ASSERT_GT(side * 2, kAutoRefinedMapMax);
    const MethodChoice c = choose_method(q);
    EXPECT_NEAR(c.texel_scale, std::min(1.0, side / kAutoRefinedMapMax), 1e-12);
}

TEST(ChooseMethod, CastersAtManyDepthsRunLayered) {
    const MethodChoice c = choose_method(query(0.5, 8.0, 0.002));
    // The heights' kernels differ by (8 - 0.5) / sin e tan(alpha) / texel ~ 20 texels.
    EXPECT_GE(kernel_texels(8.0, c.ls) - kernel_texels(0.5, c.ls), kLayeredFromSpreadTexels);
    EXPECT_EQ(c.method, KernelMethod::Layered) << c.reason;
    EXPECT_NE(c.reason.find("height slabs"), std::string::npos) << c.reason;
}

TEST(ChooseMethod, LayersFromAKernelSpreadOfOneTexel) {
    const LightSpace ls = fit_light_space(query(5.0, 5.0, 0.002).light);
    // Heights whose kernels differ by just under and just over one texel.
    const double dh = kLayeredFromSpreadTexels * ls.texel * ls.L.y / kTanAlpha;
    scene::Bounds under, over;
    under.extend({0, 2.0, 0});
    under.extend({0, 2.0 + 0.99 * dh, 0});
    over.extend({0, 2.0, 0});
    over.extend({0, 2.0 + 1.01 * dh, 0});
    EXPECT_FALSE(casters_need_layers(under, ls, 0.2666));
    EXPECT_TRUE(casters_need_layers(over, ls, 0.2666));
}

TEST(KernelMethods, NamesRoundTripAndUnknownNamesListTheChoices) {
    for (const KernelMethodInfo& m : kernel_methods()) {
        EXPECT_EQ(parse_kernel_method(m.name), m.method);
        EXPECT_STREQ(kernel_method_name(m.method), m.name);
    }
    EXPECT_EQ(parse_kernel_method("auto"), KernelMethod::Auto);
    try {
        parse_kernel_method("fastest");
        FAIL() << "no error for an unknown method";
    } catch (const InputError& e) {
        for (const KernelMethodInfo& m : kernel_methods())
            EXPECT_NE(std::string(e.what()).find(m.name), std::string::npos);
    }
}
