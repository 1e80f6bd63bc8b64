// procedural_tree: a tapered trunk, recursively spawned branches that stay inside a
// crown envelope, and leaf cards (or crossed pairs of sprig cards) scattered around the
// outermost twigs.

#include "komorebi/base/error.hpp"
#include "komorebi/scene/procedural.hpp"
#include "mesh_build.hpp"

#include <algorithm>
#include <cmath>
#include <glm/gtc/constants.hpp>

namespace kmr::scene {
namespace {

using namespace detail;

/// One wooden segment; weights are WindVertex::branch_weight at its ends.
struct Branch {
    glm::vec3 a, b;
    float ra, rb;
    float wa, wb;
    glm::vec3 pivot;
    int level; ///< 0 trunk, 1 primaries, ... params.depth twigs
};

/// The crown volume branches grow into, relative to the tree base.
struct Envelope {
    const TreeParams& p;

    bool inside(glm::vec3 q) const {
        const float r2 = q.x * q.x + q.z * q.z;
        if (p.conical) {
            const float bottom = p.crown_base - 0.5f;
            if (q.y > p.height || q.y < bottom) return false;
            const float r = p.crown_radius * (p.height - q.y) / (p.height - bottom);
            return r2 <= r * r;
        }
        // Ellipsoid with its top at the crown top, reaching a little below crown_base.
        const float a = 0.55f * (p.height - p.crown_base);
        const float cy = p.height - a;
        const float dy = (q.y - cy) / a;
        return r2 / (p.crown_radius * p.crown_radius) + dy * dy <= 1.0f;
    }

    /// Where q lies between the crown's axis (0) and its surface (1): the ellipsoid's
    /// normalised radius (1 for a cone, whose foliage fills it).
    float depth(glm::vec3 q) const {
        if (p.conical) return 1.0f;
        const float a = 0.55f * (p.height - p.crown_base);
        const float dy = (q.y - (p.height - a)) / a;
        return std::sqrt((q.x * q.x + q.z * q.z) / (p.crown_radius * p.crown_radius) + dy * dy);
    }

    /// Lowest point of the envelope.
    float bottom() const {
        return p.conical ? p.crown_base - 0.5f : p.height - 2.0f * 0.55f * (p.height - p.crown_base);
    }

    /// Distance from q (inside) along unit d to the envelope surface, by bisection.
    float distance(glm::vec3 q, glm::vec3 d) const {
        if (!inside(q)) return 0.0f;
        float lo = 0.0f, hi = 2.0f * (p.height + p.crown_radius);
        for (int i = 0; i < 24; ++i) {
            const float mid = 0.5f * (lo + hi);
            (inside(q + mid * d) ? lo : hi) = mid;
        }
        return lo;
    }
};

/// Unit vector from elevation (radians above horizontal) and azimuth.
glm::vec3 direction(float elevation, float azimuth) {
    return {std::cos(elevation) * std::cos(azimuth), std::sin(elevation), std::cos(elevation) * std::sin(azimuth)};
}

class TreeBuilder {
  public:
    TreeBuilder(const TreeParams& p, uint32_t seed) : p_(p), env_{p}, rng_(seed) {}

    std::vector<Branch> grow() {
        grow_trunk();
        const size_t trunk_end = branches_.size();
        const float golden = glm::pi<float>() * (3.0f - std::sqrt(5.0f));
        const float top = p_.crown_base + 0.85f * (p_.height - p_.crown_base);
        for (int k = 0; k < p_.primary_branches; ++k) {
            const float f =
                (static_cast<float>(k) + rng_.uniform(0.1f, 0.9f)) / static_cast<float>(p_.primary_branches);
            const float y = p_.crown_base + f * (top - p_.crown_base);
            // Primaries rise steeply low on a broadleaf and flatten near the top; a
            // conifer's stay near horizontal and droop.
            float elev = p_.conical ? glm::radians(rng_.uniform(-5.0f, 20.0f)) - p_.droop * 0.4f
                                    : glm::radians(rng_.uniform(25.0f, 55.0f) + 15.0f * f);
            const glm::vec3 d = direction(elev, golden * static_cast<float>(k) + rng_.uniform(-0.3f, 0.3f));
            const Branch* parent = trunk_at(y, trunk_end);
            const float t = (y - parent->a.y) / (parent->b.y - parent->a.y);
            const glm::vec3 start = glm::mix(parent->a, parent->b, t);
            const float r = 0.55f * glm::mix(parent->ra, parent->rb, t);
            grow_branch(start, d, 0.95f * env_.distance(start, d), r, glm::mix(parent->wa, parent->wb, t), 1);
        }
        return branches_;
    }

  private:
    void grow_trunk() {
        constexpr int kSegments = 6;
        const float top = p_.crown_base + 0.9f * (p_.height - p_.crown_base);
        glm::vec3 lean(rng_.uniform(-0.04f, 0.04f), 1.0f, rng_.uniform(-0.04f, 0.04f));
        glm::vec3 a(0.0f);
        for (int i = 0; i < kSegments; ++i) {
            const float f0 = static_cast<float>(i) / kSegments, f1 = static_cast<float>(i + 1) / kSegments;
            // The first segment stands straight so its base ring lies on y = 0.
            glm::vec3 b = a + (top / kSegments) * (i == 0 ? glm::vec3(0, 1, 0) : glm::normalize(lean));
            b.y = top * f1;
            lean += glm::vec3(rng_.uniform(-0.05f, 0.05f), 0.0f, rng_.uniform(-0.05f, 0.05f));
            auto radius = [&](float f) { return p_.trunk_radius * (1.0f - 0.8f * f); };
            auto weight = [&](float f) { return 0.1f * f * f; };
            branches_.push_back({a, b, radius(f0), radius(f1), weight(f0), weight(f1), glm::vec3(0.0f), 0});
            a = b;
        }
    }

    const Branch* trunk_at(float y, size_t trunk_end) const {
        for (size_t i = 0; i < trunk_end; ++i)
            if (y <= branches_[i].b.y) return &branches_[i];
        return &branches_[trunk_end - 1];
    }

    void grow_branch(glm::vec3 a, glm::vec3 d, float length, float ra, float wa, int level) {
        if (length < 0.08f) return;
        const float end_weight = 0.1f + 0.9f * static_cast<float>(level) / static_cast<float>(p_.depth);
        const glm::vec3 b = a + length * d;
        const float rb = std::max(0.35f * ra, 0.004f);
        branches_.push_back({a, b, ra, rb, wa, end_weight, a, level});
        if (level >= p_.depth) return;
        const Branch self = branches_.back();
        for (int c = 0; c < p_.children; ++c) {
            const float t =
                0.3f + 0.65f * (static_cast<float>(c) + rng_.uniform(0.2f, 0.8f)) / static_cast<float>(p_.children);
            const glm::vec3 start = glm::mix(self.a, self.b, t);
            // Tilt away from the parent by branch_angle around a random roll, then pull
            // slightly toward the light (up) and outward from the trunk.
            const glm::vec3 e1 = perpendicular(d), e2 = glm::cross(d, e1);
            const float roll = rng_.uniform(0.0f, glm::two_pi<float>());
            const glm::vec3 side = std::cos(roll) * e1 + std::sin(roll) * e2;
            const float angle = glm::radians(p_.branch_angle * rng_.uniform(0.7f, 1.2f));
            glm::vec3 cd = std::cos(angle) * d + std::sin(angle) * side;
            const glm::vec3 outward = glm::normalize(glm::vec3(start.x, 0.0f, start.z) + glm::vec3(1e-4f, 0, 0));
            cd = glm::normalize(cd + 0.25f * glm::vec3(0, 1 - p_.droop, 0) + 0.2f * outward);
            const float len = std::min(0.6f * length * rng_.uniform(0.8f, 1.1f), 0.95f * env_.distance(start, cd));
            grow_branch(start, cd, len, 0.6f * glm::mix(self.ra, self.rb, t), glm::mix(self.wa, self.wb, t), level + 1);
        }
    }

    const TreeParams& p_;
    Envelope env_;
    Rng rng_;
    std::vector<Branch> branches_;

  public:
    Rng& rng() { return rng_; }
};

void add_wood(Mesh& mesh, const std::vector<Branch>& branches, glm::vec3 base) {
    for (const Branch& br : branches) {
        const int sides = br.level == 0 ? 10 : std::max(3, 7 - 2 * br.level);
        const uint32_t first = add_frustum(mesh, base + br.a, base + br.b, br.ra, br.rb, sides);
        mesh.wind.resize(mesh.positions.size());
        for (size_t v = first; v < mesh.positions.size(); ++v) {
            const bool top = (v - first) % 2 == 1;
            mesh.wind[v] = {base + br.pivot, top ? br.wb : br.wa, 0.0f, 0.0f};
        }
    }
}

/// Parameter in [0, 1] of the point of segment ab closest to q.
float closest_t(glm::vec3 a, glm::vec3 b, glm::vec3 q) {
    const glm::vec3 ab = b - a;
    return std::clamp(glm::dot(q - a, ab) / std::max(glm::dot(ab, ab), 1e-12f), 0.0f, 1.0f);
}

/// The twigs foliage hangs on: the two outermost branch levels.
std::vector<const Branch*> outer_twigs(const TreeParams& p, const std::vector<Branch>& branches) {
    std::vector<const Branch*> twigs;
    for (const Branch& br : branches)
        if (br.level >= std::max(1, p.depth - 1)) twigs.push_back(&br);
    if (twigs.empty()) throw InputError("procedural_tree '" + p.name + "': crown too small for any branch");
    return twigs;
}

/// Where foliage grows: `point` near `twig`, whose closest point to it is at parameter t.
struct Shoot {
    glm::vec3 point;
    const Branch* twig;
    float t;
};

/// Foliage fills the crown volume where there is wood to hang on: a shoot's point drawn
/// uniformly in the envelope is kept when a twig lies within leaf_spread (after 64 draws
/// the last one is kept). Shoots fill the outer `shell` of the envelope (a real crown's
/// interior is shaded and bare): the columns at the crown's edge get nearly the leaf area
/// of the central ones, and the wood inside is hidden.
Shoot draw_shoot(const TreeParams& p, const Envelope& env, const std::vector<const Branch*>& twigs, Rng& rng) {
    const float bottom = env.bottom();
    Shoot shoot{glm::vec3(0.0f), nullptr, 0.0f};
    for (int attempt = 0; attempt < 64; ++attempt) {
        glm::vec3 q;
        do
            q = glm::vec3(rng.uniform(-p.crown_radius, p.crown_radius), rng.uniform(bottom, p.height),
                          rng.uniform(-p.crown_radius, p.crown_radius));
        while (!env.inside(q) || env.depth(q) < 1.0f - p.shell);
        float best = 1e30f;
        for (const Branch* b : twigs) {
            const float bt = closest_t(b->a, b->b, q);
            const float d = glm::length(q - glm::mix(b->a, b->b, bt));
            if (d < best) best = d, shoot.twig = b, shoot.t = bt;
        }
        shoot.point = q;
        if (best <= p.leaf_spread) break;
    }
    return shoot;
}

/// Leaves hang in shoots of params.clump leaves within clump_radius of the shoot's point.
/// The shoots clump the foliage (a real crown's clumping index is ~0.7), opening gaps
/// between them.
void add_leaves(Mesh& mesh, const TreeParams& p, const Envelope& env, const std::vector<Branch>& branches,
                glm::vec3 base, Rng& rng) {
    const std::vector<const Branch*> twigs = outer_twigs(p, branches);
    const int clump = std::max(1, p.clump);
    Shoot shoot{};
    for (int k = 0; k < p.leaves; ++k) {
        if (k % clump == 0) shoot = draw_shoot(p, env, twigs, rng);
        // A leaf of the shoot: within clump_radius of its point (a uniform ball), kept
        // inside the envelope.
        glm::vec3 petiole = shoot.point;
        if (clump > 1)
            for (int attempt = 0; attempt < 8; ++attempt) {
                const glm::vec3 d(rng.uniform(-1.0f, 1.0f), rng.uniform(-1.0f, 1.0f), rng.uniform(-1.0f, 1.0f));
                const glm::vec3 q = shoot.point + p.clump_radius * d;
                if (glm::dot(d, d) <= 1.0f && env.inside(q)) {
                    petiole = q;
                    break;
                }
            }
        const Branch& twig = *shoot.twig;
        const float t = shoot.t;
        const glm::vec3 offset = petiole - glm::mix(twig.a, twig.b, t);
        // Leaf blades face mostly up (toward the light) with a random tilt; the axis
        // points away from the twig.
        const glm::vec3 n = glm::normalize(glm::vec3(rng.uniform(-0.7f, 0.7f), 1.0f, rng.uniform(-0.7f, 0.7f)));
        glm::vec3 axis = offset + glm::normalize(twig.b - twig.a) * 0.2f +
                         glm::vec3(rng.uniform(-0.3f, 0.3f), 0, rng.uniform(-0.3f, 0.3f));
        axis -= glm::dot(axis, n) * n;
        axis = glm::length(axis) > 1e-4f ? glm::normalize(axis) : perpendicular(n);
        const glm::vec3 side = glm::cross(axis, n); // side x axis = n: counter-clockwise from n
        const float length = rng.uniform(p.leaf_min, p.leaf_max);
        const glm::vec3 half_w = 0.5f * p.leaf_aspect * length * side;
        const glm::vec3 q = base + petiole, tip = q + length * axis;
        add_quad(mesh, q - half_w, q + half_w, tip + half_w, tip - half_w, n);
        const float weight = glm::mix(twig.wa, twig.wb, t);
        const float phase = rng.unit();
        const glm::vec3 pivot = base + twig.pivot;
        mesh.wind.insert(mesh.wind.end(), {{pivot, weight, 0.0f, phase},
                                           {pivot, weight, 0.0f, phase},
                                           {pivot, weight, 1.0f, phase},
                                           {pivot, weight, 1.0f, phase}});
    }
}

/// Appends a square sprig card of side `size` hanging from the middle of its attachment
/// edge at `attach` along unit `axis`, spanning unit `side` (perpendicular to axis). Its
/// normal is turned to face up; the material is double-sided.
void add_card(Mesh& mesh, glm::vec3 attach, glm::vec3 axis, glm::vec3 side, float size) {
    glm::vec3 n = glm::cross(side, axis); // side x axis = n: counter-clockwise from n
    if (n.y < 0.0f) side = -side, n = -n;
    const glm::vec3 half = 0.5f * size * side, far = attach + size * axis;
    add_quad(mesh, attach - half, attach + half, far + half, far - half, n);
}

/// params.sprigs crossed pairs of sprig cards, one pair per shoot, as game trees are
/// built: the two cards share the axis from the shoot's point outward, at right angles
/// about it, so the sprig looks full from every side.
void add_sprigs(Mesh& mesh, const TreeParams& p, const Envelope& env, const std::vector<Branch>& branches,
                glm::vec3 base, Rng& rng) {
    const std::vector<const Branch*> twigs = outer_twigs(p, branches);
    for (int k = 0; k < p.sprigs; ++k) {
        const Shoot shoot = draw_shoot(p, env, twigs, rng);
        const Branch& twig = *shoot.twig;
        // Away from the twig and on along it, yawed and tilted at random (braces: the draws
        // happen in order); flattened, since a sprig standing upright would show the sun
        // only the edges of its cards.
        const glm::vec3 off_twig = shoot.point - glm::mix(twig.a, twig.b, shoot.t);
        glm::vec3 axis = (glm::length(off_twig) > 1e-4f ? glm::normalize(off_twig) : glm::vec3(0.0f)) +
                         0.5f * glm::normalize(twig.b - twig.a) +
                         glm::vec3{rng.uniform(-0.6f, 0.6f), rng.uniform(-0.6f, 0.6f), rng.uniform(-0.6f, 0.6f)};
        axis.y *= 0.5f;
        axis = glm::length(axis) > 1e-4f ? glm::normalize(axis) : glm::vec3(1, 0, 0);
        const float size = rng.uniform(p.sprig_min, p.sprig_max);
        // Turned back into the crown where it would stick out, to keep the crown's outline.
        if (!env.inside(shoot.point + size * axis)) axis = -axis;
        const glm::vec3 e1 = perpendicular(axis), e2 = glm::cross(axis, e1);
        const float roll = rng.uniform(0.0f, glm::two_pi<float>());
        const glm::vec3 side = std::cos(roll) * e1 + std::sin(roll) * e2;
        const float weight = glm::mix(twig.wa, twig.wb, shoot.t);
        const glm::vec3 pivot = base + twig.pivot;
        for (const glm::vec3& card_side : {side, glm::cross(axis, side)}) {
            add_card(mesh, base + shoot.point, axis, card_side, size);
            const float phase = rng.unit();
            mesh.wind.insert(mesh.wind.end(), {{pivot, weight, 0.0f, phase},
                                               {pivot, weight, 0.0f, phase},
                                               {pivot, weight, 1.0f, phase},
                                               {pivot, weight, 1.0f, phase}});
        }
    }
}

} // namespace

TreeParams tree_preset(const std::string& name) {
    TreeParams p;
    p.name = name;
    // Leaf counts, sizes and shoots chosen so that, seen from a sun 60 degrees up, 5-20 % of
    // the crown's core is open, as in real crowns of leaf area index 3-5 (crown_test).
    if (name == "maple") {
        p.leaves = 16000;
        p.leaf_min = 0.07f;
        p.leaf_max = 0.10f;
        p.leaf_aspect = 1.0f;
        p.leaf_spread = 0.6f;
        p.clump = 6;
        p.clump_radius = 0.15f;
        p.shell = 0.65f;
        return p;
    }
    if (name == "birch") {
        p.height = 11.0f;
        p.crown_base = 4.0f;
        p.crown_radius = 1.8f;
        p.trunk_radius = 0.13f;
        p.primary_branches = 18;
        p.branch_angle = 35.0f;
        p.leaves = 16000;
        p.leaf_min = 0.065f;
        p.leaf_max = 0.095f;
        p.leaf_aspect = 0.7f;
        p.leaf_spread = 0.3f;
        p.clump = 5;
        p.clump_radius = 0.12f;
        p.shell = 0.5f;
        p.leaf_shape = LeafShape::Ovate;
        p.leaf_color = {0.30f, 0.50f, 0.10f};
        p.bark_color = {0.75f, 0.73f, 0.68f};
        return p;
    }
    if (name == "pine") {
        p.height = 8.0f;
        p.crown_base = 2.0f;
        p.crown_radius = 2.2f;
        p.conical = true;
        p.trunk_radius = 0.16f;
        p.primary_branches = 28;
        p.children = 3;
        p.depth = 2;
        p.branch_angle = 40.0f;
        p.droop = 0.5f;
        p.leaves = 10000;
        p.leaf_min = 0.07f;
        p.leaf_max = 0.10f;
        p.clump = 4;
        p.clump_radius = 0.12f;
        p.leaf_aspect = 0.9f;
        p.leaf_spread = 0.3f;
        p.leaf_shape = LeafShape::Needles;
        p.leaf_color = {0.10f, 0.28f, 0.10f};
        p.bark_color = {0.35f, 0.22f, 0.15f};
        return p;
    }
    if (name == "oak_cards") {
        // An 18 m open-grown oak as a game asset: sprig cards instead of single leaves.
        p.height = 18.0f;
        p.crown_base = 5.0f;
        p.crown_radius = 6.5f;
        p.trunk_radius = 0.4f;
        p.primary_branches = 22;
        p.branch_angle = 50.0f;
        p.sprigs = 2600;
        p.sprig_min = 0.5f;
        p.sprig_max = 1.0f;
        p.sprig_texture_size = 512; // 1.5 mm texels on a 0.75 m card; 1024 takes 4x as long to draw
        p.sprig_texture_leaves = 48;
        p.leaf_spread = 0.35f;
        p.shell = 0.5f;
        p.leaf_color = {0.20f, 0.38f, 0.10f};
        p.bark_color = {0.28f, 0.24f, 0.20f};
        return p;
    }
    throw InputError("tree preset '" + name + "' unknown (maple, birch, pine, oak_cards)");
}

Scene procedural_tree(const TreeParams& params, uint32_t seed, glm::vec3 base) {
    if (!(params.height > params.crown_base && params.crown_base >= 0.0f && params.crown_radius > 0.0f &&
          params.depth >= 1 && params.leaves >= 0 && params.leaf_min > 0.0f && params.leaf_max >= params.leaf_min &&
          params.shell > 0.0f && params.shell <= 1.0f && params.clump_radius >= 0.0f && params.sprigs >= 0 &&
          params.sprig_min > 0.0f && params.sprig_max >= params.sprig_min))
        throw InputError("procedural_tree '" + params.name + "': inconsistent TreeParams");
    TreeBuilder builder(params, seed);
    const std::vector<Branch> branches = builder.grow();

    Scene scene;
    scene.textures.push_back(params.sprigs > 0 ? sprig_texture(params.leaf_shape, params.sprig_texture_size,
                                                               params.sprig_texture_leaves, seed)
                                               : leaf_texture(params.leaf_shape));
    Material leaf;
    leaf.name = params.name + "/leaf";
    leaf.alpha_mode = AlphaMode::Mask;
    leaf.alpha_cutoff = 0.5f;
    leaf.base_color_factor = glm::vec4(params.leaf_color, 1.0f);
    leaf.base_color_texture = 0;
    leaf.double_sided = true;
    const uint32_t bark = add_material(scene, flat_material(params.name + "/bark", params.bark_color));
    const uint32_t leaf_mat = add_material(scene, leaf);

    Mesh& wood = add_mesh(scene, params.name + "/wood", bark);
    add_wood(wood, branches, base);
    Mesh& leaves = add_mesh(scene, params.name + "/leaves", leaf_mat);
    if (params.sprigs > 0)
        add_sprigs(leaves, params, Envelope{params}, branches, base, builder.rng());
    else
        add_leaves(leaves, params, Envelope{params}, branches, base, builder.rng());
    return scene;
}

} // namespace kmr::scene
