// to_text and to_dot: the compiled graph as a readable report and as a Graphviz digraph.

#include "komorebi/graph/dump.hpp"

#include "steps.hpp"

#include <set>
#include <sstream>

namespace kmr::graph {

namespace {

const std::string& name_of(const CompiledGraph& graph, uint32_t resource) {
    return graph.resources.at(resource).decl.name;
}

std::string side(VkPipelineStageFlags2 stages, VkAccessFlags2 access) {
    return stage_names(stages) + ":" + access_names(access);
}

std::string describe(const CompiledResource& r) {
    std::ostringstream out;
    const ResourceDecl& d = r.decl;
    if (d.type == ResourceType::Image)
        out << "image " << d.image.width << "x" << d.image.height << " " << format_name(d.image.format) << " mips "
            << d.image.mip_levels << " usage " << image_usage_names(d.image.usage);
    else
        out << "buffer " << d.buffer.size << " bytes usage " << buffer_usage_names(d.buffer.usage);
    return out.str();
}

std::string quote(const std::string& text) {
    std::string out = "\"";
    for (char c : text) {
        if (c == '\n') {
            out += "\\n"; // a line break inside a Graphviz label
            continue;
        }
        if (c == '"' || c == '\\') out += '\\';
        out += c;
    }
    return out + "\"";
}

} // namespace

std::string to_string(const CompiledGraph& graph, const ImageBarrier& b) {
    std::string out = "'" + name_of(graph, b.resource) + "' " + side(b.src_stages, b.src_access) + " " +
                      layout_name(b.old_layout) + " -> " + side(b.dst_stages, b.dst_access) + " " +
                      layout_name(b.new_layout);
    if (b.range.base_mip != 0 || b.range.mip_count != 1)
        out += " mips " + std::to_string(b.range.base_mip) + ".." +
               std::to_string(b.range.base_mip + b.range.mip_count - 1);
    return out;
}

std::string to_string(const CompiledGraph& graph, const BufferBarrier& b) {
    return "'" + name_of(graph, b.resource) + "' " + side(b.src_stages, b.src_access) + " -> " +
           side(b.dst_stages, b.dst_access);
}

std::string to_string(const GlobalBarrier& b) {
    return "memory " + side(b.src_stages, b.src_access) + " -> " + side(b.dst_stages, b.dst_access);
}

std::string to_string(const CompiledGraph& graph, const Barriers& barriers) {
    std::string out;
    for (const GlobalBarrier& b : barriers.global)
        out += to_string(b) + "\n";
    for (const ImageBarrier& b : barriers.images)
        out += "image " + to_string(graph, b) + "\n";
    for (const BufferBarrier& b : barriers.buffers)
        out += "buffer " + to_string(graph, b) + "\n";
    return out;
}

std::string to_text(const CompiledGraph& graph) {
    std::ostringstream out;
    out << "graph: " << graph.passes.size() << " passes (" << graph.order.size() << " run, "
        << graph.passes.size() - graph.order.size() << " culled), " << graph.resources.size() << " resources"
        << (graph.serialized ? ", SERIALIZED (debug)" : "") << "\n";
    auto barrier_lines = [&](const Barriers& barriers) {
        std::istringstream lines(to_string(graph, barriers));
        for (std::string line; std::getline(lines, line);)
            out << "    barrier " << line << "\n";
    };
    out << "order:\n";
    for (size_t pos = 0; pos < graph.order.size(); ++pos) {
        const CompiledPass& pass = graph.pass_at(pos);
        out << "  [" << pos << "] " << pass.name << " (" << pass_kind_name(pass.kind)
            << (pass.side_effect ? ", side effect" : "") << ")\n";
        barrier_lines(pass.barriers);
        for (const AccessDecl& a : pass.accesses)
            out << "    " << access_info(a.access).name << " '" << name_of(graph, a.resource) << "' v" << a.version
                << "\n";
    }
    out << "final:\n";
    barrier_lines(graph.final_barriers);
    out << "culled:\n";
    for (uint32_t p : graph.culled())
        out << "  " << graph.passes[p].name << ": " << graph.passes[p].cull_reason << "\n";
    for (const std::string& dropped : graph.dropped_outputs)
        out << "dropped output " << dropped << "\n";
    out << "resources:\n";
    for (const CompiledResource& r : graph.resources) {
        out << "  '" << r.decl.name << "' " << describe(r) << (r.decl.imported ? ", imported" : ", transient")
            << (r.output ? ", output" : "");
        if (!r.used())
            out << ", unused";
        else
            out << ", passes [" << r.first << ", " << r.last << "]";
        if (r.block >= 0) out << ", block " << r.block << " (" << r.requirements.size << " bytes)";
        out << "\n";
    }
    out << "memory: " << graph.blocks.size() << " blocks, " << graph.memory.aliased_bytes << " bytes aliased, "
        << graph.memory.unaliased_bytes << " without (saved " << graph.memory.saved_bytes() << "), "
        << graph.memory.peak_live_bytes << " live at the busiest pass\n";
    for (size_t b = 0; b < graph.blocks.size(); ++b) {
        out << "  block " << b << ": " << graph.blocks[b].size << " bytes:";
        for (uint32_t r : graph.blocks[b].resources)
            out << " '" << name_of(graph, r) << "'";
        out << "\n";
    }
    return out.str();
}

std::string to_dot(const CompiledGraph& graph) {
    std::ostringstream out;
    out << "digraph \"frame graph\" {\n"
        << "  rankdir=LR;\n"
        << "  node [fontname=\"Helvetica\", fontsize=10];\n"
        << "  edge [fontname=\"Helvetica\", fontsize=9];\n";
    std::vector<int> position(graph.passes.size(), -1);
    for (size_t pos = 0; pos < graph.order.size(); ++pos)
        position[graph.order[pos]] = int(pos);

    for (uint32_t p = 0; p < graph.passes.size(); ++p) {
        const CompiledPass& pass = graph.passes[p];
        std::string label = pass.name + "\n" + pass_kind_name(pass.kind);
        out << "  p" << p << " [shape=box, style=";
        if (pass.culled)
            out << "\"filled,dashed\", fillcolor=\"#dddddd\", fontcolor=\"#888888\", label="
                << quote(label + "\nculled");
        else
            out << "filled, fillcolor=\"#ffe7a8\", label="
                << quote(std::string("#").append(std::to_string(position[p])) + " " + label);
        out << "];\n";
    }

    std::set<std::pair<uint32_t, uint32_t>> versions;
    for (const CompiledPass& pass : graph.passes)
        for (const AccessDecl& a : pass.accesses) {
            versions.emplace(a.resource, a.version);
            int64_t needed = steps::needed_version(a);
            if (access_info(a.access).writes && needed >= 0 &&
                graph.resources[a.resource].decl.writers[size_t(needed)] != kNoWriter)
                versions.emplace(a.resource, uint32_t(needed));
        }
    std::set<std::pair<uint32_t, uint32_t>> outputs(graph.outputs.begin(), graph.outputs.end());
    for (auto [r, v] : versions) {
        const CompiledResource& res = graph.resources[r];
        out << "  r" << r << "_v" << v << " [shape=ellipse, label=" << quote(res.decl.name + " v" + std::to_string(v))
            << ", style=filled, fillcolor=" << (res.decl.imported ? "\"#c8e6ff\"" : "\"#e8f5e9\"")
            << (outputs.count({r, v}) ? ", peripheries=2" : "") << "];\n";
    }

    for (uint32_t p = 0; p < graph.passes.size(); ++p) {
        const char* grey = graph.passes[p].culled ? ", color=\"#aaaaaa\", fontcolor=\"#aaaaaa\"" : "";
        for (const AccessDecl& a : graph.passes[p].accesses) {
            const AccessInfo& info = access_info(a.access);
            std::string node = std::string("r").append(std::to_string(a.resource)) + "_v" + std::to_string(a.version);
            if (!info.writes) {
                out << "  " << node << " -> p" << p << " [label=" << quote(info.name) << grey << "];\n";
                continue;
            }
            out << "  p" << p << " -> " << node << " [label=" << quote(info.name) << grey << "];\n";
            int64_t needed = steps::needed_version(a);
            if (needed >= 0 && versions.count({a.resource, uint32_t(needed)}))
                out << "  r" << a.resource << "_v" << needed << " -> p" << p << " [label=\"keeps\", style=dashed"
                    << grey << "];\n";
        }
    }
    out << "}\n";
    return out.str();
}

} // namespace kmr::graph
