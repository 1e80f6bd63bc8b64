#include "plan/slabs.hpp"

#include "komorebi/base/error.hpp"

#include <algorithm>
#include <cmath>
#include <string>

namespace kmr {

SlabPlan plan_slabs(const scene::Bounds& casters, int count) {
    if (count < 1 || count > kMaxSlabs)
        throw InputError("layers: must be in [1, " + std::to_string(kMaxSlabs) + "], got " + std::to_string(count));
    SlabPlan plan;
    plan.count = count;
    const float lo = std::max(float(casters.min.y), 0.0f), hi = float(casters.max.y);
    plan.lowest = lo;
    plan.per_metre = hi > lo ? float(count) / (hi - lo) : 0.0f;
    return plan;
}

int joint_samples_per_axis(const JointOptions& o) {
    if (o.samples_per_axis != 0) {
        if (o.samples_per_axis < 2 || o.samples_per_axis > 64)
            throw InputError("joint samples per axis: must be 0 (from the error budget) or in [2, 64], got " +
                             std::to_string(o.samples_per_axis));
        return o.samples_per_axis;
    }
    if (!(o.error_budget > 0.0))
        throw InputError("joint error budget: must be > 0, got " + std::to_string(o.error_budget));
    // A shifted n x n grid over a disk cut by one straight edge: ~n cells are cut, each
    // errs by up to its own area, at random: RMS ~ sqrt(n / 6) / (pi n^2 / 4) ~ 0.5 n^-1.5.
    const double n = std::ceil(std::pow(0.5 / o.error_budget, 2.0 / 3.0));
    return int(std::clamp(n, 4.0, 32.0));
}

} // namespace kmr
