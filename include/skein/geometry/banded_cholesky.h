#pragma once
// A symmetric positive definite band matrix and its Cholesky factorization (L L^T, in place):
// O(n b^2) to factor and O(n b) to solve for n unknowns and half-bandwidth b. For the chains of
// small blocks that curve energies give (Skippy's smoothing: 3 unknowns a vertex, 2 vertices
// apart at most, b = 8).

#include <cassert>
#include <cstddef>
#include <vector>

namespace skein::geometry {

class BandedCholesky {
 public:
  // An n x n zero matrix of half-bandwidth b (entries with |row - col| > b are zero).
  BandedCholesky(std::size_t n, std::size_t bandwidth);

  std::size_t size() const { return n_; }
  std::size_t bandwidth() const { return b_; }

  // Sets every entry to zero (keeps the size): assemble again before factorize().
  void setZero();

  // Adds `value` to the entry (row, col) of the lower triangle, which stands for its mirror
  // (col, row) too: assemble a symmetric matrix by adding only the entries with row >= col.
  // Preconditions: col <= row < size(), row - col <= bandwidth; not after factorize() (until
  // setZero()).
  void add(std::size_t row, std::size_t col, double value) {
    assert(col <= row && row < n_ && row - col <= b_);
    lower(row, col) += value;
  }

  // The stored value of (row, col) (0 outside the band): the matrix before factorize().
  double at(std::size_t row, std::size_t col) const;

  // Factors the matrix in place; false (and the factor unusable) when it is not positive
  // definite to working precision.
  bool factorize();

  // Solves A x = rhs in place with the factor. Precondition: factorize() returned true and
  // rhs.size() == size().
  void solve(std::vector<double>& rhs) const;

 private:
  double& lower(std::size_t row, std::size_t col) {
    return band_[row * (b_ + 1) + (b_ + col - row)];
  }
  double lower(std::size_t row, std::size_t col) const {
    return band_[row * (b_ + 1) + (b_ + col - row)];
  }

  std::size_t n_;
  std::size_t b_;
  std::vector<double> band_;         // row-major lower band: row r holds cols r - b .. r
  std::vector<double> inverseDiag_;  // 1 / L(i, i) after factorize()
};

}  // namespace skein::geometry
