// SVD separable decomposition: error vs rank, exactness, negative lobes, rank choice.
#include "komorebi/base/error.hpp"
#include "komorebi/sun/separable.hpp"

#include <cmath>
#include <gtest/gtest.h>

namespace {

using kmr::sun::choose_rank;
using kmr::sun::decompose;
using kmr::sun::KernelImage;
using kmr::sun::Shape;

KernelImage box(int n) {
    KernelImage k;
    k.n = n;
    k.values.assign(static_cast<size_t>(n) * n, 1.0 / (n * n));
    return k;
}

TEST(Separable, BoxIsRankOne) {
    const auto s = decompose(box(9), 1);
    EXPECT_LT(s.max_abs_error, 1e-9);
    EXPECT_NEAR(s.sum, 1.0, 1e-6);
    EXPECT_NEAR(s.singular_values[1], 0.0, 1e-12);
    // Each 1D factor of a normalised box is constant 1/9.
    for (int i = 0; i < 9; ++i)
        EXPECT_NEAR(s.col_weights[i] * s.row_weights[i], 1.0 / 81, 1e-9);
}

TEST(Separable, DiskErrorFallsWithRank) {
    const int n = 31;
    const KernelImage k = Shape::disk().rasterize(n);
    double prev_f = INFINITY;
    double prev_rel = INFINITY;
    bool negative = false;
    for (int r = 1; r <= n; ++r) {
        const auto s = decompose(k, r);
        EXPECT_LE(s.frobenius_error, prev_f + 1e-9) << r;
        EXPECT_LE(s.relative_error, prev_rel + 1e-9) << r;
        EXPECT_EQ(s.col_weights.size(), static_cast<size_t>(r * n));
        // Eckart-Young: the error is the norm of the dropped singular values.
        double tail = 0.0;
        for (int j = r; j < n; ++j)
            tail += s.singular_values[j] * s.singular_values[j];
        EXPECT_NEAR(s.frobenius_error, std::sqrt(tail), 1e-7) << r;
        negative = negative || s.min_value < 0.0;
        prev_f = s.frobenius_error;
        prev_rel = s.relative_error;
    }
    // Rank n reproduces the kernel to float precision.
    const auto full = decompose(k, n);
    EXPECT_LT(full.max_abs_error, 1e-8);
    EXPECT_NEAR(full.sum, 1.0, 1e-6);
    EXPECT_GE(full.min_value, -1e-8);
    // Rank 1 of a non-negative kernel is non-negative (Perron-Frobenius); higher low
    // ranks ring below zero, and that is reported, not clamped.
    EXPECT_GE(decompose(k, 1).min_value, -1e-12);
    EXPECT_TRUE(negative);
    EXPECT_LT(decompose(k, 3).min_value, 0.0);
    EXPECT_LT(decompose(k, 1).relative_error, 0.5);
}

TEST(Separable, ChooseRank) {
    const KernelImage k = Shape::disk().rasterize(25);
    EXPECT_EQ(choose_rank(k, 10.0, 8), 1);
    EXPECT_EQ(choose_rank(k, 0.0, 8), 8);
    // A kernel mirror-symmetric top to bottom has at most ceil(n / 2) independent rows.
    const int exact = choose_rank(k, 1e-9, 100);
    EXPECT_LE(exact, 13);
    EXPECT_LT(decompose(k, exact).relative_error, 1e-6);
    for (double budget : {0.2, 0.05, 0.01}) {
        const int r = choose_rank(k, budget, 25);
        EXPECT_LE(decompose(k, r).relative_error, budget + 1e-7) << budget;
        if (r > 1) {
            EXPECT_GT(decompose(k, r - 1).relative_error, budget) << budget;
        }
    }
    EXPECT_EQ(choose_rank(box(5), 1e-6, 5), 1);
}

TEST(Separable, RejectsBadArguments) {
    const KernelImage k = Shape::disk().rasterize(8);
    EXPECT_THROW(decompose(k, 0), kmr::InputError);
    EXPECT_THROW(decompose(k, 9), kmr::InputError);
    EXPECT_THROW(choose_rank(k, -1.0, 4), kmr::InputError);
    EXPECT_THROW(choose_rank(k, NAN, 4), kmr::InputError);
    EXPECT_THROW(choose_rank(k, 0.1, 0), kmr::InputError);
}

} // namespace
