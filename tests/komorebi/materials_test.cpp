// Materials through the GPU path, as docs/design.md#materials states them (glTF): BLEND casts with
// opacity alpha = texture alpha x factor, so V = 1 - alpha under a wide sun and layers
// multiply (0.7, 0.49); MASK casts where alpha >= alphaCutoff, so at a tiny sun (a hard
// shadow) a checker texture gives V = 1 through its cut-outs and 0 elsewhere, with texel
// (column c, row r) at uv ((c + 1/2) / n, (r + 1/2) / n) landing where the sun's ray
// through that point of the plate meets the ground; both faces of a triangle cast.

#include "gpu_test.hpp"
#include "ground_harness.hpp"
#include "komorebi/sun/frame.hpp"

#include <cmath>
#include <cstdio>
#include <gtest/gtest.h>

using namespace kmr;
using kmr::test::GpuTest;

namespace {

/// A horizontal square plate of half-size `half` at height h centred on the origin,
/// uv (0, 0) at its north-west corner (x0, z0) and (1, 1) at the south-east one.
/// Triangles face up (+Y, counter-clockwise seen from above), or down when `down`.
scene::Mesh plate(double h, double half, uint32_t material, bool down = false) {
    scene::Mesh m;
    m.name = "plate";
    const float y = float(h), a = float(half);
    m.positions = {{-a, y, -a}, {a, y, -a}, {a, y, a}, {-a, y, a}};
    m.uvs = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
    const glm::vec3 n(0, down ? -1 : 1, 0);
    m.normals = {n, n, n, n};
    m.indices = down ? std::vector<uint32_t>{0, 1, 2, 0, 2, 3} : std::vector<uint32_t>{0, 2, 1, 0, 3, 2};
    m.material = material;
    return m;
}

uint32_t add_material(scene::Scene& s, scene::AlphaMode mode, float alpha, int32_t texture = -1, float cutoff = 0.5f) {
    scene::Material m;
    m.name = "m" + std::to_string(s.materials.size());
    m.alpha_mode = mode;
    m.base_color_factor = glm::vec4(1, 1, 1, alpha);
    m.base_color_texture = texture;
    m.alpha_cutoff = cutoff;
    s.materials.push_back(m);
    return uint32_t(s.materials.size() - 1);
}

/// n x n RGBA8 texture whose alpha is 0 where `open(c, r)` and 255 elsewhere (or `alpha`
/// everywhere when open is empty).
template <class Open> scene::Texture alpha_texture(uint32_t n, Open open) {
    scene::Texture t;
    t.name = "alpha";
    t.width = t.height = n;
    t.rgba.assign(size_t(n) * n * 4, 255);
    for (uint32_t r = 0; r < n; ++r)
        for (uint32_t c = 0; c < n; ++c)
            t.rgba[(size_t(r) * n + c) * 4 + 3] = open(c, r) ? 0 : 255;
    return t;
}

double mean(const FloatImage& v) {
    double s = 0;
    for (float x : v.values)
        s += x;
    return s / double(v.values.size());
}

double max_dev(const FloatImage& v, double expected) {
    double m = 0;
    for (float x : v.values)
        m = std::max(m, std::abs(x - expected));
    return m;
}

} // namespace

// ---------------------------------------------------------------- BLEND

struct BlendCase {
    const char* name;
    double elevation, azimuth;
    KernelMethod method;
};

class Blend : public GpuTest, public ::testing::WithParamInterface<BlendCase> {};

TEST_P(Blend, TransmitsOneMinusAlphaPerLayer) {
    const BlendCase c = GetParam();
    const sun::SunFrame frame = sun::make_sun_frame(c.elevation, c.azimuth);
    // A 3-degree sun: kernels of ~5 cm, so V is a true average over the plate's texels.
    test::GroundRequest q;
    q.shape.radius_deg = 3.0;
    q.elevation = c.elevation;
    q.azimuth = c.azimuth;
    q.method = c.method;
    q.width = q.height = 64;
    const glm::dvec3 below = sun::predict_spot(frame, {0, 1.0, 0}).centre;
    q.rect = {below.x - 0.3, below.z - 0.3, below.x + 0.3, below.z + 0.3};

    struct Stack {
        const char* what;
        scene::Scene scene;
        double expected;
    };
    std::vector<Stack> stacks;
    {
        scene::Scene s;
        s.meshes.push_back(plate(1.0, 2.0, add_material(s, scene::AlphaMode::Blend, 0.3f)));
        stacks.push_back({"one plate, alpha 0.3", s, 0.7});
        s.meshes.push_back(plate(1.5, 2.5, add_material(s, scene::AlphaMode::Blend, 0.3f)));
        stacks.push_back({"two plates, alpha 0.3", s, 0.49});
    }
    {
        // alpha = texture alpha (128 / 255) x factor 0.6.
        scene::Scene s;
        scene::Texture t = alpha_texture(4, [](uint32_t, uint32_t) { return false; });
        for (size_t i = 3; i < t.rgba.size(); i += 4)
            t.rgba[i] = 128;
        s.textures.push_back(t);
        s.meshes.push_back(plate(1.0, 2.0, add_material(s, scene::AlphaMode::Blend, 0.6f, 0)));
        stacks.push_back({"textured, alpha 128/255 x 0.6", s, 1.0 - 0.6 * 128.0 / 255.0});
    }
    for (const Stack& st : stacks) {
        const FloatImage v = test::render_ground(*ctx, st.scene, q);
        const double dev = max_dev(v, st.expected);
        std::printf("[ measured ] blend %s, %s, e%g a%g: mean V %.6f (expected %.6f), max |V - expected| %.2g\n",
                    st.what, kernel_method_name(c.method), c.elevation, c.azimuth, mean(v), st.expected, dev);
        // 16-bit fixed point in the SAT: T is exact to 1 / 65535 per layer.
        EXPECT_LE(dev, 1e-4) << st.what;
    }
}

INSTANTIATE_TEST_SUITE_P(Suns, Blend,
                         ::testing::Values(BlendCase{"zenith_sat", 90, 0, KernelMethod::Sat},
                                           BlendCase{"zenith_brute", 90, 0, KernelMethod::Brute},
                                           BlendCase{"e40_auto", 40, 223, KernelMethod::Auto}),
                         [](const ::testing::TestParamInfo<BlendCase>& p) { return std::string(p.param.name); });

// ---------------------------------------------------------------- MASK

namespace {

constexpr uint32_t kTexels = 8;
constexpr double kHeight = 1.0, kHalf = 0.5;

/// Checker cut-outs ((c + r) odd) with two texels flipped so that no flip, rotation or
/// transpose of the texture maps it onto itself: (1, 0) is opaque, (6, 0) open.
bool checker_open(uint32_t c, uint32_t r) {
    if (c == 1 && r == 0) return false;
    if (c == 6 && r == 0) return true;
    return (c + r) % 2 == 1;
}

struct MaskRun {
    FloatImage v;
    GroundRect rect;
    sun::SunFrame frame;
    float factor = 1, cutoff = 0.5f;
};

/// The plate point (x, z) the sun's ray from ground point g passes through.
glm::dvec2 plate_point(const sun::SunFrame& f, glm::dvec2 g) {
    return g + (kHeight / f.L.y) * glm::dvec2(f.L.x, f.L.z);
}

/// Hard-shadow expectation at ground point g, or -1 where the pixel is too close to a
/// texel edge to tell (the sun map's point-sampled raster and the ground map's bilinear
/// resampling move an edge by up to ~2 light texels, under 3 ground pixels; bilinear
/// alpha rounds the corners of the flipped texels by up to ~0.3 texel).
double expected_mask(const sun::SunFrame& f, glm::dvec2 g, double pixel, float factor, float cutoff) {
    const glm::dvec2 p = plate_point(f, g);
    const glm::dvec2 uv = (p + kHalf) / (2 * kHalf) * double(kTexels); // texel units
    const double px = 3 * pixel / (2 * kHalf / kTexels);               // three pixels in texels
    const bool inside = uv.x >= 0 && uv.y >= 0 && uv.x < kTexels && uv.y < kTexels;
    const bool near_plate = uv.x > -px && uv.y > -px && uv.x < kTexels + px && uv.y < kTexels + px;
    const glm::dvec2 to_rim = glm::min(glm::abs(uv), glm::abs(uv - double(kTexels)));
    if (near_plate && (to_rim.x < px || to_rim.y < px)) return -1; // the plate's own edge
    if (!inside) return 1.0;
    // Alpha as glTF samplers (and both the GPU and the reference) read it: bilinear between
    // texel centres, wrap repeat; the factor multiplies the filtered value.
    const auto texel_alpha = [](long x, long y) {
        const auto wrap = [](long t) { return uint32_t(((t % long(kTexels)) + long(kTexels)) % long(kTexels)); };
        return checker_open(wrap(x), wrap(y)) ? 0.0 : 1.0;
    };
    const glm::dvec2 c = uv - 0.5;
    const long x0 = long(std::floor(c.x)), y0 = long(std::floor(c.y));
    const double tx = c.x - double(x0), ty = c.y - double(y0);
    const double alpha = (1 - ty) * ((1 - tx) * texel_alpha(x0, y0) + tx * texel_alpha(x0 + 1, y0)) +
                         ty * ((1 - tx) * texel_alpha(x0, y0 + 1) + tx * texel_alpha(x0 + 1, y0 + 1));
    // Filtered alpha changes by at most 1 per texel: skip pixels within three pixels of the
    // iso-line alpha * factor = cutoff, where resampling moves the edge.
    if (std::abs(factor * alpha - cutoff) < factor * px) return -1;
    return factor * alpha >= cutoff ? 0.0 : 1.0;
}

MaskRun render_mask(const vk::Context& ctx, float factor, float cutoff, bool down, double e, double a) {
    scene::Scene s;
    s.textures.push_back(alpha_texture(kTexels, checker_open));
    s.meshes.push_back(plate(kHeight, kHalf, add_material(s, scene::AlphaMode::Mask, factor, 0, cutoff), down));
    MaskRun run;
    run.frame = sun::make_sun_frame(e, a);
    run.factor = factor;
    run.cutoff = cutoff;
    // Receivers under the whole plate and a rim around it, a 0.001-degree sun: a hard shadow.
    const glm::dvec3 below = sun::predict_spot(run.frame, {0, kHeight, 0}).centre;
    run.rect = {below.x - 0.55, below.z - 0.55, below.x + 0.55, below.z + 0.55};
    test::GroundRequest q;
    q.shape.radius_deg = 0.001;
    q.elevation = e;
    q.azimuth = a;
    q.rect = run.rect;
    q.width = q.height = 96;
    run.v = test::render_ground(ctx, s, q);
    return run;
}

struct MaskCheck {
    size_t checked = 0, wrong = 0;
    double worst = 0;
};

MaskCheck check_mask(const MaskRun& run) {
    MaskCheck m;
    const double pixel = run.rect.width() / run.v.width;
    for (uint32_t j = 0; j < run.v.height; ++j)
        for (uint32_t i = 0; i < run.v.width; ++i) {
            const double want = expected_mask(run.frame, test::pixel_centre(run.rect, run.v.width, run.v.height, i, j),
                                              pixel, run.factor, run.cutoff);
            if (want < 0) continue;
            const double err = std::abs(run.v.at(i, j) - want);
            ++m.checked;
            m.worst = std::max(m.worst, err);
            if (err > 0.01) ++m.wrong;
        }
    return m;
}

/// V at the ground point whose sun ray passes through the centre of texel (c, r).
float v_under_texel(const MaskRun& run, uint32_t c, uint32_t r) {
    const glm::dvec2 p = (glm::dvec2(c + 0.5, r + 0.5) / double(kTexels)) * (2 * kHalf) - kHalf;
    const glm::dvec2 g = p - (kHeight / run.frame.L.y) * glm::dvec2(run.frame.L.x, run.frame.L.z);
    const auto i = uint32_t((g.x - run.rect.x0) / run.rect.width() * run.v.width);
    const auto j = uint32_t((g.y - run.rect.z0) / run.rect.depth() * run.v.height);
    return run.v.at(i, j);
}

} // namespace

struct MaskCase {
    const char* name;
    double elevation, azimuth;
    float factor, cutoff;
    bool all_open; // alpha = 255/255 x factor below the cutoff: nothing casts
};

class Mask : public GpuTest, public ::testing::WithParamInterface<MaskCase> {};

TEST_P(Mask, HardShadowOfTheCutOutsBothFaces) {
    const MaskCase c = GetParam();
    FloatImage up_map;
    for (bool down : {false, true}) {
        const MaskRun run = render_mask(*ctx, c.factor, c.cutoff, down, c.elevation, c.azimuth);
        const MaskCheck m = check_mask(run);
        std::printf("[ measured ] mask %s, faces %s: %zu of %zu pixels away from texel edges wrong by > 0.01, "
                    "worst %.3g\n",
                    c.name, down ? "down" : "up", m.wrong, m.checked, m.worst);
        EXPECT_GT(m.checked, run.v.values.size() / 8); // the rest lies within 3 pixels of an edge
        EXPECT_EQ(m.wrong, 0u) << c.name << (down ? " faces down" : " faces up");
        if (!c.all_open) {
            // Orientation: every texel's centre lands where its uv says, the flipped ones too.
            EXPECT_GT(v_under_texel(run, 6, 0), 0.99f) << "texel (6, 0) is a cut-out";
            EXPECT_LT(v_under_texel(run, 1, 0), 0.01f) << "texel (1, 0) is opaque";
            int misplaced = 0;
            for (uint32_t r = 0; r < kTexels; ++r)
                for (uint32_t col = 0; col < kTexels; ++col)
                    misplaced += (v_under_texel(run, col, r) > 0.5f) != checker_open(col, r);
            EXPECT_EQ(misplaced, 0) << "texels whose centre's ground point has the wrong V";
        }
        if (!down)
            up_map = run.v;
        else {
            double diff = 0;
            for (size_t i = 0; i < up_map.values.size(); ++i)
                diff = std::max(diff, double(std::abs(up_map.values[i] - run.v.values[i])));
            std::printf("[ measured ] mask %s: max |V(faces down) - V(faces up)| %.3g\n", c.name, diff);
            EXPECT_LE(diff, 1e-6) << "both faces cast the same shadow";
        }
    }
}

INSTANTIATE_TEST_SUITE_P(Materials, Mask,
                         ::testing::Values(MaskCase{"zenith", 90, 0, 1.0f, 0.5f, false},
                                           MaskCase{"e50_a120", 50, 120, 1.0f, 0.5f, false},
                                           MaskCase{"e35_a300_cutoff03", 35, 300, 1.0f, 0.3f, false},
                                           MaskCase{"e35_a300_factor06", 35, 300, 0.6f, 0.5f, false},
                                           MaskCase{"e50_a120_factor06_cutoff07", 50, 120, 0.6f, 0.7f, true}),
                         [](const ::testing::TestParamInfo<MaskCase>& p) { return std::string(p.param.name); });

// ---------------------------------------------------------------- MASK coverage

// The sun map keeps the share of each texel a MASK caster covers (caster_opacity.glsl), so
// a straight cut-out edge lands where it is, not on the nearest texel boundary. A plate
// 1 m up whose texture is open for u < 20/64 (the 0.5 iso-line of the bilinear alpha) and
// opaque beyond, under a tiny sun at the zenith (kernels far under a texel: V = T), is
// moved by eighths of a light texel: the shade's width across the ground must follow the
// edge to within 1/4 of a texel at every shift. Measured: within 0.094 texels; tested at
// the texel's centre alone the edge moved in whole texels (errors up to 0.47).
TEST_F(GpuTest, MaskEdgeLandsWhereItIsWithinTheTexel) {
    constexpr uint32_t kWide = 64, kOpenColumns = 20;
    test::GroundRequest q;
    q.shape.radius_deg = 0.01;
    q.rect = {-0.45, -0.1, 0.45, 0.1};
    q.width = 360; // 2.5 mm pixels
    q.height = 80;
    q.sun_map_size = 128;
    q.method = KernelMethod::Hard; // V = T at each texel: the map itself, resampled
    double texel = 0.0, worst = 0.0;
    for (int eighth = 0; eighth < 8; ++eighth) {
        scene::Scene s;
        s.textures.push_back(alpha_texture(kWide, [](uint32_t c, uint32_t) { return c < kOpenColumns; }));
        s.meshes.push_back(plate(1.0, 0.5, add_material(s, scene::AlphaMode::Mask, 1.0f, 0)));
        DappledFrame frame;
        if (eighth > 0) { // shift by eighths of the texel the first run was fitted with
            for (glm::vec3& p : s.meshes[0].positions)
                p.x += float(eighth * texel / 8.0);
        }
        const FloatImage v = test::render_ground(*ctx, s, q, &frame);
        if (eighth == 0) texel = frame.ls.texel;
        // The shade's width along x: the ground under the plate's opaque part, from the edge
        // at x = -0.5 + 20/64 (+ the shift) to x = 0.45, the rectangle's end.
        double shade = 0.0;
        for (float x : v.values)
            shade += 1.0 - x;
        shade *= q.rect.width() / q.width / double(q.height);
        const double edge = -0.5 + double(kOpenColumns) / kWide + eighth * texel / 8.0;
        const double error = (shade - (q.rect.x1 - edge)) / texel;
        std::printf("[ measured ] mask edge shifted by %d/8 texel (%.2f mm texels): shade width off by %+.3f texels\n",
                    eighth, 1e3 * texel, error);
        worst = std::max(worst, std::abs(error));
    }
    EXPECT_LT(worst, 0.25);
}
