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
  for (std::size_t i = 0; i < n_; ++i) {
    const std::size_t first = i > b_ ? i - b_ : 0;
    for (std::size_t j = first; j <= i; ++j) {
      // L(i, j) = (A(i, j) - sum_k L(i, k) L(j, k)) / L(j, j), k over both rows' bands.
      const std::size_t from = std::max(first, j > b_ ? j - b_ : 0);
      double sum = lower(i, j);
      for (std::size_t k = from; k < j; ++k) {
        sum -= lower(i, k) * lower(j, k);
      }
      if (j == i) {
        if (!(sum > 0.0) || !std::isfinite(sum)) {
          return false;
        }
        lower(i, i) = std::sqrt(sum);
        inverseDiag_[i] = 1.0 / lower(i, i);
      } else {
        lower(i, j) = sum * inverseDiag_[j];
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
