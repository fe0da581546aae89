// ChainCholesky (src/model/chain_cholesky.cpp) against Eigen::LLT<ChainMat> on random symmetric
// positive definite matrices of every size 1 .. kMaxChainJoints (well and badly conditioned, and
// the Panda's mass matrices): the same factor and the same solves, bit for bit on a build
// without FMA (the ci and asan builds), to rounding otherwise; the solves also against the
// residual M x − b; a matrix that is not positive definite is reported as Eigen reports it.
#include <gtest/gtest.h>

#include <random>

#include "impnav/model/chain_cholesky.hpp"
#include "impnav/model/chain_crba.hpp"
#include "impnav/model/chain_kinematics.hpp"
#include "impnav/model/chain_loader.hpp"

namespace impnav {
namespace {

#if defined(__FMA__)
constexpr bool kBitwise = false;  // Eigen fuses multiply-adds here; ours may differ in rounding
#else
constexpr bool kBitwise = true;
#endif

// a and b equal bit for bit (kBitwise), else to 1e-12 of the larger magnitude.
template <typename A, typename B>
void expectSame(const A& a, const B& b, const char* what, int n) {
  ASSERT_EQ(a.rows(), b.rows());
  ASSERT_EQ(a.cols(), b.cols());
  const double scale = std::max(1.0, b.cwiseAbs().maxCoeff());
  for (Eigen::Index j = 0; j < a.cols(); ++j)
    for (Eigen::Index i = 0; i < a.rows(); ++i) {
      if (kBitwise)
        ASSERT_EQ(a(i, j), b(i, j)) << what << " n " << n << " (" << i << ", " << j << ")";
      else
        ASSERT_NEAR(a(i, j), b(i, j), 1e-12 * scale) << what << " n " << n;
    }
}

// A random SPD matrix: Q diag(λ) Qᵀ with eigenvalues spread over `decades` decades.
ChainMat randomSpd(std::mt19937& rng, int n, double decades) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const Eigen::MatrixXd A = Eigen::MatrixXd::NullaryExpr(n, n, [&] { return u(rng); });
  const Eigen::HouseholderQR<Eigen::MatrixXd> qr(A);
  const Eigen::MatrixXd Q = qr.householderQ();
  Eigen::VectorXd lambda(n);
  for (int i = 0; i < n; ++i) lambda[i] = std::pow(10.0, decades * 0.5 * (u(rng) + 1.0));
  Eigen::MatrixXd M = Q * lambda.asDiagonal() * Q.transpose();
  M = 0.5 * (M + M.transpose()).eval();
  return M;
}

template <typename Rhs>
void checkSolve(const ChainCholesky& ours, const Eigen::LLT<ChainMat>& eigen, const ChainMat& M,
                const Rhs& b, const char* what) {
  Rhs x = b, y = b;
  ours.solveInPlace(x);
  eigen.solveInPlace(y);
  expectSame(x, y, what, static_cast<int>(M.rows()));
  // and against the residual, whatever Eigen does: Cholesky is backward stable,
  // |M x − b| <= c n ε |M| |x| (no condition number)
  const Eigen::MatrixXd X = x;
  const Eigen::MatrixXd r = M * X - Eigen::MatrixXd(b);
  const double bound = 10.0 * static_cast<double>(M.rows()) * 2.2e-16 *
                       M.cwiseAbs().rowwise().sum().maxCoeff() * X.cwiseAbs().maxCoeff();
  EXPECT_LE(r.cwiseAbs().maxCoeff(), bound)
      << what << " n " << M.rows();
}

void checkMatrix(std::mt19937& rng, const ChainMat& M) {
  const int n = static_cast<int>(M.rows());
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  ChainCholesky ours;
  ours.compute(M);
  const Eigen::LLT<ChainMat> eigen(M);
  ASSERT_EQ(ours.info(), Eigen::Success);
  ASSERT_EQ(eigen.info(), Eigen::Success);
  expectSame(ours.matrixLLT(), eigen.matrixLLT(), "factor", n);
  using Task3 = Eigen::Matrix<double, Eigen::Dynamic, 3, 0, kMaxChainJoints, 3>;
  using Task6 = Eigen::Matrix<double, Eigen::Dynamic, 6, 0, kMaxChainJoints, 6>;
  checkSolve(ours, eigen, M, Task3(Task3::NullaryExpr(n, 3, [&] { return u(rng); })), "n x 3");
  checkSolve(ours, eigen, M, Task6(Task6::NullaryExpr(n, 6, [&] { return u(rng); })), "n x 6");
  checkSolve(ours, eigen, M, ChainMat(ChainMat::Identity(n, n)), "identity");
  checkSolve(ours, eigen, M, ChainVec(ChainVec::NullaryExpr(n, [&] { return u(rng); })), "vector");
  checkSolve(ours, eigen, M, Eigen::MatrixXd(Eigen::MatrixXd::NullaryExpr(n, 1, [&] { return u(rng); })),
             "n x 1 dynamic");
  EXPECT_LT((ours.reconstructedMatrix() - M).cwiseAbs().maxCoeff(), 1e-13 * M.cwiseAbs().maxCoeff());
}

TEST(ChainCholesky, MatchesEigenLltOnRandomSpdMatrices) {
  std::mt19937 rng(20261222);
  for (int n = 1; n <= kMaxChainJoints; ++n)
    for (int trial = 0; trial < 400; ++trial) {
      SCOPED_TRACE(::testing::Message() << "n " << n << " trial " << trial);
      checkMatrix(rng, randomSpd(rng, n, trial % 2 == 0 ? 1.0 : 8.0));
    }
}

TEST(ChainCholesky, MatchesEigenLltOnPandaMassMatrices) {
  const Chain arm = loadBundledArm("panda");
  ChainData d = makeChainData(arm);
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-2.5, 2.5);
  for (int trial = 0; trial < 200; ++trial) {
    const ChainVec q = ChainVec::NullaryExpr(arm.dof, [&] { return u(rng); });
    chainKinematics(arm, d, q);
    chainMassMatrix(arm, d);
    checkMatrix(rng, d.M);
  }
}

TEST(ChainCholesky, ReportsMatricesThatAreNotPositiveDefinite) {
  for (int n = 1; n <= kMaxChainJoints; ++n) {
    ChainMat M = ChainMat::Identity(n, n);
    M(n - 1, n - 1) = -1.0;
    ChainCholesky ours;
    EXPECT_EQ(ours.compute(M).info(), Eigen::NumericalIssue) << n;
    EXPECT_EQ(Eigen::LLT<ChainMat>(M).info(), Eigen::NumericalIssue);
    if (n > 1) {  // singular: a zero pivot
      ChainMat S = ChainMat::Ones(n, n);
      EXPECT_EQ(ours.compute(S).info(), Eigen::NumericalIssue) << n;
    }
  }
}

}  // namespace
}  // namespace impnav
