#pragma once
// Separable approximation of a sun kernel: K ~ sum_k row_k[y] * col_k[x] (SVD), for the
// two-pass 1D convolution method.

#include "komorebi/sun/shape.hpp"

#include <vector>

namespace kmr::sun {

/// Rank-k separable kernel for an n x n KernelImage. Term j weighs texel (row y, col x) by
/// row_weights[j*n + y] * col_weights[j*n + x]; sqrt(sigma_j) is folded into both vectors
/// and each column vector sums to >= 0. Errors are measured against the rasterized kernel
/// using the float vectors as uploaded; the reconstruction is not clamped, so low ranks
/// ring and may go negative (min_value reports how far).
struct SeparableKernel {
    int n = 0;
    int rank = 0;
    std::vector<float> col_weights;      ///< rank * n: horizontal (+R) factor of each term
    std::vector<float> row_weights;      ///< rank * n: vertical factor, row 0 = top (+U)
    std::vector<double> singular_values; ///< all n singular values, descending
    double frobenius_error = 0.0;        ///< ||K - K_k||_F
    double relative_error = 0.0;         ///< ||K - K_k||_F / ||K||_F (0 when K = 0)
    double max_abs_error = 0.0;          ///< max |K - K_k|
    double min_value = 0.0;              ///< most negative entry of K_k (0 if none is < 0)
    double sum = 0.0;                    ///< sum of K_k: energy the passes deliver

    /// Reconstructed weight at (row, col) in double from the float factors.
    double at(int row, int col) const;
};

/// Decomposes `kernel` into its best rank-`rank` separable approximation (Eigen JacobiSVD).
/// Throws kmr::InputError when rank is outside [1, n].
SeparableKernel decompose(const KernelImage& kernel, int rank);

/// Smallest rank in [1, max_rank] whose relative Frobenius error is <= error_budget;
/// max_rank (clamped to n) when none is. Throws kmr::InputError for a negative or
/// non-finite budget or max_rank < 1.
int choose_rank(const KernelImage& kernel, double error_budget, int max_rank);

} // namespace kmr::sun
