// builtin_scene: the procedural scenes programs can ask for by name.

#include "komorebi/base/error.hpp"
#include "komorebi/scene/procedural.hpp"

namespace kmr::scene {

Scene builtin_scene(const std::string& name) {
    if (name == "garden") return sample_garden();
    if (name == "forest") return procedural_forest(ForestParams{}, 1u);
    if (name == "glade") return procedural_glade(1u);
    throw InputError("built-in scene '" + name + "' unknown (garden, forest, glade)");
}

} // namespace kmr::scene
