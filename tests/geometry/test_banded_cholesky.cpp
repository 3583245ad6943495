#include "skein/error.h"
#include "skein/geometry/banded_cholesky.h"

#include <gtest/gtest.h>

#include <Eigen/Dense>

#include <cmath>
#include <cstddef>

namespace skein::geometry {
namespace {

// A symmetric positive definite band matrix with entries from a fixed formula (no randomness):
// diagonally dominant, so positive definite.
Eigen::MatrixXd bandMatrix(std::size_t n, std::size_t b) {
  Eigen::MatrixXd a =
      Eigen::MatrixXd::Zero(static_cast<Eigen::Index>(n), static_cast<Eigen::Index>(n));
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t j = (i > b ? i - b : 0); j < i; ++j) {
      const double v = std::sin(0.7 * static_cast<double>(i) + 1.3 * static_cast<double>(j));
      a(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(j)) = v;
      a(static_cast<Eigen::Index>(j), static_cast<Eigen::Index>(i)) = v;
    }
  }
  for (Eigen::Index i = 0; i < a.rows(); ++i) {
    a(i, i) = a.row(i).cwiseAbs().sum() + 0.5;
  }
  return a;
}

TEST(BandedCholesky, SolvesLikeADenseFactorization) {
  for (const std::size_t b : {std::size_t{0}, std::size_t{1}, std::size_t{8}, std::size_t{14}}) {
    const std::size_t n = 40;
    const Eigen::MatrixXd a = bandMatrix(n, b);
    BandedCholesky band(n, b);
    for (std::size_t i = 0; i < n; ++i) {
      for (std::size_t j = (i > b ? i - b : 0); j <= i; ++j) {
        band.add(i, j, a(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(j)));
      }
    }
    EXPECT_EQ(band.at(3, 3 + b), a(3, static_cast<Eigen::Index>(3 + b)));
    EXPECT_EQ(band.at(0, b + 1), 0.0);  // outside the band
    ASSERT_TRUE(band.factorize()) << b;
    std::vector<double> rhs(n);
    Eigen::VectorXd expectRhs(static_cast<Eigen::Index>(n));
    for (std::size_t i = 0; i < n; ++i) {
      rhs[i] = std::cos(0.37 * static_cast<double>(i));
      expectRhs(static_cast<Eigen::Index>(i)) = rhs[i];
    }
    const Eigen::VectorXd expected = a.llt().solve(expectRhs);
    band.solve(rhs);
    for (std::size_t i = 0; i < n; ++i) {
      EXPECT_NEAR(rhs[i], expected(static_cast<Eigen::Index>(i)), 1e-12) << b << " " << i;
    }
  }
}

TEST(BandedCholesky, RejectsIndefiniteMatricesAndWrongSizes) {
  BandedCholesky band(3, 1);
  band.add(0, 0, 1.0);
  band.add(1, 0, 2.0);  // [[1, 2], [2, 1]] has a negative eigenvalue
  band.add(1, 1, 1.0);
  band.add(2, 2, 1.0);
  EXPECT_FALSE(band.factorize());
  band.setZero();
  EXPECT_EQ(band.at(1, 0), 0.0);
  for (std::size_t i = 0; i < 3; ++i) {
    band.add(i, i, 2.0);
  }
  ASSERT_TRUE(band.factorize());
  std::vector<double> wrong(2, 1.0);
  EXPECT_THROW(band.solve(wrong), InputError);
  std::vector<double> rhs(3, 1.0);
  band.solve(rhs);
  EXPECT_DOUBLE_EQ(rhs[1], 0.5);
}

}  // namespace
}  // namespace skein::geometry
