#pragma once
// The steps of RenderGraph::compile(), in the order it runs them (Granite's bake()). Each
// reads and fills part of the CompiledGraph; internal to the library.

#include "komorebi/graph/graph.hpp"

namespace kmr::graph::steps {

/// Copies the declarations into a CompiledGraph and derives transient usage flags from
/// every declared access (culled or not, so usage stays stable from frame to frame).
CompiledGraph collect(const RenderGraph& graph);
/// Throws GraphError for uses a resource or pass cannot have (validate.cpp).
void validate(const CompiledGraph& graph);
/// Culls disabled passes and their dependants, then everything no output or side effect
/// reaches.
void cull(CompiledGraph& graph);
/// Topological order of the passes that run, stable w.r.t. declaration order; throws on
/// cycles.
void order(CompiledGraph& graph);
/// First and last order position of every resource.
void lifetimes(CompiledGraph& graph);
/// Memory requirements and aliasing blocks for transients (aliasing.cpp).
void allocate(CompiledGraph& graph, const CompileOptions& options);
/// The barriers before every pass and the final ones (barriers.cpp).
void barriers(CompiledGraph& graph, const CompileOptions& options);

/// The version whose contents `access` needs, or -1 when it needs none (a clear).
int64_t needed_version(const AccessDecl& access);

} // namespace kmr::graph::steps
