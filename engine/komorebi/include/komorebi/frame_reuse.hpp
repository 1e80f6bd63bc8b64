#pragma once
// The "nothing changed" skip rule: a frame whose settings equal the last computed frame's
// (still wind, same sun, receivers and options) and whose casters were not replaced gives
// the same visibility bit for bit, so kmr::Module hands out the kept image and records no
// pass at all.

#include "komorebi/dappled_light.hpp"

#include <cstdint>
#include <optional>

namespace kmr {

/// True when `a` and `b` give bit-identical visibility for the same casters: every field
/// equal, except that two still winds (strength 0) are equal whatever their time and
/// direction. Compares DappledSettings field by field: a new field must be added here.
bool same_visibility_inputs(const DappledSettings& a, const DappledSettings& b);

/// Remembers what the kept visibility was computed from.
class FrameReuse {
  public:
    /// True when `settings` may reuse the kept visibility (and the rules are on).
    bool reusable(const DappledSettings& settings) const {
        return kept_ && settings.skip_unneeded && same_visibility_inputs(*kept_, settings);
    }
    /// The visibility now kept was computed from `settings`.
    void kept(const DappledSettings& settings) { kept_ = settings; }
    /// Nothing is kept (casters replaced, a frame without a visibility image).
    void forget() { kept_.reset(); }

  private:
    std::optional<DappledSettings> kept_;
};

} // namespace kmr
