#pragma once
// A contact sheet of a frame sequence: up to `tiles` frames, evenly spaced over the run,
// shrunk by box filtering and laid out in rows, written as one PNG.

#include <cstdint>
#include <string>
#include <vector>

namespace kmr::walkthrough {

class ContactSheet {
  public:
    /// For `frame_count` frames of width x height; each tile is width / `shrink` wide.
    ContactSheet(uint32_t width, uint32_t height, uint32_t frame_count, uint32_t tiles = 16, uint32_t columns = 4,
                 uint32_t shrink = 4);

    /// Takes frame `index` (RGBA8) if it is one of the sheet's frames.
    void offer(uint32_t index, const std::vector<uint8_t>& rgba);
    /// Writes the sheet; throws kmr::InputError when the file cannot be written.
    void write(const std::string& path) const;

    uint32_t sheet_width() const { return columns_ * tile_w_; }
    uint32_t sheet_height() const { return rows_ * tile_h_; }

  private:
    uint32_t width_, height_, frames_, tiles_, columns_, rows_, tile_w_, tile_h_;
    std::vector<uint8_t> sheet_;
};

} // namespace kmr::walkthrough
