#include "skein/geometry/banded_cholesky.h"

#include "skein/error.h"

#include <algorithm>
#include <cmath>
#include <string>

namespace skein::geometry {

BandedCholesky::BandedCholesky(std::size_t n, std::size_t bandwidth)
    : n_(n), b_(bandwidth), band_(n * (bandwidth + 1), 0.0), inverseDiag_(n, 0.0) {}

void BandedCholesky::setZero() {
  std::fill(band_.begin(), band_.end(), 0.0);
}

double BandedCholesky::at(std::size_t row, std::size_t col) const {
  if (row < col) {
    std::swap(row, col);
  }
  if (row >= n_ || row - col > b_) {
    return 0.0;
  }
  return lower(row, col);
}

bool BandedCholesky::factorize() {
  // Right-looking: column j of L, then its outer product off the band below it. Each entry
  // receives the same subtractions, in the same order (k ascending), as the dot-product form
  // L(i, j) = (A(i, j) - sum_k L(i, k) L(j, k)) / L(j, j), but the updates of one column are
  // independent of each other, so they pipeline instead of waiting on one running sum.
  for (std::size_t j = 0; j < n_; ++j) {
    const double pivot = lower(j, j);
    if (!(pivot > 0.0) || !std::isfinite(pivot)) {
      return false;
    }
    const double diagonal = std::sqrt(pivot);
    lower(j, j) = diagonal;
    const double inverse = 1.0 / diagonal;
    inverseDiag_[j] = inverse;
    const std::size_t last = std::min(n_ - 1, j + b_);
    for (std::size_t i = j + 1; i <= last; ++i) {
      lower(i, j) *= inverse;
    }
    for (std::size_t i = j + 1; i <= last; ++i) {
      const double lij = lower(i, j);
      double* row = &lower(i, j);  // row i from column j on: row[k - j] is L(i, k)
      for (std::size_t k = j + 1; k <= i; ++k) {
        row[k - j] -= lij * lower(k, j);
      }
    }
  }
  return true;
}

void BandedCholesky::solve(std::vector<double>& rhs) const {
  if (rhs.size() != n_) {
    throw InputError("BandedCholesky::solve: expected a right-hand side of size " +
                     std::to_string(n_) + ", found " + std::to_string(rhs.size()));
  }
  // L y = rhs.
  for (std::size_t i = 0; i < n_; ++i) {
    const std::size_t first = i > b_ ? i - b_ : 0;
    double sum = rhs[i];
    for (std::size_t k = first; k < i; ++k) {
      sum -= lower(i, k) * rhs[k];
    }
    rhs[i] = sum * inverseDiag_[i];
  }
  // L^T x = y.
  for (std::size_t i = n_; i-- > 0;) {
    const std::size_t last = std::min(n_ - 1, i + b_);
    double sum = rhs[i];
    for (std::size_t k = i + 1; k <= last; ++k) {
      sum -= lower(k, i) * rhs[k];
    }
    rhs[i] = sum * inverseDiag_[i];
  }
}

}  // namespace skein::geometry
