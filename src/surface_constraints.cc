#include "willmore/surface_constraints.h"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <sstream>
#include <utility>

#include "willmore/errors.h"

namespace willmore {
namespace {

// The mean of the positions: volumes are summed about it rather than the
// origin, so that a mesh far from the origin loses no digits to
// cancellation (the enclosed volume of a closed mesh does not depend on the
// point, and neither does its gradient: the ring's sides sum to zero).
Eigen::Vector3d Centre(const Eigen::Matrix3Xd& positions) {
  return positions.cols() > 0 ? Eigen::Vector3d(positions.rowwise().mean())
                              : Eigen::Vector3d::Zero();
}

// The pseudo-inverse solve of the Gram matrix of `basis` (inner product:
// the sum over every entry) against `right`: at a round sphere grad A and
// grad V are parallel, and the Gram matrix is singular.
Eigen::VectorXd SolveGram(const std::vector<Eigen::Matrix3Xd>& basis,
                          const Eigen::VectorXd& right) {
  const int k = static_cast<int>(basis.size());
  Eigen::MatrixXd gram(k, k);
  for (int a = 0; a < k; ++a) {
    for (int b = 0; b < k; ++b)
      gram(a, b) = basis[a].cwiseProduct(basis[b]).sum();
  }
  Eigen::CompleteOrthogonalDecomposition<Eigen::MatrixXd> solver(gram);
  solver.setThreshold(1e-12);
  return solver.solve(right);
}

// The least-squares coefficients y of `target` on the matrices `basis`.
Eigen::VectorXd FitCoefficients(const std::vector<Eigen::Matrix3Xd>& basis,
                                const Eigen::Matrix3Xd& target) {
  Eigen::VectorXd right(static_cast<int>(basis.size()));
  for (size_t a = 0; a < basis.size(); ++a)
    right(a) = basis[a].cwiseProduct(target).sum();
  return SolveGram(basis, right);
}

std::string Number(double value) {
  std::ostringstream out;
  out.precision(17);
  out << value;
  return out.str();
}

}  // namespace

SurfaceConstraints ResolveConstraints(const ConstraintRequest& request,
                                      double input_area, double input_volume) {
  SurfaceConstraints constraints;
  if (request.area && !(*request.area > 0 && std::isfinite(*request.area)))
    throw OptionsError("the area must be positive, not " +
                       Number(*request.area));
  if (request.volume &&
      !(*request.volume > 0 && std::isfinite(*request.volume)))
    throw OptionsError("the volume must be positive, not " +
                       Number(*request.volume));
  if (request.reduced_volume &&
      !(*request.reduced_volume > 0 && *request.reduced_volume <= 1))
    throw OptionsError("the reduced volume must lie in (0, 1], not " +
                       Number(*request.reduced_volume));
  if (request.keep_area && request.area)
    throw OptionsError("keep the area or prescribe it, not both");
  const int volume_ways = (request.keep_volume ? 1 : 0) +
                          (request.volume ? 1 : 0) +
                          (request.reduced_volume ? 1 : 0);
  if (volume_ways > 1) {
    throw OptionsError(
        "keep the volume, prescribe it, or prescribe the reduced volume: one "
        "of the three");
  }
  if (request.keep_area) constraints.area = input_area;
  if (request.area) constraints.area = *request.area;
  if (request.keep_volume) constraints.volume = input_volume;
  if (request.volume) constraints.volume = *request.volume;
  if (request.reduced_volume) {
    // At the area held or prescribed, else at the input's, which is then
    // held too: a reduced volume fixes the shape's class, not its size.
    if (!constraints.area) constraints.area = input_area;
    constraints.volume =
        VolumeForReducedVolume(*constraints.area, *request.reduced_volume);
  }
  if (constraints.area && constraints.volume &&
      ReducedVolume(*constraints.area, *constraints.volume) > 1 + 1e-12) {
    throw OptionsError(
        "no closed surface has area " + Number(*constraints.area) +
        " and volume " + Number(*constraints.volume) + ": its reduced volume " +
        Number(ReducedVolume(*constraints.area, *constraints.volume)) +
        " exceeds the round sphere's 1");
  }
  return constraints;
}

std::string ConstraintRefusal(const SurfaceConstraints& constraints,
                              const Eigen::Matrix3Xd& positions,
                              const Eigen::Matrix3Xi& triangles) {
  if (!constraints.volume) return "";
  // Closed and consistently oriented: each directed side once, and its
  // reverse once.
  std::vector<std::pair<int, int>> sides;
  sides.reserve(3 * triangles.cols());
  for (int t = 0; t < triangles.cols(); ++t) {
    for (int s = 0; s < 3; ++s)
      sides.emplace_back(triangles(s, t), triangles((s + 1) % 3, t));
  }
  std::sort(sides.begin(), sides.end());
  if (std::adjacent_find(sides.begin(), sides.end()) != sides.end())
    return "an enclosed volume needs consistently oriented faces, and this "
           "mesh cannot be oriented";
  for (const auto& [a, b] : sides) {
    if (!std::binary_search(sides.begin(), sides.end(), std::make_pair(b, a)))
      return "an enclosed volume needs a closed mesh, and this one has a "
             "boundary";
  }
  if (!(VolumeAndGradient(positions, triangles, nullptr) > 0))
    return "the enclosed volume is not positive: the faces point inward";
  return "";
}

SurfaceConstraints ConstraintsForMesh(const ConstraintRequest& request,
                                      const Eigen::Matrix3Xd& positions,
                                      const Eigen::Matrix3Xi& triangles,
                                      const std::string& name) {
  const SurfaceConstraints targets = ResolveConstraints(
      request, AreaAndGradient(positions, triangles, nullptr),
      VolumeAndGradient(positions, triangles, nullptr));
  const std::string refusal = ConstraintRefusal(targets, positions, triangles);
  if (!refusal.empty()) throw InputError(name + ": " + refusal);
  return targets;
}

double ReducedVolume(double area, double volume) {
  return 6 * std::sqrt(M_PI) * volume / std::pow(area, 1.5);
}

double VolumeForReducedVolume(double area, double reduced_volume) {
  return reduced_volume * std::pow(area, 1.5) / (6 * std::sqrt(M_PI));
}

double AreaAndGradient(const Eigen::Matrix3Xd& positions,
                       const Eigen::Matrix3Xi& triangles,
                       Eigen::Matrix3Xd* gradient) {
  if (gradient) gradient->setZero(3, positions.cols());
  double area = 0;
  for (int t = 0; t < triangles.cols(); ++t) {
    const Eigen::Vector3d a = positions.col(triangles(0, t));
    const Eigen::Vector3d b = positions.col(triangles(1, t));
    const Eigen::Vector3d c = positions.col(triangles(2, t));
    const Eigen::Vector3d n = (b - a).cross(c - a);
    const double twice = n.norm();
    area += twice / 2;
    if (!gradient || twice == 0) continue;
    const Eigen::Vector3d unit = n / twice;
    gradient->col(triangles(0, t)) += unit.cross(c - b) / 2;
    gradient->col(triangles(1, t)) += unit.cross(a - c) / 2;
    gradient->col(triangles(2, t)) += unit.cross(b - a) / 2;
  }
  return area;
}

double VolumeAndGradient(const Eigen::Matrix3Xd& positions,
                         const Eigen::Matrix3Xi& triangles,
                         Eigen::Matrix3Xd* gradient) {
  if (gradient) gradient->setZero(3, positions.cols());
  const Eigen::Vector3d o = Centre(positions);
  double six_volume = 0;
  for (int t = 0; t < triangles.cols(); ++t) {
    const Eigen::Vector3d a = positions.col(triangles(0, t)) - o;
    const Eigen::Vector3d b = positions.col(triangles(1, t)) - o;
    const Eigen::Vector3d c = positions.col(triangles(2, t)) - o;
    six_volume += a.dot(b.cross(c));
    if (!gradient) continue;
    gradient->col(triangles(0, t)) += b.cross(c) / 6;
    gradient->col(triangles(1, t)) += c.cross(a) / 6;
    gradient->col(triangles(2, t)) += a.cross(b) / 6;
  }
  return six_volume / 6;
}

ConstraintProjector::ConstraintProjector(const Eigen::Matrix3Xi& triangles,
                                         std::vector<char> fixed,
                                         SurfaceConstraints targets)
    : triangles_(triangles),
      fixed_(std::move(fixed)),
      targets_(std::move(targets)) {}

void ConstraintProjector::Linearize(
    const Eigen::Matrix3Xd& positions, Eigen::VectorXd* residual,
    std::vector<Eigen::Matrix3Xd>* gradients) const {
  std::vector<double> violations;
  gradients->clear();
  Eigen::Matrix3Xd g;
  if (targets_.area) {
    const double area = AreaAndGradient(positions, triangles_, &g);
    violations.push_back(area / *targets_.area - 1);
    gradients->push_back(g / *targets_.area);
  }
  if (targets_.volume) {
    const double volume = VolumeAndGradient(positions, triangles_, &g);
    violations.push_back(volume / *targets_.volume - 1);
    gradients->push_back(g / *targets_.volume);
  }
  for (Eigen::Matrix3Xd& gradient : *gradients) {
    for (int v = 0; v < gradient.cols(); ++v) {
      if (v < static_cast<int>(fixed_.size()) && fixed_[v])
        gradient.col(v).setZero();
    }
  }
  *residual = Eigen::Map<Eigen::VectorXd>(violations.data(),
                                          static_cast<int>(violations.size()));
}

bool ConstraintProjector::Project(Eigen::Matrix3Xd* positions, double tolerance,
                                  int max_steps) const {
  if (targets_.empty()) return true;
  const Eigen::Matrix3Xd start = *positions;
  Eigen::VectorXd residual;
  std::vector<Eigen::Matrix3Xd> gradients;
  Linearize(*positions, &residual, &gradients);
  for (int iteration = 0; iteration < max_steps; ++iteration) {
    const double violation = residual.lpNorm<Eigen::Infinity>();
    if (violation <= tolerance) return true;
    // The Gauss-Newton step: the shortest move that zeroes the linearised
    // violations, x -= G^T (G G^T)^+ r.
    const Eigen::VectorXd y = SolveGram(gradients, residual);
    Eigen::Matrix3Xd step = Eigen::Matrix3Xd::Zero(3, positions->cols());
    for (size_t a = 0; a < gradients.size(); ++a) step -= y(a) * gradients[a];
    // Damped: halve the step until the violation falls.
    const Eigen::Matrix3Xd here = *positions;
    bool improved = false;
    for (double t = 1; t > 1e-4; t /= 2) {
      *positions = here + t * step;
      Eigen::VectorXd trial_residual;
      std::vector<Eigen::Matrix3Xd> trial_gradients;
      Linearize(*positions, &trial_residual, &trial_gradients);
      if (trial_residual.allFinite() &&
          trial_residual.lpNorm<Eigen::Infinity>() < violation) {
        residual = trial_residual;
        gradients = std::move(trial_gradients);
        improved = true;
        break;
      }
    }
    if (!improved) break;
  }
  if (residual.lpNorm<Eigen::Infinity>() <= tolerance) return true;
  *positions = start;
  return false;
}

ConstraintMultipliers ConstraintProjector::Multipliers(
    const Eigen::Matrix3Xd& positions, const Eigen::Matrix3Xd& gradient) const {
  Eigen::Matrix3Xd copy = gradient;
  return ProjectGradient(positions, &copy);
}

ConstraintMultipliers ConstraintProjector::ProjectGradient(
    const Eigen::Matrix3Xd& positions, Eigen::Matrix3Xd* gradient) const {
  ConstraintMultipliers multipliers;
  for (int v = 0; v < gradient->cols(); ++v) {
    if (v < static_cast<int>(fixed_.size()) && fixed_[v])
      gradient->col(v).setZero();
  }
  const double norm = gradient->norm();
  if (targets_.empty()) {
    multipliers.stationarity = norm > 0 ? 1 : 0;
    return multipliers;
  }
  Eigen::VectorXd residual;
  std::vector<Eigen::Matrix3Xd> gradients;
  Linearize(positions, &residual, &gradients);
  const Eigen::VectorXd y = FitCoefficients(gradients, *gradient);
  for (size_t a = 0; a < gradients.size(); ++a)
    *gradient -= y(a) * gradients[a];
  // The rows were divided by their targets: undo that for the physical
  // multipliers of grad W = p grad V - sigma grad A.
  int row = 0;
  if (targets_.area) multipliers.tension = -y(row++) / *targets_.area;
  if (targets_.volume) multipliers.pressure = y(row++) / *targets_.volume;
  multipliers.stationarity = norm > 0 ? gradient->norm() / norm : 0;
  return multipliers;
}

ConstraintReport ConstraintProjector::Report(
    const Eigen::Matrix3Xd& positions,
    const Eigen::Matrix3Xd& energy_gradient) const {
  ConstraintReport report;
  report.targets = targets_;
  report.area = AreaAndGradient(positions, triangles_, nullptr);
  report.volume = VolumeAndGradient(positions, triangles_, nullptr);
  report.reduced_volume = ReducedVolume(report.area, report.volume);
  if (targets_.area) {
    report.relative_violation = std::max(
        report.relative_violation, std::abs(report.area / *targets_.area - 1));
  }
  if (targets_.volume) {
    report.relative_violation =
        std::max(report.relative_violation,
                 std::abs(report.volume / *targets_.volume - 1));
  }
  report.multipliers = Multipliers(positions, energy_gradient);
  return report;
}

}  // namespace willmore
