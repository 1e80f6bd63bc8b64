// builtin_scene: the procedural scenes programs can ask for by name.

#include "komorebi/base/error.hpp"
#include "komorebi/scene/procedural.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace kmr::scene {

ForestParams sized_forest(int trees, float side) {
    ForestParams p;
    p.trees = trees;
    p.side = side;
    // Four oaks built the way game assets are (sprig cards), each placed many times.
    p.presets = {"oak_cards"};
    p.species = 4;
    // Trunks at least 60 % of the mean spacing apart (dart throwing jams near 75 %), at
    // most the small forest's 8 m; ground cells of side / 128 (16 k cells whatever the size).
    p.min_spacing = std::min(8.0f, 0.6f * side / std::sqrt(float(std::max(trees, 1))));
    p.cell_size = std::max(1.0f, side / 128.0f);
    return p;
}

Scene builtin_scene(const std::string& name) {
    if (name == "garden") return sample_garden();
    if (name == "forest") return procedural_forest(ForestParams{}, 1u);
    if (name == "glade") return procedural_glade(1u);
    if (name.rfind("forest:", 0) == 0) {
        int trees = 0;
        float side = 0.0f;
        char tail = 0;
        if (std::sscanf(name.c_str() + 7, "%d,%f%c", &trees, &side, &tail) != 2 || trees < 0 || !(side > 0.0f))
            throw InputError("built-in scene '" + name +
                             "': want forest:TREES,SIDE (say forest:10000,1000: 10 000 "
                             "trees over a 1 km square)");
        return procedural_forest(sized_forest(trees, side), 1u);
    }
    throw InputError("built-in scene '" + name + "' unknown (garden, forest, forest:TREES,SIDE, glade)");
}

} // namespace kmr::scene
