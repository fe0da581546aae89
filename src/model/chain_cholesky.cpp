#include "impnav/model/chain_cholesky.hpp"

#include <algorithm>
#include <cmath>

namespace impnav {

namespace {

// Eigen's triangular solves work in panels of this many rows (SmallPanelWidth of
// TriangularSolverMatrix.h).
constexpr Eigen::Index kPanel =
    std::max<Eigen::Index>(Eigen::internal::gebp_traits<double, double>::mr,
                           Eigen::internal::gebp_traits<double, double>::nr);

// The factor in place (column-major n x n at L); false at a pivot that is not positive. N is
// the size at compile time (the loops unrolled), n == N.
template <int N>
bool factor(double* L) {
  constexpr Eigen::Index n = N;
  auto at = [L](Eigen::Index r, Eigen::Index c) -> double& { return L[r + c * n]; };
  for (Eigen::Index k = 0; k < n; ++k) {
    const Eigen::Index rs = n - k - 1;
    double x = at(k, k);
    if (k > 0) {  // the squared norm of row k left of the diagonal, from its first term
      double s = at(k, 0) * at(k, 0);
      for (Eigen::Index j = 1; j < k; ++j) s += at(k, j) * at(k, j);
      x -= s;
    }
    if (x <= 0.0) return false;
    at(k, k) = x = std::sqrt(x);
    if (k > 0 && rs == 1) {  // one row below: Eigen's inner product, from its first term
      double c = at(k + 1, 0) * at(k, 0);
      for (Eigen::Index j = 1; j < k; ++j) c += at(k + 1, j) * at(k, j);
      at(k + 1, k) += -1.0 * c;
    } else if (k > 0 && rs > 1) {  // Eigen's gemv: each row's sum from 0
      for (Eigen::Index r = k + 1; r < n; ++r) {
        double c = 0.0;
        for (Eigen::Index j = 0; j < k; ++j) c += at(r, j) * at(k, j);
        at(r, k) -= c;
      }
    }
    for (Eigen::Index r = k + 1; r < n; ++r) at(r, k) /= x;
  }
  return true;
}

// M⁻¹ X in place for the factor at L (n == N) and X's cols columns.
template <int N>
void substitute(const double* L, double* X, Eigen::Index cols, Eigen::Index stride) {
  constexpr Eigen::Index n = N;
  auto l = [L](Eigen::Index r, Eigen::Index c) { return L[r + c * n]; };
  // L y = b: panels from the top.
  for (Eigen::Index k1 = 0; k1 < n; k1 += kPanel) {
    const Eigen::Index end = std::min(n, k1 + kPanel);
    for (Eigen::Index i = k1; i < end; ++i) {
      const double a = 1.0 / l(i, i);
      for (Eigen::Index j = 0; j < cols; ++j) {
        double* x = X + j * stride;
        x[i] *= a;
        const double b = x[i];
        for (Eigen::Index r = i + 1; r < end; ++r) x[r] -= b * l(r, i);
      }
    }
    for (Eigen::Index j = 0; j < cols; ++j) {
      double* x = X + j * stride;
      for (Eigen::Index r = end; r < n; ++r) {
        double c = 0.0;
        for (Eigen::Index q = k1; q < end; ++q) c += l(r, q) * x[q];
        x[r] -= c;
      }
    }
  }
  // Lᵀ x = y: panels from the bottom.
  for (Eigen::Index k1 = 0; k1 < n; k1 += kPanel) {
    const Eigen::Index width = std::min(n - k1, kPanel);
    const Eigen::Index start = n - k1 - width;  // the panel's rows: start .. n − k1 − 1
    for (Eigen::Index k = 0; k < width; ++k) {
      const Eigen::Index i = n - k1 - k - 1;
      const double a = 1.0 / l(i, i);
      for (Eigen::Index j = 0; j < cols; ++j) {
        double* x = X + j * stride;
        double b = 0.0;
        for (Eigen::Index s = i + 1; s < i + 1 + k; ++s) b += l(s, i) * x[s];
        x[i] = (x[i] - b) * a;
      }
    }
    for (Eigen::Index j = 0; j < cols; ++j) {
      double* x = X + j * stride;
      for (Eigen::Index r = 0; r < start; ++r) {
        double c = 0.0;
        for (Eigen::Index q = start; q < start + width; ++q) c += l(q, r) * x[q];
        x[r] -= c;
      }
    }
  }
}

// f.template operator()<N>() for the N == n (1 .. kMaxChainJoints).
template <typename F>
decltype(auto) bySize(Eigen::Index n, F&& f) {
  static_assert(kMaxChainJoints == 8);
  switch (n) {
    case 1: return f.template operator()<1>();
    case 2: return f.template operator()<2>();
    case 3: return f.template operator()<3>();
    case 4: return f.template operator()<4>();
    case 5: return f.template operator()<5>();
    case 6: return f.template operator()<6>();
    case 7: return f.template operator()<7>();
    default: return f.template operator()<8>();
  }
}

}  // namespace

ChainCholesky& ChainCholesky::compute(const ChainMat& a) {
  m_ = a;
  const Eigen::Index n = m_.rows();
  bool ok = true;
  if (n > 0) ok = bySize(n, [&]<int N>() { return factor<N>(m_.data()); });
  info_ = ok ? Eigen::Success : Eigen::NumericalIssue;
  return *this;
}

void ChainCholesky::solveColumns(double* x, Eigen::Index cols, Eigen::Index stride) const {
  const Eigen::Index n = m_.rows();
  if (n > 0) bySize(n, [&]<int N>() { substitute<N>(m_.data(), x, cols, stride); });
}

ChainMat ChainCholesky::reconstructedMatrix() const {
  const ChainMat L = m_.triangularView<Eigen::Lower>();
  return L * L.transpose();
}

}  // namespace impnav
