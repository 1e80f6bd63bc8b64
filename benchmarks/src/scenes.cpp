#include "scenes.hpp"

#include "komorebi/base/error.hpp"
#include "komorebi/harness/sun_image_file.hpp"
#include "komorebi/scene/procedural.hpp"

#include <algorithm>
#include <cmath>
#include <functional>

namespace kmr::bench {

namespace {

constexpr double kSunRadiusDeg = 0.2666;
constexpr float kRandomOpenFraction = 0.3f;
constexpr double kRandomCellTexels = 4.0; ///< random plate cell side, in texels
constexpr uint32_t kRandomSeed = 7;

double tan_deg(double deg) {
    return std::tan(deg * M_PI / 180.0);
}

/// Horizontal unit vector toward the sun (zero at the zenith).
glm::dvec3 toward_sun(const sun::SunFrame& f) {
    const glm::dvec3 h(f.L.x, 0.0, f.L.z);
    const double n = glm::length(h);
    return n > 1e-9 ? h / n : glm::dvec3(0.0);
}

/// Ground offset of an occluder at height h above the receiver it shadows.
glm::dvec3 shift(const sun::SunFrame& f, double h) {
    return f.elevation_deg >= 90.0 ? glm::dvec3(0.0) : toward_sun(f) * (h / tan_deg(f.elevation_deg));
}

void translate(scene::Scene& s, const glm::dvec3& d) {
    const glm::vec3 v(d);
    for (scene::Mesh& m : s.meshes) {
        if (!m.instances.empty()) { // the placements move, the mesh's own space does not
            for (scene::Instance& at : m.instances)
                for (int r = 0; r < 3; ++r)
                    at.rows[r].w += v[r];
            continue;
        }
        for (glm::vec3& p : m.positions)
            p += v;
        for (scene::WindVertex& w : m.wind)
            w.pivot += v;
    }
}

GroundRect square(const glm::dvec3& c, double side) {
    return {c.x - 0.5 * side, c.z - 0.5 * side, c.x + 0.5 * side, c.z + 0.5 * side};
}

sun::ShapeDesc shape_desc(SunShape shape, double radius_deg, const std::string& source_dir) {
    sun::ShapeDesc d;
    d.radius_deg = radius_deg;
    switch (shape) {
    case SunShape::Disk:
        break;
    case SunShape::LimbDarkened:
        d.kind = sun::ShapeKind::LimbDarkened, d.limb_u = 0.6;
        break;
    case SunShape::Eclipse:
        d.kind = sun::ShapeKind::Eclipse;
        d.moon_dx_deg = 0.45 * radius_deg; // a crescent open to the lower left
        d.moon_dy_deg = 0.30 * radius_deg;
        break;
    case SunShape::Star:
        d.kind = sun::ShapeKind::Image, d.image = kmr::load_sun_image(source_dir + "/samples/assets/sun_star.png");
        break;
    }
    return d;
}

/// The smallest knob in [lo, hi] (log-bisection) whose radius reaches `wanted`; radius()
/// grows with the knob.
double solve(const std::function<double(double)>& radius, double wanted, double lo, double hi, const char* what) {
    if (radius(hi) < wanted)
        throw InputError(std::string("a kernel radius of ") + std::to_string(wanted) + " texels needs " + what +
                         " beyond the sweep's limit at this map size");
    for (int i = 0; i < 60; ++i) {
        const double mid = std::sqrt(lo * hi);
        (radius(mid) < wanted ? lo : hi) = mid;
    }
    return std::sqrt(lo * hi);
}

LightSpace fit(const GroundRect& receivers, const scene::Bounds& casters, const sun::SunFrame& f, double radius_deg,
               uint32_t size, const glm::dvec3& origin) {
    LightSpaceRequest q;
    q.sun = f;
    q.sun_radius_deg = radius_deg;
    q.receivers = receivers;
    q.casters = casters;
    q.local_origin = origin;
    q.forced_map_size = size;
    q.ground_texel = 0.01;
    return fit_light_space(q);
}

scene::Bounds plate_bounds(const glm::dvec3& centre, double half, double y0, double y1) {
    scene::Bounds b;
    b.extend(glm::vec3(centre.x - half, y0, centre.z - half));
    b.extend(glm::vec3(centre.x + half, y1, centre.z + half));
    return b;
}

} // namespace

GroundRect shadow_footprint(const scene::Bounds& b, const sun::SunFrame& f) {
    double x0 = b.min.x, z0 = b.min.z, x1 = b.max.x, z1 = b.max.z;
    for (int c = 0; c < 8; ++c) {
        const glm::dvec3 p(c & 1 ? b.max.x : b.min.x, c & 2 ? b.max.y : b.min.y, c & 4 ? b.max.z : b.min.z);
        const glm::dvec3 g = p - (p.y / f.L.y) * f.L;
        x0 = std::min(x0, g.x), x1 = std::max(x1, g.x), z0 = std::min(z0, g.z), z1 = std::max(z1, g.z);
    }
    const double margin = 0.05 * std::max(x1 - x0, z1 - z0);
    return {x0 - margin, z0 - margin, x1 + margin, z1 + margin};
}

Stage build_stage(const Setting& s, const std::string& source_dir) {
    Stage st;
    const sun::SunFrame f = sun::make_sun_frame(s.elevation_deg, s.azimuth_deg);
    const double sin_e = f.L.y;
    const uint32_t n = s.map_size;

    if (s.scene == SceneKind::Tree) {
        // The thesis's tree: a fixed maple; the sun's size sets the radius at mid-crown.
        const scene::TreeParams params = scene::tree_preset("maple");
        st.scene = scene::procedural_tree(params, 1);
        const scene::Bounds b = st.scene.caster_bounds();
        st.receivers = shadow_footprint(b, f);
        st.origin = glm::dvec3(std::round(0.5 * (st.receivers.x0 + st.receivers.x1)), 0.0,
                               std::round(0.5 * (st.receivers.z0 + st.receivers.z1)));
        st.key_height = 0.5 * (params.crown_base + params.height);
        const double t = st.key_height / sin_e;
        auto radius = [&](double tan_a) {
            const double deg = std::atan(tan_a) * 180.0 / M_PI;
            return t * tan_a / fit(st.receivers, b, f, deg, n, st.origin).texel;
        };
        const double tan_a = solve(radius, s.radius_texels, 1e-6, tan_deg(10.0), "a sun radius");
        st.shape = shape_desc(s.shape, std::atan(tan_a) * 180.0 / M_PI, source_dir);
        st.error_rect = square(-shift(f, st.key_height), 1.5); // under the crown's centre
    } else {
        // Plates over a square of receivers that grows with the map (same texel, same
        // content per texel at every size); each plate is shifted toward the sun so that
        // the receivers' light passes through it.
        const double W = n * kPlateTexel;
        st.receivers = square(glm::dvec3(0.0), W);
        const double ratio = s.scene == SceneKind::Stacked ? 2.0 : 1.0; // upper plate at 2h
        auto half_size = [&](double h) { return 0.55 * W + 0.05 + glm::length(shift(f, ratio * h) - shift(f, h)); };
        auto bounds = [&](double h) { return plate_bounds(shift(f, h), half_size(h), h, ratio * h); };
        const double tan_a = tan_deg(kSunRadiusDeg);
        auto radius = [&](double h) {
            return (h / sin_e) * tan_a / fit(st.receivers, bounds(h), f, kSunRadiusDeg, n, st.origin).texel;
        };
        const double h = solve(radius, s.radius_texels, 0.01, 500.0, "a plate height");
        st.key_height = h;
        st.shape = shape_desc(s.shape, kSunRadiusDeg, source_dir);
        const double texel = fit(st.receivers, bounds(h), f, kSunRadiusDeg, n, st.origin).texel;
        const double spot = 2.0 * s.radius_texels * texel / sin_e; // spot length on the ground
        const glm::dvec3 c = shift(f, h);
        if (s.scene == SceneKind::RandomPlate) {
            // Cells of whole texels, their edges on texel edges (at e = 90): the sun pass then
            // rasterizes the mask exactly and the error is the kernel's alone.
            const double cell = kRandomCellTexels * texel;
            const double half = std::ceil(half_size(h) / cell) * cell;
            st.scene = scene::random_mask_plate(float(h), float(half), kRandomOpenFraction, float(cell), kRandomSeed);
            translate(st.scene, c);
            // 256 texels square, shifted half a texel: with 64 or 128 pixels every pixel centre
            // sits on a texel centre, so the error is the kernel's, not the bilinear resampling's.
            st.error_rect = square(glm::dvec3(-0.5 * texel, 0.0, -0.5 * texel), 256 * texel);
        } else if (s.scene == SceneKind::Pinhole) {
            // A hole half the sun image's diameter: a sun-shaped spot of peak V ~ 1/4.
            const scene::Hole hole{scene::HoleShape::Circle, float(std::max(s.radius_texels, 2.0) * texel), 0, 0};
            st.scene = scene::pinhole_plate(float(h), float(half_size(h)), hole);
            translate(st.scene, c);
            st.error_rect = square(glm::dvec3(0.0), std::max(3.0 * spot, 32 * texel));
        } else {
            // Holes as wide as the lower plate's sun image, the upper one on the same ray.
            const float d = float(2.0 * s.radius_texels * texel);
            const glm::dvec3 up = shift(f, ratio * h) - c;
            st.scene =
                scene::stacked_plates(float(h), float(ratio * h), {scene::HoleShape::Circle, d, 0, 0},
                                      {scene::HoleShape::Circle, d, float(up.x), float(up.z)}, float(half_size(h)));
            translate(st.scene, c);
            st.error_rect = square(glm::dvec3(0.0), std::max(3.0 * ratio * spot, 32 * texel));
        }
    }
    st.ls = fit(st.receivers, st.scene.caster_bounds(), f, st.shape.radius_deg, n, st.origin);
    st.radius_texels = (st.key_height / sin_e) * tan_deg(st.shape.radius_deg) / st.ls.texel;
    return st;
}

} // namespace kmr::bench
