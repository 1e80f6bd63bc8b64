#pragma once
// The whole frame as an application renders it: the sample garden through the headless
// renderer (sun pass, kernel passes, lighting at view size), timed per pass.

#include "komorebi/vk/context.hpp"
#include "report.hpp"
#include "sweep.hpp"

namespace kmr::bench {

/// Renders plan.warmup frames, then plan.frames timed ones.
FrameResult run_whole_frame(const vk::Context& ctx, const FrameSetting& setting, const FrameCounts& plan);

} // namespace kmr::bench
