// Cholesky factor M = L Lᵀ of a symmetric positive definite n x n matrix, n <= kMaxChainJoints
// (the joint-space mass matrix of a chain arm), and its solves, without Eigen's dynamic-size
// machinery (for n <= 8 the blocking, packing and kernel dispatch of Eigen::LLT cost more than the
// arithmetic: ~0.3 µs of a Panda control step).
//
// It does what Eigen::LLT<ChainMat> (Eigen 3.4) does, operation for operation, so that the
// results are the same bits, not only the same to rounding:
//   compute:  column k: L_kk = sqrt(M_kk − Σ_j L_kj²) (the sum from its first term), the column
//             below it M_rk − Σ_j L_rj L_kj (the sum from 0; from its first term for the last row
//             of column n−2, Eigen's inner-product fallback), then divided by L_kk;
//   solve:    L y = b then Lᵀ x = y, each in panels of P = max(mr, nr) rows of Eigen's kernel
//             (4 on x86-64 without FMA): inside a panel a substitution with the reciprocal of the
//             diagonal (Eigen's trsm), and the rows past the panel updated by the panel's sum
//             from 0 (Eigen's gebp). A right-hand side with one column at compile time (a vector)
//             goes through Eigen's own triangular views (trsv), as LLT::solveInPlace does.
// On a build with FMA (-march=native) Eigen fuses and vectorizes differently: the results then
// agree to rounding, not bit for bit (tests/model/chain_cholesky_test.cpp checks both).
// Fixed-size storage: nothing allocates.
#pragma once

#include <Eigen/Dense>

#include "impnav/model/chain_types.hpp"

namespace impnav {

class ChainCholesky {
 public:
  // Factors a (n x n, only its lower triangle is read; n <= kMaxChainJoints). info() is
  // NumericalIssue if a pivot is not positive (a is not positive definite), as Eigen's.
  ChainCholesky& compute(const ChainMat& a);

  Eigen::ComputationInfo info() const { return info_; }
  // The factor in the lower triangle (the upper one holds a's), as LLT::matrixLLT.
  const ChainMat& matrixLLT() const { return m_; }
  Eigen::Index rows() const { return m_.rows(); }

  // b := M⁻¹ b for b with n rows (any number of columns).
  template <typename Derived>
  void solveInPlace(const Eigen::MatrixBase<Derived>& b) const {
    Derived& x = const_cast<Derived&>(b.derived());
    if constexpr (Derived::ColsAtCompileTime == 1 || Derived::IsRowMajor) {
      m_.triangularView<Eigen::Lower>().solveInPlace(x);
      m_.transpose().triangularView<Eigen::Upper>().solveInPlace(x);
    } else {
      if (x.innerStride() == 1) {
        solveColumns(x.data(), x.cols(), x.outerStride());
      } else {
        m_.triangularView<Eigen::Lower>().solveInPlace(x);
        m_.transpose().triangularView<Eigen::Upper>().solveInPlace(x);
      }
    }
  }

  // M⁻¹ b.
  template <typename Derived>
  typename Derived::PlainObject solve(const Eigen::MatrixBase<Derived>& b) const {
    typename Derived::PlainObject x = b;
    solveInPlace(x);
    return x;
  }

  // L Lᵀ.
  ChainMat reconstructedMatrix() const;

 private:
  // The column-major right-hand side x (n x cols, column j at x + j stride) in place.
  void solveColumns(double* x, Eigen::Index cols, Eigen::Index stride) const;

  ChainMat m_;
  Eigen::ComputationInfo info_ = Eigen::InvalidInput;
};

}  // namespace impnav
