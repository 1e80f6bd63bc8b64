#pragma once
// Uploads made while frames run, recorded into a frame's own command buffer: nothing is
// submitted and nothing waits (a host records the module's passes into its own command
// buffers, perhaps on another thread than the one that owns the queue). What a frame needs
// for the first time (a kernel method's tables, span tables grown for wider kernels) is staged
// when the frame is built and copied by its first pass.

#include "komorebi/vk/transfer.hpp"

#include <cstdint>
#include <deque>
#include <memory>
#include <vector>

namespace kmr::vk {

class DeferredUploads {
  public:
    /// Staging buffers and retired objects are freed `frames_in_flight` record() calls with
    /// something to copy after the one that copied them (such calls come at most once a
    /// frame, so at least that many frames later).
    DeferredUploads(const Context& ctx, uint32_t frames_in_flight);

    /// Stages `bytes` of `data` for `dst` at `offset`, visible to every command after the copy.
    void buffer(const Buffer& dst, const void* data, VkDeviceSize bytes, VkDeviceSize offset = 0);
    /// Stages every mip of `dst` (levels[m]: mip m, tightly packed), left in `after`.
    void image_levels(const Image& dst, const std::vector<const void*>& levels, ImageState after);
    /// Keeps `old` (a buffer replaced by a larger one) alive until the frames that may still
    /// read it have finished.
    void retire(std::shared_ptr<const void> old);

    /// True when copies wait for record().
    bool pending() const { return !staged_.empty(); }
    /// Records every staged copy into `cmd` (recording, outside any rendering).
    void record(VkCommandBuffer cmd);

  private:
    /// What one record() call copied or retired, freed kept_ calls later.
    struct Batch {
        std::vector<Buffer> staging;
        std::vector<std::shared_ptr<const void>> retired;
    };
    const Context& ctx_;
    uint32_t kept_;
    std::vector<StagedCopy> staged_;
    std::vector<std::shared_ptr<const void>> retired_;
    std::deque<Batch> in_flight_;
};

} // namespace kmr::vk
