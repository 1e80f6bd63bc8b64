#pragma once
// Renders a scene's ground visibility map through the real frame graph, for tests.

#include "komorebi/harness/headless_renderer.hpp"
#include "komorebi/scene/scene.hpp"
#include "komorebi/sun/shape.hpp"
#include "komorebi/vk/context.hpp"

#include <cmath>
#include <string>

namespace kmr::test {

struct GroundRequest {
    sun::ShapeDesc shape;
    double elevation = 90, azimuth = 180;
    GroundRect rect;
    uint32_t width = 128, height = 128;
    KernelMethod method = KernelMethod::Auto;
    uint32_t sun_map_size = 0;
    bool skip_unneeded = true;
    double wind_strength = 0.0;
};

inline FloatImage render_ground(const vk::Context& ctx, const scene::Scene& scene, const GroundRequest& q,
                                DappledFrame* frame_out = nullptr, std::string* graph_text = nullptr,
                                TileCounts* tiles_out = nullptr) {
    const sun::Shape shape = sun::Shape::create(q.shape);
    const glm::dvec3 origin(std::round(0.5 * (q.rect.x0 + q.rect.x1)), 0.0, std::round(0.5 * (q.rect.z0 + q.rect.z1)));
    HeadlessRenderer renderer(ctx, scene, shape, origin);
    HeadlessRequest r;
    r.settings.sun_elevation_deg = q.elevation;
    r.settings.sun_azimuth_deg = q.azimuth;
    r.settings.method = q.method;
    r.settings.receivers = q.rect;
    r.settings.ground_texel = std::min(q.rect.width() / q.width, q.rect.depth() / q.height);
    r.settings.sun_map_size = q.sun_map_size;
    r.settings.skip_unneeded = q.skip_unneeded;
    r.settings.wind.dir_strength.z = float(q.wind_strength);
    r.ground_width = q.width;
    r.ground_height = q.height;
    r.count_tiles = tiles_out != nullptr;
    HeadlessResult result = renderer.run(r);
    if (tiles_out) *tiles_out = result.tiles;
    if (frame_out) *frame_out = result.last_frame;
    if (graph_text) *graph_text = result.graph_text;
    return result.ground;
}

/// World (x, z) of the centre of ground pixel (i, j) (docs/design.md#ground-visibility-maps).
inline glm::dvec2 pixel_centre(const GroundRect& r, uint32_t w, uint32_t h, uint32_t i, uint32_t j) {
    return {r.x0 + (i + 0.5) * r.width() / w, r.z0 + (j + 0.5) * r.depth() / h};
}

/// Zeroth, first and second moments of a ground map, in world metres.
struct SpotMoments {
    double energy = 0;        ///< integral of V dA
    glm::dvec2 centroid{0.0}; ///< (x, z)
    glm::dmat2 covariance{0.0};
};

inline SpotMoments moments(const FloatImage& v, const GroundRect& r) {
    SpotMoments m;
    const double area = r.width() / v.width * r.depth() / v.height;
    for (uint32_t j = 0; j < v.height; ++j)
        for (uint32_t i = 0; i < v.width; ++i) {
            const double w = v.at(i, j);
            m.energy += w * area;
            m.centroid += w * area * pixel_centre(r, v.width, v.height, i, j);
        }
    if (m.energy <= 0) return m;
    m.centroid /= m.energy;
    for (uint32_t j = 0; j < v.height; ++j)
        for (uint32_t i = 0; i < v.width; ++i) {
            const glm::dvec2 d = pixel_centre(r, v.width, v.height, i, j) - m.centroid;
            m.covariance += (double(v.at(i, j)) * area / m.energy) * glm::outerProduct(d, d);
        }
    return m;
}

} // namespace kmr::test
