#pragma once
// Deterministic procedural scenes for tests, samples and benchmarks. World units are
// metres, +Y up, ground y = 0, North = -Z, East = +X. The same arguments (and seed)
// always give bit-identical geometry: randomness comes from a fixed PCG32 stream, never
// from std:: distributions, whose output differs between standard libraries.

#include "komorebi/scene/scene.hpp"

#include <cstdint>
#include <string>
#include <vector>

namespace kmr::scene {

/// Shape of the opening in a pinhole plate.
enum class HoleShape : uint8_t { Square, Circle };

/// One opening: a square of side `size` or a circle of diameter `size` (metres),
/// centred at (cx, cz) in world x/z. The circle is a 64-gon inscribed in it.
struct Hole {
    HoleShape shape = HoleShape::Circle;
    float size = 0.02f;
    float cx = 0.0f;
    float cz = 0.0f;
};

/// A thin opaque horizontal plate at height `height` covering |x|, |z| <= half_size
/// with `hole` left open. Single-sided triangles facing +Y (both faces cast). The hole,
/// with the ring around a circle, must lie inside the plate or InputError is thrown.
Scene pinhole_plate(float height, float half_size, const Hole& hole);

/// Two pinhole plates at heights h1 and h2 (e.g. 3 m apart), each with its own hole,
/// so light must pass both openings (offset holes test the layered kernel).
Scene stacked_plates(float h1, float h2, const Hole& hole1, const Hole& hole2, float half_size = 1.0f);

/// A plate at `height` over |x|, |z| <= half_size divided into square cells of side
/// `cell_size`; exactly round(open_fraction * cells) cells, chosen by `seed`, are open,
/// the rest opaque (merged into row runs). Cells that do not fit whole are dropped.
Scene random_mask_plate(float height, float half_size, float open_fraction, float cell_size, uint32_t seed);

/// Silhouettes the procedural leaf textures can draw.
enum class LeafShape : uint8_t {
    Lobed,  ///< maple-like, five pointed lobes
    Ovate,  ///< birch-like, pointed oval with serrated edge
    Needles ///< a fan of pine needles from one base point
};

/// Draws a `size` x `size` RGBA8 leaf texture whose alpha is the silhouette (edges
/// anti-aliased by 4x4 supersampling). Row 0 is the leaf tip, the last row the petiole.
Texture leaf_texture(LeafShape shape, uint32_t size = 64);

/// Draws a `size` x `size` RGBA8 sprig texture, the way game trees paint foliage: a thin
/// twig from the middle of the last row (the attachment edge) toward row 0, carrying
/// `leaves` leaf silhouettes of `shape` on short stalks at random places, angles and sizes
/// (4x4 supersampled alpha). Leaves are sized so that 35-50 % of the texels have alpha
/// >= 0.5 whatever `shape` and `leaves`; the border stays clear so the texture does not
/// bleed when wrapped. The same arguments give the same texture. InputError for size < 16
/// or leaves < 0.
Texture sprig_texture(LeafShape shape, uint32_t size, int leaves, uint32_t seed);

/// Parameters of procedural_tree. Defaults describe a broad deciduous tree.
struct TreeParams {
    std::string name = "tree";
    float height = 9.0f;        ///< top of the crown above the base, metres
    float crown_base = 3.0f;    ///< height of the lowest branches
    float crown_radius = 2.5f;  ///< horizontal radius of the crown envelope
    bool conical = false;       ///< cone envelope (conifer) instead of an ellipsoid
    float trunk_radius = 0.18f; ///< at the base
    int primary_branches = 16;  ///< branches leaving the trunk
    int children = 3;           ///< sub-branches per branch
    int depth = 3;              ///< branch levels below the trunk (1 = primaries only)
    float branch_angle = 45.0f; ///< degrees between a child and its parent
    float droop = 0.0f;         ///< how far primaries bend down (0..1), conifer-like
    int leaves = 14000;         ///< leaf cards
    float leaf_min = 0.05f;     ///< card length range, metres (4-10 cm leaves)
    float leaf_max = 0.09f;
    float leaf_aspect = 0.85f; ///< card width / length
    float leaf_spread = 0.35f; ///< how far a shoot may sit from the nearest twig, metres
    int clump = 1;             ///< leaves per shoot (1: every leaf placed on its own)
    float clump_radius = 0.0f; ///< how far a shoot's leaves spread from its point, metres
    float shell = 1.0f;        ///< shoots in the envelope's outer shell, as a share of its radius (1: all of it)
    LeafShape leaf_shape = LeafShape::Lobed;
    glm::vec3 leaf_color{0.25f, 0.45f, 0.12f};
    glm::vec3 bark_color{0.30f, 0.23f, 0.17f};
    /// > 0: the foliage is this many crossed pairs of sprig cards (two alpha-MASK quads at
    /// right angles through one centre, each painted with many leaves by sprig_texture), as
    /// game assets are built, instead of `leaves` single-leaf cards. One pair per shoot
    /// (clump and clump_radius do not apply); leaf_spread and shell place the shoots.
    int sprigs = 0;
    float sprig_min = 0.5f; ///< card side range, metres
    float sprig_max = 1.0f;
    uint32_t sprig_texture_size = 512; ///< side of the sprig texture, texels
    int sprig_texture_leaves = 48;     ///< leaves painted on the sprig texture
};

/// Presets: "maple" (broad, dense), "birch" (tall, narrow, small leaves), "pine"
/// (conical, needle clusters), "oak_cards" (an 18 m oak-like broadleaf whose foliage is
/// 2 600 crossed pairs of sprig cards, as a game asset). InputError listing the names for
/// other names.
TreeParams tree_preset(const std::string& name);

/// A tree standing at `base` (y should be 0): a tapered trunk, recursive branches
/// (tapered cylinders) and params.leaves alpha-MASK leaf cards with a procedural leaf
/// texture. Two meshes, "<name>/wood" (opaque) then "<name>/leaves" (MASK), with
/// WindVertex filled for every vertex. Leaf card k occupies vertices 4k..4k+3 (petiole
/// left, petiole right, tip right, tip left) and indices 6k..6k+5. With params.sprigs > 0
/// the leaves mesh holds sprig cards instead, with the sprig texture: pair k is cards
/// 2k and 2k+1, square, sharing the axis from the attachment point (the middle of their
/// first edge) to the far edge, at right angles to each other; card c occupies vertices
/// 4c..4c+3 (attachment left, attachment right, far right, far left, UVs (0,1) (1,1)
/// (1,0) (0,0)) and indices 6c..6c+5, its flutter weight 0 at the attachment edge and 1
/// at the far edge.
Scene procedural_tree(const TreeParams& params, uint32_t seed, glm::vec3 base = glm::vec3(0.0f));

/// A ground quad at y = 0 covering |x|, |z| <= half_size, facing up. Receives, casts.
Scene ground_plane(float half_size);

/// An axis-aligned box receiver with its bottom on y = 0 (or wherever centre - half
/// puts it), 24 vertices with outward normals. Receives, casts.
Scene box(glm::vec3 centre, glm::vec3 half_extents, const std::string& name = "box");

/// A park bench (seat, backrest, four legs) 1.6 m long, seat 0.45 m high, standing on
/// y = 0 at `position`, rotated `yaw_degrees` about +Y. Receives, casts.
Scene bench(glm::vec3 position, float yaw_degrees);

/// The default demo scene: an 80 m lawn (textured: grass and soil), a maple, a birch and a pine, a bench under the
/// maple and a box beside the birch; under 100k triangles so a CPU Vulkan driver copes.
Scene sample_garden();

/// Parameters of procedural_forest. The defaults give 1.22M triangles (45 000 of them
/// ground), built in about 1 s and 160 MB.
struct ForestParams {
    int trees = 40;            ///< [0, 1000], or [0, 100000] with species > 0
    float side = 150.0f;       ///< side of the square of ground, centred on the origin, metres
    float min_spacing = 8.0f;  ///< least distance between two trunks, metres
    float cell_size = 1.0f;    ///< ground grid cells, metres (whole cells fill the side; at most 1024 a side)
    float hill_height = 0.0f;  ///< hills rise from y = 0 to this height; 0: flat ground at y = 0
    float leaves_scale = 1.0f; ///< multiplies every preset's leaf count (a light forest for tests)
    /// tree_preset names the trees are drawn from, at random.
    std::vector<std::string> presets = {"maple", "birch", "pine"};
    /// 0: every tree is a mesh of its own. > 0: this many trees are built once (from
    /// `presets` in turn) and every tree is an instance of one of them, turned and scaled
    /// at random: a forest as engines ship it, whose memory grows with the species.
    int species = 0;
};

/// A forest: params.trees trees from tree_preset scattered over the square by dart
/// throwing (no two trunks closer than min_spacing, trunks kept a crown radius inside the
/// edges so the crowns stay over the ground) on a grid ground mesh "ground" with the
/// garden's lawn, the first mesh. With hills every trunk base stands at the ground mesh's
/// height under it. Tree k's meshes are "<preset>_<k>/wood" and "<preset>_<k>/leaves";
/// with species, species s's are "<preset>_species<s>/wood" and ".../leaves", each with
/// its instances. InputError for parameters out of range or trees that do not fit at that
/// spacing.
Scene procedural_forest(const ForestParams& params, uint32_t seed);

/// A small benchmark scene: a dense maple and a dense birch 6-8 m apart (distance and
/// direction from `seed`), centred on the origin, on a flat 40 m grid ground mesh.
Scene procedural_glade(uint32_t seed);

/// The scenes a program can name: "garden" (sample_garden), "forest" (procedural_forest
/// with the defaults, seed 1), "forest:TREES,SIDE" (sized_forest) and "glade"
/// (procedural_glade, seed 1). InputError listing these names for any other.
Scene builtin_scene(const std::string& name);

/// The parameters of an instanced forest of `trees` trees over a `side` metres square, as
/// "forest:TREES,SIDE" names it: four card-built oaks (oak_cards, four seeds) as instances,
/// spacing and ground cells scaled to the size.
ForestParams sized_forest(int trees, float side);

} // namespace kmr::scene
