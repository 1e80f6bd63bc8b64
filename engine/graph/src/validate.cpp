// The validate step: every use a pass declares must be one its pass kind, the resource's
// type, format and (for imported resources) usage allow; every read must have a writer;
// the attachments of a graphics pass must agree in size; outputs must be the latest version.

#include "komorebi/graph/dump.hpp"
#include "komorebi/graph/error.hpp"
#include "steps.hpp"

#include <map>

namespace kmr::graph::steps {

namespace {

[[noreturn]] void fail(const CompiledPass& pass, const ResourceDecl& r, const std::string& what) {
    throw GraphError("pass '" + pass.name + "' " + what, pass.name, r.name);
}

bool is_attachment(Access a) {
    return a == Access::ColorOutput || a == Access::ColorOutputLoad || a == Access::DepthOutput ||
           a == Access::DepthOutputLoad || a == Access::DepthRead;
}

bool is_depth_access(Access a) {
    return a == Access::DepthOutput || a == Access::DepthOutputLoad || a == Access::DepthRead;
}

bool is_storage_access(Access a) {
    return a == Access::StorageReadFragment || a == Access::StorageReadCompute || a == Access::StorageWriteFragment ||
           a == Access::StorageWriteCompute;
}

void check_access(const CompiledGraph& graph, const CompiledPass& pass, const AccessDecl& a) {
    const ResourceDecl& r = graph.resources[a.resource].decl;
    const AccessInfo& info = access_info(a.access);
    const std::string use = "uses '" + r.name + "' as " + info.name;

    if (!(info.pass_kinds & (1u << static_cast<int>(pass.kind))))
        fail(pass, r, use + ", which a " + pass_kind_name(pass.kind) + " pass cannot do");
    const bool image = r.type == ResourceType::Image;
    if (!(info.types & (image ? ImagesOnly : BuffersOnly)))
        fail(pass, r, use + ", which a " + (image ? "image" : "buffer") + " does not allow");

    if (image) {
        const bool depth = is_depth_format(r.image.format);
        if ((a.access == Access::ColorOutput || a.access == Access::ColorOutputLoad) && depth)
            fail(pass, r, use + ", but its format " + format_name(r.image.format) + " is a depth format");
        if (is_depth_access(a.access) && !depth)
            fail(pass, r, use + ", but its format " + format_name(r.image.format) + " has no depth");
        if (is_storage_access(a.access) && depth)
            fail(pass, r, use + ", but storage access to a depth format is not supported");
    }

    if (r.imported) {
        VkFlags have = image ? r.image.usage : r.buffer.usage;
        VkFlags need = image ? info.image_usage : info.buffer_usage;
        if ((have & need) != need)
            fail(pass, r,
                 use + ", which needs " + (image ? image_usage_names(need) : buffer_usage_names(need)) +
                     ", but it was imported with usage " +
                     (image ? image_usage_names(have) : buffer_usage_names(have)));
    }

    // A read (or a load of an attachment) of contents nothing produced.
    int64_t needed = needed_version(a);
    bool loads = a.access == Access::ColorOutputLoad || a.access == Access::DepthOutputLoad;
    if (needed >= 0 && (!info.writes || loads) && r.writers[size_t(needed)] == kNoWriter)
        fail(pass, r,
             std::string(loads ? "loads" : "reads") + " '" + r.name + "' (" + info.name +
                 "), but no pass writes it before and it is not imported");
}

// One pass may use a resource several ways only if they share a layout (sampling a colour
// output in the same pass would be a feedback loop).
void check_layouts(const CompiledGraph& graph, const CompiledPass& pass) {
    std::map<uint32_t, const AccessDecl*> first_use;
    for (const AccessDecl& a : pass.accesses) {
        const ResourceDecl& r = graph.resources[a.resource].decl;
        if (r.type != ResourceType::Image) continue;
        auto [it, inserted] = first_use.emplace(a.resource, &a);
        if (inserted) continue;
        VkImageLayout l0 = layout_for(it->second->access, r.image.format);
        VkImageLayout l1 = layout_for(a.access, r.image.format);
        if (l0 != l1)
            fail(pass, r,
                 "uses '" + r.name + "' as both " + access_info(it->second->access).name + " (" + layout_name(l0) +
                     ") and " + access_info(a.access).name + " (" + layout_name(l1) +
                     "); one pass can hold an image in one layout");
    }
}

void check_extents(const CompiledGraph& graph, const CompiledPass& pass) {
    const ResourceDecl* first = nullptr;
    for (const AccessDecl& a : pass.accesses) {
        if (!is_attachment(a.access)) continue;
        const ResourceDecl& r = graph.resources[a.resource].decl;
        if (!first) {
            first = &r;
        } else if (r.image.width != first->image.width || r.image.height != first->image.height) {
            fail(pass, r,
                 "has attachments of different sizes: '" + first->name + "' is " + std::to_string(first->image.width) +
                     "x" + std::to_string(first->image.height) + ", '" + r.name + "' is " +
                     std::to_string(r.image.width) + "x" + std::to_string(r.image.height));
        }
    }
}

void check_outputs(const CompiledGraph& graph) {
    for (auto [resource, version] : graph.outputs) {
        const ResourceDecl& r = graph.resources[resource].decl;
        if (version < r.latest()) {
            const std::string& later = graph.passes[size_t(r.writers[version + 1])].name;
            throw GraphError("output '" + r.name + "' version " + std::to_string(version) + " is stale: pass '" +
                                 later + "' wrote version " + std::to_string(version + 1) + " after it",
                             later, r.name);
        }
        if (r.writers[version] == kNoWriter) throw GraphError("output '" + r.name + "' is never written", {}, r.name);
    }
}

} // namespace

void validate(const CompiledGraph& graph) {
    for (const CompiledPass& pass : graph.passes) {
        for (const AccessDecl& a : pass.accesses)
            check_access(graph, pass, a);
        check_layouts(graph, pass);
        if (pass.kind == PassKind::Graphics) check_extents(graph, pass);
    }
    check_outputs(graph);
}

} // namespace kmr::graph::steps
