#pragma once
// glTF 2.0 input and output for Scene. Loading flattens the node hierarchy into
// world-space meshes; saving writes those meshes back with identity nodes.

#include "komorebi/scene/scene.hpp"

#include <string>
#include <vector>

namespace kmr::scene {

/// How load_gltf treats recoverable problems.
struct GltfLoadOptions {
    /// A texture whose image file is missing or cannot be decoded is an InputError by
    /// default: a MASK leaf card without its alpha texture would cast as an opaque
    /// square and silently change every sun spot. When true the problem becomes a
    /// warning and the material is loaded untextured instead.
    bool allow_missing_textures = false;
    /// Trees whose meshes carry no _WIND_PIVOT / _WIND_PARAMS (every asset made by another
    /// tool) get wind data from their shape (derive_wind, derived_wind.hpp), each named in
    /// the warnings. False loads them without: they stand still in any wind.
    bool derive_wind = true;
};

/// Loads a .gltf (with external or embedded buffers and images) or .glb file.
///
/// Walks the default scene (or every root node when there is none), composes node
/// TRS/matrix transforms, and returns one world-space Mesh per triangle primitive:
/// positions, normals (inverse-transpose transformed; generated when absent), the UV
/// set the base colour texture uses (KHR_texture_transform applied), indices (generated
/// for non-indexed primitives; strips and fans converted to lists). Points and lines are
/// skipped with a warning. Textures are decoded to RGBA8. Komorebi's own extras
/// (casts/receives) and wind attributes written by save_gltf are read back; trees without
/// them get derived wind data unless options say otherwise.
///
/// Throws kmr::InputError naming the file and the element at fault for a missing file,
/// invalid JSON or GLB, a file without triangle meshes, out-of-range indices or
/// accessors, and (unless options say otherwise) missing or undecodable textures.
/// Warnings are appended to `warnings` when it is not null.
Scene load_gltf(const std::string& path, std::vector<std::string>* warnings = nullptr,
                const GltfLoadOptions& options = {});

/// Writes the scene as .glb (binary) or .gltf (JSON with base64-embedded buffers),
/// chosen by the extension. Textures are embedded as PNG. Each mesh becomes one node
/// with an identity transform; wind data is stored in the custom attributes
/// _WIND_PIVOT (VEC3) and _WIND_PARAMS (VEC3: branch weight, flutter weight, phase);
/// casts/receives go to the mesh's extras. Throws kmr::InputError for a bad extension,
/// an inconsistent scene or a file that cannot be written.
void save_gltf(const Scene& scene, const std::string& path);

} // namespace kmr::scene
