// The procedural crowns against what real crowns do to sunlight.
//
// Gap fraction: seen from a sun 60 degrees up, the open share of a crown's projected core
// (leaf area index 3-5, Beer-Lambert P = exp(-G Omega LAI / cos theta) with G = 1/2 and a
// clumping Omega of 0.7 gives ~8-17 % at the zenith) must lie in 5-20 %. The share is read
// from the sun map itself: a sun of 0.001 degrees makes every kernel smaller than half a
// texel, so the frame runs kernel.hard and the ground map is the sun map's transmittance T
// carried down the sun's rays.
//
// Sun images: under the maple, the bright spots of the ground map (connected regions of V
// above half their own peak) whose gap is smaller than the sun's image (peak V below one
// half: such a gap passes only part of the disk) are ellipses of axes 2 t tan(alpha) across
// the sun's azimuth and 2 t tan(alpha) / sin(e) along it, with t the gap's distance along
// the ray. t is measured here on the CPU, independently of the renderer: rays parallel to L
// from around the spot's centre through the leaf cards (alpha tested against the leaf
// texture), as the distance of the leaf layer nearest the ground around the gap.

#include "gpu_test.hpp"
#include "ground_harness.hpp"
#include "komorebi/scene/procedural.hpp"
#include "komorebi/sun/frame.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <gtest/gtest.h>
#include <map>
#include <vector>

using namespace kmr;
using kmr::test::GpuTest;

namespace {

constexpr double kTanAlpha = 4.653e-3; // tan(0.2666 degrees)

/// Centre of a tree's leaves (the crown), from its leaf mesh.
glm::dvec3 crown_centre(const scene::Scene& tree) {
    glm::dvec3 sum(0.0);
    size_t n = 0;
    for (const scene::Mesh& m : tree.meshes)
        if (m.name.find("/leaves") != std::string::npos)
            for (const glm::vec3& p : m.positions)
                sum += glm::dvec3(p), ++n;
    return n ? sum / double(n) : glm::dvec3(0.0);
}

/// Ground point (y = 0) on the ray through p along -L.
glm::dvec3 down_the_ray(const sun::SunFrame& f, glm::dvec3 p) {
    return p - (p.y / f.L.y) * f.L;
}

/// The ground rectangle that holds every ground point whose sun ray passes within `radius`
/// of the crown centre's ray (a disk of that radius in the plane perpendicular to L).
GroundRect core_rect(const sun::SunFrame& f, glm::dvec3 centre_on_ground, double radius) {
    const double along = radius / std::sin(glm::radians(f.elevation_deg));
    const double ex = std::abs(f.R.x) * radius + std::abs(f.L.x) / std::hypot(f.L.x, f.L.z) * along;
    const double ez = std::abs(f.R.z) * radius + std::abs(f.L.z) / std::hypot(f.L.x, f.L.z) * along;
    return {centre_on_ground.x - ex, centre_on_ground.z - ez, centre_on_ground.x + ex, centre_on_ground.z + ez};
}

/// Distance, in the plane perpendicular to L, between the rays through ground points a and b.
double lateral(const sun::SunFrame& f, glm::dvec3 a, glm::dvec3 b) {
    const glm::dvec3 d = a - b;
    return glm::length(d - glm::dot(d, f.L) * f.L);
}

/// CPU ray caster for rays parallel to L through a scene's alpha-tested triangles,
/// bucketed on a grid over the light-space plane.
class ParallelRays {
  public:
    ParallelRays(const scene::Scene& s, const sun::SunFrame& f, double cell) : f_(f), cell_(cell) {
        for (const scene::Mesh& m : s.meshes) {
            const scene::Material& mat = s.materials[m.material];
            const scene::Texture* tex = mat.alpha_mode == scene::AlphaMode::Mask && mat.base_color_texture >= 0
                                            ? &s.textures[size_t(mat.base_color_texture)]
                                            : nullptr;
            for (size_t t = 0; t + 2 < m.indices.size(); t += 3) {
                Tri tri;
                for (int k = 0; k < 3; ++k) {
                    const uint32_t v = m.indices[t + k];
                    const glm::dvec3 p(m.positions[v]);
                    tri.ab[k] = {glm::dot(p, f.R), glm::dot(p, f.U)};
                    tri.depth[k] = glm::dot(p, f.L);
                    tri.uv[k] = m.uvs.empty() ? glm::dvec2(0.0) : glm::dvec2(m.uvs[v]);
                }
                tri.tex = tex;
                tri.cutoff = mat.alpha_cutoff;
                const size_t id = tris_.size();
                tris_.push_back(tri);
                const glm::dvec2 lo = glm::min(glm::min(tri.ab[0], tri.ab[1]), tri.ab[2]);
                const glm::dvec2 hi = glm::max(glm::max(tri.ab[0], tri.ab[1]), tri.ab[2]);
                for (long j = key(lo.y); j <= key(hi.y); ++j)
                    for (long i = key(lo.x); i <= key(hi.x); ++i)
                        grid_[{i, j}].push_back(id);
            }
        }
    }

    /// Distances along L, from ground point g, of every opaque surface its ray crosses.
    std::vector<double> hits(glm::dvec3 g) const {
        std::vector<double> out;
        const glm::dvec2 q(glm::dot(g, f_.R), glm::dot(g, f_.U));
        const auto it = grid_.find({key(q.x), key(q.y)});
        if (it == grid_.end()) return out;
        const double g_depth = glm::dot(g, f_.L);
        for (size_t id : it->second) {
            const Tri& t = tris_[id];
            const glm::dvec2 e1 = t.ab[1] - t.ab[0], e2 = t.ab[2] - t.ab[0], d = q - t.ab[0];
            const double det = e1.x * e2.y - e1.y * e2.x;
            if (std::abs(det) < 1e-14) continue;
            const double w1 = (d.x * e2.y - d.y * e2.x) / det, w2 = (e1.x * d.y - e1.y * d.x) / det;
            if (w1 < 0 || w2 < 0 || w1 + w2 > 1) continue;
            const double w0 = 1 - w1 - w2;
            if (t.tex) {
                const glm::dvec2 uv = w0 * t.uv[0] + w1 * t.uv[1] + w2 * t.uv[2];
                const int u = std::clamp(int(uv.x * t.tex->width), 0, int(t.tex->width) - 1);
                const int v = std::clamp(int(uv.y * t.tex->height), 0, int(t.tex->height) - 1);
                if (t.tex->rgba[(size_t(v) * t.tex->width + u) * 4 + 3] / 255.0 < t.cutoff) continue;
            }
            const double depth = w0 * t.depth[0] + w1 * t.depth[1] + w2 * t.depth[2] - g_depth;
            if (depth > 1e-3) out.push_back(depth);
        }
        return out;
    }

  private:
    struct Tri {
        glm::dvec2 ab[3], uv[3];
        double depth[3];
        const scene::Texture* tex;
        double cutoff;
    };
    long key(double x) const { return long(std::floor(x / cell_)); }
    sun::SunFrame f_;
    double cell_;
    std::vector<Tri> tris_;
    std::map<std::pair<long, long>, std::vector<size_t>> grid_;
};

struct GapCase {
    const char* species;
    uint32_t seed; ///< the sample garden's
    double lo, hi; ///< the band the open share must lie in
};

class CrownGapFraction : public GpuTest, public ::testing::WithParamInterface<GapCase> {};

TEST_P(CrownGapFraction, FromTheSunAt60DegreesLikeARealCrown) {
    const GapCase c = GetParam();
    const scene::TreeParams p = scene::tree_preset(c.species);
    const scene::Scene tree = scene::procedural_tree(p, c.seed);
    const sun::SunFrame f = sun::make_sun_frame(60.0, 180.0);
    const glm::dvec3 centre = crown_centre(tree), below = down_the_ray(f, centre);
    const double core = 0.5 * p.crown_radius; // the central half of the crown's projection
    test::GroundRequest q;
    q.shape.radius_deg = 0.001; // a point sun: V = T of the sun map
    q.elevation = f.elevation_deg;
    q.azimuth = f.azimuth_deg;
    q.rect = core_rect(f, below, core);
    q.height = 200;
    q.width = uint32_t(std::lround(q.height * q.rect.width() / q.rect.depth()));
    DappledFrame frame;
    const FloatImage v = test::render_ground(*ctx, tree, q, &frame);
    ASSERT_LT(frame.ls.max_kernel_radius_texels, 0.5) << "a point sun must read the sun map's T directly";

    double open = 0, n = 0;
    for (uint32_t j = 0; j < v.height; ++j)
        for (uint32_t i = 0; i < v.width; ++i) {
            const glm::dvec2 xz = test::pixel_centre(q.rect, v.width, v.height, i, j);
            if (lateral(f, {xz.x, 0.0, xz.y}, below) > core) continue;
            open += v.at(i, j), ++n;
        }
    const double gap = open / n;
    std::printf("[ measured ] %s: gap fraction of the core seen from the sun at 60 deg: %.3f (%0.f samples, "
                "sun map %ux%u, texel %.1f mm)\n",
                c.species, gap, n, frame.ls.width, frame.ls.height, frame.ls.texel * 1e3);
    RecordProperty("gap_fraction", std::to_string(gap));
    EXPECT_GE(gap, c.lo) << c.species << ": the crown is closed like a hedge, not a crown";
    EXPECT_LE(gap, c.hi) << c.species << ": the crown is a lace, not a shade";
}

INSTANTIATE_TEST_SUITE_P(Species, CrownGapFraction,
                         ::testing::Values(GapCase{"maple", 1u, 0.05, 0.20}, GapCase{"birch", 2u, 0.05, 0.20},
                                           GapCase{"pine", 3u, 0.05, 0.20}),
                         [](const ::testing::TestParamInfo<GapCase>& i) { return std::string(i.param.species); });

/// A bright spot of the ground map.
struct Spot {
    double peak = 0;
    std::vector<uint32_t> pixels;
};

/// Connected regions of V above half their local peak: every local maximum (the largest in
/// its 5 x 5 neighbourhood, V >= floor) grows the 4-connected region of V > peak / 2 around
/// it; a region holding a higher maximum belongs to that one, and regions that touch the
/// map's edge are dropped.
std::vector<Spot> find_spots(const FloatImage& v, float floor) {
    const int w = int(v.width), h = int(v.height);
    std::vector<std::pair<float, int>> maxima;
    for (int j = 2; j < h - 2; ++j)
        for (int i = 2; i < w - 2; ++i) {
            const float c = v.at(uint32_t(i), uint32_t(j));
            if (c < floor) continue;
            bool top = true;
            for (int dj = -2; dj <= 2 && top; ++dj)
                for (int di = -2; di <= 2 && top; ++di)
                    if ((di || dj) && v.at(uint32_t(i + di), uint32_t(j + dj)) > c) top = false;
            if (top) maxima.push_back({c, j * w + i});
        }
    std::sort(maxima.rbegin(), maxima.rend()); // highest first: it claims its region
    std::vector<int> owner(size_t(w) * h, -1);
    std::vector<Spot> spots;
    for (const auto& [peak, start] : maxima) {
        if (owner[size_t(start)] >= 0) continue;
        Spot s;
        s.peak = peak;
        bool edge = false, shared = false;
        const int id = int(spots.size());
        std::vector<int> stack{start};
        owner[size_t(start)] = id;
        while (!stack.empty()) {
            const int pix = stack.back();
            stack.pop_back();
            s.pixels.push_back(uint32_t(pix));
            const int i = pix % w, j = pix / w;
            if (i == 0 || j == 0 || i == w - 1 || j == h - 1) edge = true;
            for (const auto& [di, dj] : {std::pair{1, 0}, {-1, 0}, {0, 1}, {0, -1}}) {
                const int ni = i + di, nj = j + dj;
                if (ni < 0 || nj < 0 || ni >= w || nj >= h) continue;
                const size_t np = size_t(nj) * w + ni;
                if (v.values[np] <= 0.5f * peak) continue;
                if (owner[np] == id) continue;
                if (owner[np] >= 0) {
                    shared = true;
                    continue;
                }
                owner[np] = id;
                stack.push_back(int(np));
            }
        }
        if (edge || shared) s.pixels.clear(); // keeps its pixels claimed, but is not measured
        spots.push_back(std::move(s));
    }
    spots.erase(std::remove_if(spots.begin(), spots.end(), [](const Spot& s) { return s.pixels.empty(); }),
                spots.end());
    return spots;
}

double median(std::vector<double> x) {
    std::sort(x.begin(), x.end());
    return x.empty() ? 0.0 : x.size() % 2 ? x[x.size() / 2] : 0.5 * (x[x.size() / 2 - 1] + x[x.size() / 2]);
}

/// Distance quantile q of a sorted sample.
double quantile(std::vector<double> x, double q) {
    std::sort(x.begin(), x.end());
    return x.empty() ? 0.0 : x[std::min(x.size() - 1, size_t(q * double(x.size())))];
}

TEST_F(GpuTest, MapleSpotsFollowThePinholeLaw) {
    const scene::TreeParams p = scene::tree_preset("maple");
    const scene::Scene tree = scene::procedural_tree(p, 1u);
    const double e = 45.0;
    const sun::SunFrame f = sun::make_sun_frame(e, 180.0);
    const glm::dvec3 below = down_the_ray(f, crown_centre(tree));
    test::GroundRequest q;
    q.elevation = e;
    q.azimuth = 180.0;
    q.rect = {below.x - 0.9, below.z - 0.9, below.x + 0.9, below.z + 0.9};
    q.width = q.height = 384; // 4.7 mm texels: a 5 m gap's 6.6 cm spot is 14 pixels across
    DappledFrame frame;
    const FloatImage v = test::render_ground(*ctx, tree, q, &frame);

    const ParallelRays rays(tree, f, 0.05);
    const glm::dvec2 H = glm::normalize(glm::dvec2(f.L.x, f.L.z)); // toward the sun, on the ground
    const double sin_e = std::sin(glm::radians(e));
    std::vector<double> major_ratio, minor_ratio, angle_deg, heights;
    size_t bright = 0;
    for (const Spot& s : find_spots(v, 0.04f)) {
        if (s.peak >= 0.5) { // a gap wider than the sun's image: leaf-shaped light, not a sun image
            ++bright;
            continue;
        }
        if (s.pixels.size() < 12) continue; // too few pixels for second moments
        glm::dvec2 c(0.0);
        for (uint32_t pix : s.pixels)
            c += test::pixel_centre(q.rect, v.width, v.height, pix % v.width, pix / v.width);
        c /= double(s.pixels.size());
        glm::dmat2 cov(0.0);
        for (uint32_t pix : s.pixels) {
            const glm::dvec2 d = test::pixel_centre(q.rect, v.width, v.height, pix % v.width, pix / v.width) - c;
            cov += glm::outerProduct(d, d);
        }
        cov /= double(s.pixels.size());
        // Semi-axes of a uniform ellipse with this covariance are 2 sigma.
        const double tr = cov[0][0] + cov[1][1], det = glm::determinant(cov);
        const double disc = std::sqrt(std::max(0.0, tr * tr / 4 - det));
        const double l1 = tr / 2 + disc, l2 = std::max(tr / 2 - disc, 0.0);
        const glm::dvec2 axis = std::abs(cov[1][0]) > 1e-18 ? glm::normalize(glm::dvec2(l1 - cov[1][1], cov[1][0]))
                                : cov[0][0] >= cov[1][1]    ? glm::dvec2(1, 0)
                                                            : glm::dvec2(0, 1);
        // The gap's distance: where the light's way through the crown is narrowest for this
        // spot. Of the leaf layers around the gap, the one nearest the ground bounds the
        // image (a receiver x off the spot's axis sees the sun through a hole at distance t_k
        // only while x < t_k tan(alpha) + the hole's radius): the median, over rays parallel to
        // L within the image's radius of the spot's centre, of the nearest leaf each crosses.
        const glm::dvec3 g(c.x, 0.0, c.y);
        double t = 0.0, reach = 0.03;
        for (int pass = 0; pass < 3; ++pass) {
            std::vector<double> nearest;
            for (int a = -4; a <= 4; ++a)
                for (int b = -4; b <= 4; ++b) {
                    if (a * a + b * b > 16) continue;
                    const glm::dvec3 o = g + reach * (a / 4.0) * f.R + reach * (b / 4.0) * f.U;
                    const std::vector<double> h = rays.hits(down_the_ray(f, o));
                    if (!h.empty()) nearest.push_back(*std::min_element(h.begin(), h.end()));
                }
            if (nearest.size() < 8) break; // the rays around it are mostly open: not a small gap
            t = median(nearest);
            reach = t * kTanAlpha;
        }
        if (t <= 0.0) continue;
        const double minor = 2 * t * kTanAlpha, major = minor / sin_e;
        major_ratio.push_back(2 * 2 * std::sqrt(l1) / major);
        minor_ratio.push_back(2 * 2 * std::sqrt(l2) / minor);
        angle_deg.push_back(glm::degrees(std::acos(std::min(1.0, std::abs(glm::dot(axis, H))))));
        heights.push_back(t * sin_e);
    }
    const size_t n = major_ratio.size();
    std::printf("[ measured ] %zu sun images (%zu brighter, gap-shaped spots left out); gap heights %.2f-%.2f m "
                "(median %.2f)\n",
                n, bright, quantile(heights, 0.1), quantile(heights, 0.9), median(heights));
    std::printf("[ measured ] major / pinhole law: median %.3f (10-90 %%: %.3f-%.3f); minor: median %.3f "
                "(%.3f-%.3f); long axis from the sun's azimuth: median %.1f deg (90 %%: %.1f)\n",
                median(major_ratio), quantile(major_ratio, 0.1), quantile(major_ratio, 0.9), median(minor_ratio),
                quantile(minor_ratio, 0.1), quantile(minor_ratio, 0.9), median(angle_deg), quantile(angle_deg, 0.9));
    RecordProperty("spots", std::to_string(n));
    RecordProperty("major_ratio_median", std::to_string(median(major_ratio)));
    RecordProperty("minor_ratio_median", std::to_string(median(minor_ratio)));
    ASSERT_GE(n, 15u) << "a dense crown's shade must hold many sun images";
    EXPECT_NEAR(median(major_ratio), 1.0, 0.15) << "along the sun's azimuth: 2 t tan(alpha) / sin(e)";
    EXPECT_NEAR(median(minor_ratio), 1.0, 0.15) << "across it: 2 t tan(alpha)";
    EXPECT_LT(median(angle_deg), 15.0) << "the long axes point along the sun's azimuth";
}

} // namespace
