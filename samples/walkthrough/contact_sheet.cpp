#include "contact_sheet.hpp"

#include "komorebi/harness/image_io.hpp"

#include <algorithm>
#include <cmath>

namespace kmr::walkthrough {

ContactSheet::ContactSheet(uint32_t width, uint32_t height, uint32_t frame_count, uint32_t tiles, uint32_t columns,
                           uint32_t shrink)
    : width_(width), height_(height), frames_(frame_count), tiles_(std::max(1u, std::min(tiles, frame_count))),
      columns_(std::min(columns, tiles_)), rows_((tiles_ + columns_ - 1) / columns_),
      tile_w_(std::max(1u, width / shrink)), tile_h_(std::max(1u, height / shrink)),
      sheet_(size_t(columns_) * tile_w_ * rows_ * tile_h_ * 4, 40) {}

void ContactSheet::offer(uint32_t index, const std::vector<uint8_t>& rgba) {
    for (uint32_t k = 0; k < tiles_; ++k) {
        const uint32_t wanted = tiles_ == 1 ? 0 : uint32_t(std::lround(double(k) * (frames_ - 1) / double(tiles_ - 1)));
        if (wanted != index) continue;
        const uint32_t ox = (k % columns_) * tile_w_, oy = (k / columns_) * tile_h_;
        const uint32_t sx = width_ / tile_w_, sy = height_ / tile_h_;
        for (uint32_t y = 0; y < tile_h_; ++y)
            for (uint32_t x = 0; x < tile_w_; ++x)
                for (uint32_t c = 0; c < 4; ++c) {
                    uint32_t sum = 0;
                    for (uint32_t j = 0; j < sy; ++j)
                        for (uint32_t i = 0; i < sx; ++i)
                            sum += rgba[(size_t(y * sy + j) * width_ + x * sx + i) * 4 + c];
                    sheet_[(size_t(oy + y) * sheet_width() + ox + x) * 4 + c] = uint8_t(sum / (sx * sy));
                }
    }
}

void ContactSheet::write(const std::string& path) const {
    write_png(path, sheet_width(), sheet_height(), sheet_.data());
}

} // namespace kmr::walkthrough
