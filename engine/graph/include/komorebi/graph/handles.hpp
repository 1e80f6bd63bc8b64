#pragma once
// Typed, versioned handles to graph resources (Filament's FrameGraphId). Every write returns
// a new version; holding an old one after a later write is a stale handle, and using it is
// an error at declaration. Names are only for debugging; handles are what passes exchange.

#include <compare>
#include <cstdint>
#include <limits>

namespace kmr::graph {

/// A resource of the graph at one version. `Tag` keeps images and buffers apart at compile
/// time, so `builder.sample(buffer)` does not build.
template <typename Tag> struct Handle {
    static constexpr uint32_t invalid_index = std::numeric_limits<uint32_t>::max();

    uint32_t index = invalid_index; ///< the resource, an index into RenderGraph::resources()
    uint32_t version = 0;           ///< 0 when created or imported, +1 per write

    /// False for a default-constructed handle.
    bool valid() const { return index != invalid_index; }
    auto operator<=>(const Handle&) const = default;
};

struct ImageTag;
struct BufferTag;
/// A 2D image (transient or imported) at one version.
using ImageHandle = Handle<ImageTag>;
/// A buffer (transient or imported) at one version.
using BufferHandle = Handle<BufferTag>;

/// A pass, by declaration index (what RenderGraph::add_pass returns).
struct PassId {
    uint32_t index = std::numeric_limits<uint32_t>::max();
    auto operator<=>(const PassId&) const = default;
};

} // namespace kmr::graph
