// RenderGraph::compile() as a chain of named steps, and the steps that need no Vulkan
// knowledge: collect, cull, order, lifetimes.

#include "komorebi/graph/error.hpp"
#include "steps.hpp"

#include <algorithm>
#include <queue>
#include <set>

namespace kmr::graph {

CompiledGraph RenderGraph::compile(const CompileOptions& options) const {
    CompiledGraph graph = steps::collect(*this);
    steps::validate(graph);
    steps::cull(graph);
    steps::order(graph);
    steps::lifetimes(graph);
    steps::allocate(graph, options);
    steps::barriers(graph, options);
    return graph;
}

std::vector<uint32_t> CompiledGraph::culled() const {
    std::vector<uint32_t> out;
    for (uint32_t i = 0; i < passes.size(); ++i)
        if (passes[i].culled) out.push_back(i);
    return out;
}

uint32_t CompiledGraph::find_pass(const std::string& name) const {
    for (uint32_t i = 0; i < passes.size(); ++i)
        if (passes[i].name == name) return i;
    throw GraphError("no pass named '" + name + "'", name);
}

uint32_t CompiledGraph::find_resource(const std::string& name) const {
    for (uint32_t i = 0; i < resources.size(); ++i)
        if (resources[i].decl.name == name) return i;
    throw GraphError("no resource named '" + name + "'", {}, name);
}

namespace steps {

int64_t needed_version(const AccessDecl& access) {
    const AccessInfo& info = access_info(access.access);
    if (!info.writes) return access.version;
    return info.keeps_contents ? int64_t(access.version) - 1 : -1;
}

CompiledGraph collect(const RenderGraph& graph) {
    CompiledGraph out;
    for (const PassDecl& decl : graph.passes()) {
        CompiledPass pass;
        pass.name = decl.name;
        pass.kind = decl.kind;
        pass.accesses = decl.accesses;
        pass.side_effect = decl.side_effect;
        pass.enabled = decl.enabled;
        pass.after = decl.after;
        pass.execute = decl.execute;
        out.passes.push_back(std::move(pass));
    }
    for (const ResourceDecl& decl : graph.resources())
        out.resources.push_back({decl});
    for (const PassDecl& pass : graph.passes()) {
        for (const AccessDecl& a : pass.accesses) {
            ResourceDecl& r = out.resources[a.resource].decl;
            if (r.imported) continue; // imported usage is a fact, checked by validate
            const AccessInfo& info = access_info(a.access);
            if (r.type == ResourceType::Image)
                r.image.usage |= info.image_usage;
            else
                r.buffer.usage |= info.buffer_usage;
        }
    }
    out.outputs = graph.outputs();
    for (auto [resource, version] : out.outputs)
        out.resources[resource].output = true;
    return out;
}

void cull(CompiledGraph& graph) {
    // A pass that cannot run (disabled, or needing what a disabled pass writes) is dead.
    // Dependencies only point to earlier passes, so one pass in declaration order suffices.
    std::vector<bool> dead(graph.passes.size(), false);
    for (uint32_t p = 0; p < graph.passes.size(); ++p) {
        CompiledPass& pass = graph.passes[p];
        if (!pass.enabled) {
            pass.cull_reason = "disabled (enable_if(false))";
        } else {
            for (const AccessDecl& a : pass.accesses) {
                int64_t v = needed_version(a);
                if (v < 0) continue;
                int32_t writer = graph.resources[a.resource].decl.writers[size_t(v)];
                if (writer >= 0 && dead[size_t(writer)]) {
                    pass.cull_reason = "needs '" + graph.resources[a.resource].decl.name + "' v" + std::to_string(v) +
                                       " from culled pass '" + graph.passes[size_t(writer)].name + "'";
                    break;
                }
            }
        }
        dead[p] = !pass.cull_reason.empty();
    }

    // Everything else runs if an output or a side effect needs it.
    std::vector<bool> live(graph.passes.size(), false);
    std::vector<uint32_t> stack;
    auto need = [&](int32_t writer) {
        if (writer >= 0 && !live[size_t(writer)] && !dead[size_t(writer)]) {
            live[size_t(writer)] = true;
            stack.push_back(uint32_t(writer));
        }
    };
    for (auto [resource, version] : graph.outputs) {
        const ResourceDecl& r = graph.resources[resource].decl;
        int32_t writer = r.writers[version];
        if (writer >= 0 && dead[size_t(writer)])
            graph.dropped_outputs.push_back("'" + r.name + "' v" + std::to_string(version) + " (its writer '" +
                                            graph.passes[size_t(writer)].name +
                                            "' is culled: " + graph.passes[size_t(writer)].cull_reason + ")");
        need(writer);
    }
    for (uint32_t p = 0; p < graph.passes.size(); ++p)
        if (graph.passes[p].side_effect) need(int32_t(p));
    while (!stack.empty()) {
        uint32_t p = stack.back();
        stack.pop_back();
        for (const AccessDecl& a : graph.passes[p].accesses) {
            int64_t v = needed_version(a);
            if (v >= 0) need(graph.resources[a.resource].decl.writers[size_t(v)]);
        }
    }
    for (uint32_t p = 0; p < graph.passes.size(); ++p) {
        CompiledPass& pass = graph.passes[p];
        pass.culled = !live[p];
        if (pass.culled && pass.cull_reason.empty())
            pass.cull_reason = "unused: no output or side effect depends on it";
    }
}

namespace {

// Finds one cycle among `nodes` (each with an in-edge from another node of the set) and
// names it "a -> b -> a".
std::string describe_cycle(const CompiledGraph& graph, const std::vector<std::set<uint32_t>>& preds,
                           const std::vector<bool>& remaining) {
    uint32_t start = 0;
    while (!remaining[start])
        ++start;
    // Walk predecessors until a node repeats; every remaining node has a remaining pred.
    std::vector<uint32_t> path;
    std::vector<int> seen(graph.passes.size(), -1);
    uint32_t node = start;
    while (seen[node] < 0) {
        seen[node] = int(path.size());
        path.push_back(node);
        for (uint32_t pred : preds[node])
            if (remaining[pred]) {
                node = pred;
                break;
            }
    }
    std::vector<uint32_t> cycle(path.begin() + seen[node], path.end());
    std::reverse(cycle.begin(), cycle.end()); // predecessors walked backwards
    // Start at the pass declared first, so the message does not depend on the walk.
    std::rotate(cycle.begin(), std::min_element(cycle.begin(), cycle.end()), cycle.end());
    std::string text = "Cycle detected: ";
    for (uint32_t p : cycle)
        text += graph.passes[p].name + " -> ";
    return text + graph.passes[cycle.front()].name;
}

} // namespace

void order(CompiledGraph& graph) {
    const size_t n = graph.passes.size();
    std::vector<std::set<uint32_t>> preds(n);
    auto edge = [&](uint32_t from, uint32_t to) {
        if (from != to && !graph.passes[from].culled && !graph.passes[to].culled) preds[to].insert(from);
    };
    // Per resource, its uses form phases: writer of v, readers of v, writer of v + 1, ...
    // Each phase waits for the one before it (RAW, WAR, WAW).
    for (uint32_t r = 0; r < graph.resources.size(); ++r) {
        const ResourceDecl& decl = graph.resources[r].decl;
        std::vector<std::vector<uint32_t>> readers(decl.writers.size());
        for (uint32_t p = 0; p < n; ++p)
            for (const AccessDecl& a : graph.passes[p].accesses)
                if (a.resource == r && !access_info(a.access).writes) readers[a.version].push_back(p);
        std::vector<uint32_t> previous;
        for (uint32_t v = 0; v < decl.writers.size(); ++v) {
            std::vector<uint32_t> writer;
            if (decl.writers[v] >= 0 && !graph.passes[size_t(decl.writers[v])].culled)
                writer.push_back(uint32_t(decl.writers[v]));
            for (const std::vector<uint32_t>* phase : {&writer, &readers[v]}) {
                std::vector<uint32_t> current;
                for (uint32_t p : *phase)
                    if (!graph.passes[p].culled) current.push_back(p);
                if (current.empty()) continue;
                for (uint32_t from : previous)
                    for (uint32_t to : current)
                        edge(from, to);
                previous = std::move(current);
            }
        }
    }
    // Explicit dependencies (add_dependency) order passes that share no resource.
    for (uint32_t p = 0; p < n; ++p)
        for (uint32_t before : graph.passes[p].after)
            edge(before, p);

    // Kahn's algorithm, always taking the ready pass declared first.
    std::vector<size_t> indegree(n, 0);
    std::vector<std::vector<uint32_t>> succs(n);
    std::priority_queue<uint32_t, std::vector<uint32_t>, std::greater<>> ready;
    std::vector<bool> remaining(n, false);
    for (uint32_t p = 0; p < n; ++p) {
        if (graph.passes[p].culled) continue;
        remaining[p] = true;
        indegree[p] = preds[p].size();
        for (uint32_t pred : preds[p])
            succs[pred].push_back(p);
        if (indegree[p] == 0) ready.push(p);
    }
    graph.order.clear();
    while (!ready.empty()) {
        uint32_t p = ready.top();
        ready.pop();
        remaining[p] = false;
        graph.order.push_back(p);
        for (uint32_t s : succs[p])
            if (--indegree[s] == 0) ready.push(s);
    }
    if (std::find(remaining.begin(), remaining.end(), true) != remaining.end()) {
        std::string message = describe_cycle(graph, preds, remaining);
        uint32_t first = uint32_t(std::find(remaining.begin(), remaining.end(), true) - remaining.begin());
        throw GraphError(message, graph.passes[first].name);
    }
}

void lifetimes(CompiledGraph& graph) {
    for (size_t pos = 0; pos < graph.order.size(); ++pos) {
        for (const AccessDecl& a : graph.passes[graph.order[pos]].accesses) {
            CompiledResource& r = graph.resources[a.resource];
            if (r.first < 0) r.first = int32_t(pos);
            r.last = int32_t(pos);
        }
    }
    // Outputs are read after the frame: nothing may alias them once written.
    for (CompiledResource& r : graph.resources)
        if (r.output && r.used()) r.last = int32_t(graph.order.size());
}

} // namespace steps
} // namespace kmr::graph
