#include "komorebi/sun/separable.hpp"

#include "komorebi/base/error.hpp"

#include <Eigen/SVD>
#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

namespace kmr::sun {
namespace {

Eigen::MatrixXd to_matrix(const KernelImage& k) {
    Eigen::MatrixXd m(k.n, k.n);
    for (int y = 0; y < k.n; ++y)
        for (int x = 0; x < k.n; ++x)
            m(y, x) = k.at(y, x);
    return m;
}

} // namespace

double SeparableKernel::at(int row, int col) const {
    double v = 0.0;
    for (int j = 0; j < rank; ++j)
        v += static_cast<double>(row_weights[static_cast<size_t>(j) * n + row]) *
             static_cast<double>(col_weights[static_cast<size_t>(j) * n + col]);
    return v;
}

SeparableKernel decompose(const KernelImage& kernel, int rank) {
    if (rank < 1 || rank > kernel.n)
        throw InputError("rank: must be in [1, " + std::to_string(kernel.n) + "], got " + std::to_string(rank));
    const Eigen::MatrixXd m = to_matrix(kernel);
    const Eigen::JacobiSVD<Eigen::MatrixXd> svd(m, Eigen::ComputeFullU | Eigen::ComputeFullV);
    const Eigen::VectorXd& sigma = svd.singularValues();

    SeparableKernel s;
    s.n = kernel.n;
    s.rank = rank;
    s.singular_values.assign(sigma.data(), sigma.data() + sigma.size());
    s.col_weights.resize(static_cast<size_t>(rank) * kernel.n);
    s.row_weights.resize(static_cast<size_t>(rank) * kernel.n);
    for (int j = 0; j < rank; ++j) {
        const double root = std::sqrt(sigma(j));
        // SVD signs are arbitrary; make each column factor sum >= 0 so terms read naturally.
        const double sign = svd.matrixV().col(j).sum() < 0.0 ? -1.0 : 1.0;
        for (int i = 0; i < kernel.n; ++i) {
            const size_t idx = static_cast<size_t>(j) * kernel.n + i;
            s.row_weights[idx] = static_cast<float>(sign * root * svd.matrixU()(i, j));
            s.col_weights[idx] = static_cast<float>(sign * root * svd.matrixV()(i, j));
        }
    }

    double err2 = 0.0;
    for (int y = 0; y < kernel.n; ++y) {
        for (int x = 0; x < kernel.n; ++x) {
            const double v = s.at(y, x);
            const double e = v - m(y, x);
            err2 += e * e;
            s.max_abs_error = std::max(s.max_abs_error, std::abs(e));
            s.min_value = std::min(s.min_value, v);
            s.sum += v;
        }
    }
    s.frobenius_error = std::sqrt(err2);
    const double norm = m.norm();
    s.relative_error = norm > 0.0 ? s.frobenius_error / norm : 0.0;
    return s;
}

int choose_rank(const KernelImage& kernel, double error_budget, int max_rank) {
    if (!std::isfinite(error_budget) || error_budget < 0.0)
        throw InputError("error_budget: must be finite and >= 0, got " + std::to_string(error_budget));
    if (max_rank < 1) throw InputError("max_rank: must be >= 1, got " + std::to_string(max_rank));
    const int top = std::min(max_rank, kernel.n);
    // The rank-k Frobenius error is the norm of the dropped singular values
    // (Eckart-Young), so one SVD ranks them all.
    const Eigen::VectorXd sigma = Eigen::JacobiSVD<Eigen::MatrixXd>(to_matrix(kernel)).singularValues();
    // Tails summed from the smallest value up, so tiny errors are not lost to rounding.
    std::vector<double> tail(static_cast<size_t>(sigma.size()) + 1, 0.0);
    for (long j = sigma.size() - 1; j >= 0; --j)
        tail[static_cast<size_t>(j)] = tail[static_cast<size_t>(j) + 1] + sigma(j) * sigma(j);
    for (int k = 1; k < top; ++k)
        if (tail[0] <= 0.0 || std::sqrt(tail[static_cast<size_t>(k)] / tail[0]) <= error_budget) return k;
    return top;
}

} // namespace kmr::sun
