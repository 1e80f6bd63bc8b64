#pragma once
// The scene and view the receiver tests share: the sample maple on a 20 m ground plane,
// seen at eye level from south-east of its trunk.

#include "komorebi/camera.hpp"
#include "komorebi/scene/procedural.hpp"

namespace kmr::test {

inline scene::Scene maple_on_ground() {
    scene::Scene s = scene::procedural_tree(scene::tree_preset("maple"), 1);
    s.append(scene::ground_plane(20));
    return s;
}

/// At eye level south-east of the maple's trunk, looking down north-west into the shade
/// (the sun is south at 60 degrees: the shade lies north of the crown's centre).
inline Camera eye_level_under_maple() {
    Camera c;
    c.position = {1.5, 1.6, 1.0};
    c.target = {-1.0, 0.0, -2.5};
    c.vertical_fov_deg = 60;
    return c;
}

} // namespace kmr::test
