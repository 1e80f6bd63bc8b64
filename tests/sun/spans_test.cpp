// Row spans and iso layers for the summed-area-table method.
#include "komorebi/base/error.hpp"
#include "komorebi/sun/spans.hpp"

#include <cmath>
#include <gtest/gtest.h>
#include <random>

namespace {

using kmr::sun::build_span_table;
using kmr::sun::iso_layers;
using kmr::sun::row_spans;
using kmr::sun::Shape;
using kmr::sun::ShapeDesc;
using kmr::sun::ShapeKind;

TEST(RowSpans, ReproduceAnyMask) {
    std::mt19937 rng(7);
    const int n = 15;
    std::vector<uint8_t> mask(n * n);
    for (auto& m : mask)
        m = rng() % 3 == 0;
    const auto rs = row_spans(mask, n);
    EXPECT_EQ(rs.radius, 7);
    std::vector<uint8_t> back(n * n, 0);
    int total = 0;
    for (size_t i = 0; i < rs.count(); ++i) {
        const int dy = rs.spans[3 * i], x0 = rs.spans[3 * i + 1], x1 = rs.spans[3 * i + 2];
        ASSERT_LE(x0, x1);
        for (int x = x0; x <= x1; ++x) {
            EXPECT_EQ(back[(dy + 7) * n + x + 7], 0); // spans do not overlap
            back[(dy + 7) * n + x + 7] = 1;
        }
        total += x1 - x0 + 1;
    }
    EXPECT_EQ(back, mask);
    EXPECT_EQ(total, rs.texel_count);
}

TEST(RowSpans, DiskIsOneSymmetricSpanPerRow) {
    // A disk of radius 1 texel covers its 4 neighbours by 0.457 each: one texel remains.
    EXPECT_EQ(row_spans(Shape::disk().rasterize_texels(1)).texel_count, 1);
    for (int r : {3, 8, 20}) {
        const auto rs = row_spans(Shape::disk().rasterize_texels(r));
        EXPECT_EQ(rs.radius, r);
        // Every row but the outermost (cells barely touched) holds one span.
        EXPECT_GE(rs.count(), static_cast<size_t>(2 * r - 1));
        EXPECT_LE(rs.count(), static_cast<size_t>(2 * r + 1));
        for (size_t i = 0; i < rs.count(); ++i) {
            const int dy = rs.spans[3 * i];
            EXPECT_EQ(rs.spans[3 * (rs.count() - 1 - i)], -dy); // top-bottom symmetric
            EXPECT_EQ(rs.spans[3 * i + 1], -rs.spans[3 * i + 2]);
            // Texels at least half covered: the span end lies within a texel of the circle.
            EXPECT_NEAR(rs.spans[3 * i + 2], std::sqrt(std::max(0.0, r * r - dy * dy * 1.0)), 1.0);
        }
        // Gauss circle problem: texel count ~ pi r^2 within ~ the perimeter's share.
        EXPECT_NEAR(rs.texel_count, M_PI * r * r, r + 1.0) << r;
    }
}

TEST(RowSpans, CrescentRowsSplitInTwo) {
    ShapeDesc d;
    d.kind = ShapeKind::Eclipse;
    d.moon_dy_deg = 0.12; // horns point left and right
    const auto rs = row_spans(Shape::create(d).rasterize_texels(12));
    int two = 0;
    for (int dy = -12; dy <= 12; ++dy) {
        int spans_in_row = 0;
        for (size_t i = 0; i < rs.count(); ++i)
            spans_in_row += rs.spans[3 * i] == dy;
        two += spans_in_row == 2;
    }
    EXPECT_GT(two, 0); // rows through the moon: lit on both sides of it
}

TEST(IsoLayers, LimbDarkenedErrorFallsWithLevels) {
    ShapeDesc d;
    d.kind = ShapeKind::LimbDarkened;
    d.limb_u = 0.8;
    const auto k = Shape::create(d).rasterize_texels(16);
    double prev = INFINITY;
    for (int levels : {1, 2, 4, 8, 16}) {
        const auto layers = iso_layers(k, levels);
        EXPECT_LE(layers.frobenius_error, prev) << levels;
        prev = layers.frobenius_error;
        // Energy: the layers deliver exactly the kernel's total.
        double energy = 0.0;
        const size_t cells = k.values.size();
        for (int l = 0; l < layers.levels; ++l) {
            int area = 0;
            for (size_t i = 0; i < cells; ++i)
                area += layers.masks[l * cells + i];
            energy += static_cast<double>(layers.weights[l]) * area;
        }
        EXPECT_NEAR(energy, 1.0, 1e-6);
    }
    EXPECT_LT(iso_layers(k, 16).max_abs_error, 0.1 * *std::max_element(k.values.begin(), k.values.end()));
}

TEST(SpanTable, EveryRadiusSumsToOne) {
    for (const bool limb : {false, true}) {
        ShapeDesc d;
        d.kind = limb ? ShapeKind::LimbDarkened : ShapeKind::Disk;
        d.limb_u = limb ? 0.6 : 0.0;
        const auto t = build_span_table(Shape::create(d), 40, 4); // rows up to 8, strips above
        EXPECT_EQ(t.levels, 4); // binary shapes use one layer only from kGradedEdgeBelowRadius up
        ASSERT_EQ(t.offsets.size(), 42u);
        EXPECT_EQ(t.spans.size(), 4 * t.count());
        for (int r = 0; r <= 40; ++r) {
            ASSERT_LE(t.offsets[r], t.offsets[r + 1]);
            double open_sky = 0.0;
            for (int i = t.offsets[r]; i < t.offsets[r + 1]; ++i) {
                EXPECT_LE(std::abs(t.spans[4 * i]), r);
                EXPECT_LE(t.spans[4 * i], t.spans[4 * i + 3]);
                open_sky += static_cast<double>(t.weights[i]) * (t.spans[4 * i + 2] - t.spans[4 * i + 1] + 1) *
                            (t.spans[4 * i + 3] - t.spans[4 * i] + 1);
            }
            EXPECT_NEAR(open_sky, 1.0, 1e-6) << r;
        }
    }
    // Radius 0: the hard shadow, one texel of weight 1.
    const auto t = build_span_table(Shape::disk(), 0);
    ASSERT_EQ(t.count(), 1u);
    EXPECT_EQ(t.spans, (std::vector<int32_t>{0, 0, 0, 0}));
    EXPECT_FLOAT_EQ(t.weights[0], 1.0f);
}

// Above kRowSpansUpToRadius a kernel is kStripCount strips whatever its radius (the sat
// kernel's cost stops growing), and the strips keep the disk's energy, centre and spread.
TEST(SpanTable, LargeKernelsAreAFixedNumberOfStripsWithTheDisksMoments) {
    const int max_r = 127;
    const auto t = build_span_table(Shape::disk(), max_r);
    for (int r = 0; r <= max_r; ++r) {
        const int count = t.offsets[r + 1] - t.offsets[r];
        if (r <= kmr::sun::kRowSpansUpToRadius) {
            EXPECT_EQ(static_cast<int>(kmr::sun::strip_edges(r).size()), 2 * r + 2);
            continue;
        }
        EXPECT_LE(count, kmr::sun::kStripCount) << r;
        // The boxes' weighted moments against the rasterized disk's (texel centres inside r).
        double m0 = 0, mx = 0, my = 0, mxx = 0, myy = 0;
        for (int i = t.offsets[r]; i < t.offsets[r + 1]; ++i)
            for (int y = t.spans[4 * i]; y <= t.spans[4 * i + 3]; ++y)
                for (int x = t.spans[4 * i + 1]; x <= t.spans[4 * i + 2]; ++x) {
                    const double w = t.weights[i];
                    m0 += w, mx += w * x, my += w * y, mxx += w * x * x, myy += w * y * y;
                }
        double d0 = 0, dxx = 0;
        for (int y = -r; y <= r; ++y)
            for (int x = -r; x <= r; ++x)
                if (x * x + y * y <= r * r) d0 += 1, dxx += x * x;
        EXPECT_NEAR(m0, 1.0, 1e-5) << r;
        EXPECT_NEAR(mx, 0.0, 0.02 * r) << r;
        EXPECT_NEAR(my, 0.0, 0.02 * r) << r;
        EXPECT_NEAR(mxx, dxx / d0, 0.04 * dxx / d0) << r; // second moments within 4 % (odd box widths)
        EXPECT_NEAR(myy, dxx / d0, 0.04 * dxx / d0) << r;
    }
}

TEST(SpanTable, FullEclipseIsEmpty) {
    ShapeDesc d;
    d.kind = ShapeKind::Eclipse;
    d.moon_radius_deg = 0.3;
    const auto t = build_span_table(Shape::create(d), 4);
    EXPECT_EQ(t.count(), 0u);
}

TEST(SpanTable, RejectsBadArguments) {
    EXPECT_THROW(build_span_table(Shape::disk(), -1), kmr::InputError);
    EXPECT_THROW(build_span_table(Shape::disk(), 4, 0), kmr::InputError);
    EXPECT_THROW(row_spans(Shape::disk().rasterize(8)), kmr::InputError); // even n
    EXPECT_THROW(row_spans(Shape::disk().rasterize(9), 0.0), kmr::InputError);
    EXPECT_THROW(row_spans(std::vector<uint8_t>(5), 3), kmr::InputError);
}

} // namespace
