#include "komorebi/graph/traffic.hpp"

#include "komorebi/graph/access.hpp"
#include "komorebi/graph/resources.hpp"

#include <algorithm>

namespace kmr::graph {

namespace {

uint64_t resource_bytes(const ResourceDecl& d) {
    if (d.type == ResourceType::Buffer) return d.buffer.size;
    uint64_t bytes = 0;
    uint32_t w = d.image.width, h = d.image.height;
    for (uint32_t mip = 0; mip < std::max(d.image.mip_levels, 1u); ++mip) {
        bytes += uint64_t(w) * h * texel_bytes(d.image.format);
        w = std::max(w / 2, 1u);
        h = std::max(h / 2, 1u);
    }
    return bytes;
}

} // namespace

std::vector<PassTraffic> pass_traffic(const CompiledGraph& graph) {
    std::vector<PassTraffic> out;
    for (uint32_t p : graph.order) {
        const CompiledPass& pass = graph.passes[p];
        PassTraffic t{pass.name};
        for (const AccessDecl& a : pass.accesses) {
            const ResourceDecl& d = graph.resources[a.resource].decl;
            const uint64_t bytes = resource_bytes(d);
            const AccessInfo& info = access_info(a.access);
            // A write keeps contents only where there are some: an earlier version, or an import.
            const bool has_contents = a.version > 1 || d.imported;
            const bool loads = has_contents && (info.keeps_contents || a.load == LoadOp::Load);
            if (!info.writes || loads) t.bytes_read += bytes;
            if (info.writes) t.bytes_written += bytes;
        }
        out.push_back(std::move(t));
    }
    return out;
}

} // namespace kmr::graph
