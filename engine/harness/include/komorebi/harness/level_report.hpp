#pragma once
// A view level's work in words, for the apps' profiles and HUD: its texels rendered,
// filtered and kept this frame (kmr::LevelTexels), and how its receivers off the ground
// were evaluated.

#include "komorebi/results.hpp"

#include <string>

namespace kmr {

/// "0.94 M rendered, 0.94 M filtered, 0 kept; with wind every frame"; a kernel that ran on the
/// view's tiles only says "at most 0.94 M filtered"; a level taken from the cache "0 rendered, 0
/// filtered, 0.60 M kept"; the wind policy "every 2 frames" or "casters at rest".
std::string describe_texels(const LevelTexels& texels);

} // namespace kmr
