#include "gaitcont/continuation/bifurcation.h"

#include <fmt/format.h>

#include <cmath>
#include <complex>
#include <limits>
#include <stdexcept>

#include <Eigen/Eigenvalues>

namespace gaitcont {

std::string_view ToString(BranchEventType type) {
  switch (type) {
    case BranchEventType::kFold:
      return "fold";
    case BranchEventType::kPeriodDoubling:
      return "period_doubling";
    case BranchEventType::kNeimarkSacker:
      return "neimark_sacker";
    case BranchEventType::kPhysicalEnd:
      return "physical_end";
    case BranchEventType::kEnd:
      return "end";
  }
  return "unknown";
}

BranchEventType BifurcationTypeFromString(std::string_view name) {
  for (BranchEventType t : {BranchEventType::kFold, BranchEventType::kPeriodDoubling,
                            BranchEventType::kNeimarkSacker}) {
    if (ToString(t) == name) return t;
  }
  throw std::invalid_argument(
      fmt::format("event '{}' is not allowed: one of fold, period_doubling, neimark_sacker", name));
}

bool IsBifurcation(BranchEventType type) {
  return type == BranchEventType::kFold || type == BranchEventType::kPeriodDoubling ||
         type == BranchEventType::kNeimarkSacker;
}

BranchEventType EventTypeOfFailure(StepOutcome outcome) {
  return IsPhysicalFailure(outcome) ? BranchEventType::kPhysicalEnd : BranchEventType::kEnd;
}

bool IsPhysicalFailure(StepOutcome outcome) { return IsFailure(outcome) && outcome.physical(); }

double PeriodDoublingTest(const SectionMatrix& DP) {
  const int n = static_cast<int>(DP.rows());
  const SectionMatrix A = DP + SectionMatrix::Identity(n, n);
  return A.partialPivLu().determinant();
}

double FoldMultiplierTest(const SectionMatrix& DP) {
  const int n = static_cast<int>(DP.rows());
  const SectionMatrix A = DP - SectionMatrix::Identity(n, n);
  return A.partialPivLu().determinant();
}

double NeimarkSackerTest(const std::vector<Multiplier>& multipliers) {
  // A symmetric polynomial of the eigenvalues (the determinant of the bialternate product
  // DP (.) DP - I), hence real and smooth in DP; the product is formed in complex arithmetic.
  std::complex<double> product = 1.0;
  for (std::size_t i = 0; i < multipliers.size(); ++i) {
    for (std::size_t j = i + 1; j < multipliers.size(); ++j) {
      const std::complex<double> a(multipliers[i].re, multipliers[i].im);
      const std::complex<double> b(multipliers[j].re, multipliers[j].im);
      product *= a * b - 1.0;
    }
  }
  return product.real();
}

Multiplier CriticalMultiplier(BranchEventType type, const std::vector<Multiplier>& multipliers) {
  Multiplier best;
  double best_distance = std::numeric_limits<double>::infinity();
  for (const Multiplier& m : multipliers) {
    double d = std::numeric_limits<double>::infinity();
    switch (type) {
      case BranchEventType::kFold:
        d = std::hypot(m.re - 1.0, m.im);
        break;
      case BranchEventType::kPeriodDoubling:
        d = std::hypot(m.re + 1.0, m.im);
        break;
      case BranchEventType::kNeimarkSacker:
        if (m.im > 0.0) d = std::abs(m.abs - 1.0);
        break;
      default:
        d = std::abs(m.abs - 1.0);
        break;
    }
    if (d < best_distance) {
      best_distance = d;
      best = m;
    }
  }
  if (type == BranchEventType::kNeimarkSacker && !std::isfinite(best_distance)) {
    return CriticalMultiplier(BranchEventType::kEnd, multipliers);
  }
  return best;
}

bool RealEigenvector(const SectionMatrix& DP, double target, SectionVector* v, double* eigenvalue) {
  const Eigen::MatrixXd M = DP;
  Eigen::EigenSolver<Eigen::MatrixXd> es(M, /*computeEigenvectors=*/true);
  if (es.info() != Eigen::Success) return false;
  int best = -1;
  double best_distance = std::numeric_limits<double>::infinity();
  for (int i = 0; i < M.rows(); ++i) {
    const std::complex<double> l = es.eigenvalues()[i];
    // Real to round-off: the same rule as SortedEigenvalues (poincare/floquet.cc).
    if (std::abs(l.imag()) > 1e-14 * std::max(1.0, std::abs(l))) continue;
    const double d = std::abs(l.real() - target);
    if (d < best_distance) {
      best_distance = d;
      best = i;
    }
  }
  if (best < 0) return false;
  Eigen::VectorXd w = es.eigenvectors().col(best).real();
  const double norm = w.norm();
  if (!(norm > 0.0)) return false;
  w /= norm;
  Eigen::Index imax = 0;
  w.cwiseAbs().maxCoeff(&imax);
  if (w[imax] < 0.0) w = -w;
  *v = w;
  *eigenvalue = es.eigenvalues()[best].real();
  return true;
}

}  // namespace gaitcont
