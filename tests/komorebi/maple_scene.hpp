#pragma once
// The scene and view the receiver tests share: the sample maple on a 20 m ground plane,
// seen at eye level from south-east of its trunk.

#include "komorebi/harness/headless_renderer.hpp"
#include "komorebi/scene/procedural.hpp"
#include "plan/view_footprint.hpp"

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

/// The mask (and positions) of a `width` x `height` view from eye_level_under_maple(), no picture.
inline HeadlessRequest eye_level_mask_request(uint32_t width, uint32_t height) {
    HeadlessRequest r;
    r.view_width = width;
    r.view_height = height;
    r.view_visibility = true;
    r.view_picture = false;
    r.camera = eye_level_under_maple();
    return r;
}

} // namespace kmr::test
