#pragma once
// ReferenceScene internals shared by the Embree build (embree_scene.cpp) and the samplers
// (visibility.cpp). Private to komorebi_reference.

#include "komorebi/reference/reference.hpp"

#include <embree3/rtcore.h>
#include <glm/glm.hpp>
#include <memory>
#include <vector>

namespace kmr::reference {

/// What a filter function needs to decide how much one hit occludes.
struct GeometryInfo {
    scene::AlphaMode mode = scene::AlphaMode::Opaque;
    float cutoff = 0.5f;
    float factor_alpha = 1.0f;
    const scene::Texture* texture = nullptr; // null: factor only
    std::vector<glm::vec2> uvs;              // per vertex; empty without a texture
    std::vector<uint32_t> indices;

    /// Alpha at barycentrics (u, v) of triangle `prim` (Embree's convention:
    /// p = (1 - u - v) p0 + u p1 + v p2).
    float alpha(unsigned prim, float u, float v) const;
};

struct ReferenceScene::Impl {
    RTCDevice device = nullptr;
    RTCScene scene = nullptr;
    std::vector<RTCScene> instanced;                       // one per instanced mesh, placed by instance geometries
    std::vector<std::unique_ptr<GeometryInfo>> geometries; // stable addresses for Embree
    std::vector<scene::Texture> textures;                  // owned copies the infos point at

    ~Impl();
};

} // namespace kmr::reference
