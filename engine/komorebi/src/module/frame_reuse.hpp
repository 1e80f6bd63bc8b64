#pragma once
// The "nothing changed" skip rule: a frame whose settings equal the last computed frame's
// (still wind, same sun, receivers and options) and whose casters were not replaced gives
// the same visibility bit for bit, so kmr::Module hands out the kept image and records no
// pass at all.

#include "komorebi/settings.hpp"

#include <cstdint>
#include <optional>

namespace kmr {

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
