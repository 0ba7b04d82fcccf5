#include "willmore/willmore_hessian.h"

#include <algorithm>
#include <thread>

#include "forward_dual.h"
#include "willmore/diamond_angle.h"

namespace willmore {
namespace {

// Nine slots are used; the tenth pads them to whole SIMD packets of two
// doubles, which Eigen vectorises (nine ran 1.4 times slower).
using Dual9 = internal::ForwardDual<10>;
using Dual6 = internal::ForwardDual<6>;

// The gradient of beta at p0, p1, p2 by Equation (1), written with the
// arithmetic of internal::DiamondFrame (the quaternion Q = A B C D for
// cos beta and sin beta) on any scalar T; returns sin beta.  With
// kink_radius r > 0, the gradient of the smoothed h_r(beta) instead
// (diamond_angle.h), which never divides by sin beta.
template <typename T>
T DiamondGradient(const T p[4][3], T gradient[3][3], double kink_radius = 0) {
  T e[4][3], u[4][3], inverse_length[4];
  for (int m = 0; m < 4; ++m) {
    for (int c = 0; c < 3; ++c) e[m][c] = p[(m + 1) & 3][c] - p[m][c];
    inverse_length[m] =
        1.0 / sqrt(e[m][0] * e[m][0] + e[m][1] * e[m][1] + e[m][2] * e[m][2]);
    for (int c = 0; c < 3; ++c) u[m][c] = e[m][c] * inverse_length[m];
  }
  const T r1 = -(u[0][0] * u[1][0] + u[0][1] * u[1][1] + u[0][2] * u[1][2]);
  const T r2 = -(u[2][0] * u[3][0] + u[2][1] * u[3][1] + u[2][2] * u[3][2]);
  const T i1[3] = {u[0][1] * u[1][2] - u[0][2] * u[1][1],
                   u[0][2] * u[1][0] - u[0][0] * u[1][2],
                   u[0][0] * u[1][1] - u[0][1] * u[1][0]};
  const T i2[3] = {u[2][1] * u[3][2] - u[2][2] * u[3][1],
                   u[2][2] * u[3][0] - u[2][0] * u[3][2],
                   u[2][0] * u[3][1] - u[2][1] * u[3][0]};
  const T cos_beta = i1[0] * i2[0] + i1[1] * i2[1] + i1[2] * i2[2] - r1 * r2;
  const T q[3] = {r1 * i2[0] + r2 * i1[0] + i1[1] * i2[2] - i1[2] * i2[1],
                  r1 * i2[1] + r2 * i1[1] + i1[2] * i2[0] - i1[0] * i2[2],
                  r1 * i2[2] + r2 * i1[2] + i1[0] * i2[1] - i1[1] * i2[0]};
  const T sin_beta = sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2]);
  T dot[4][4];
  for (int m = 0; m < 4; ++m) {
    for (int n = m + 1; n < 4; ++n) {
      dot[m][n] = dot[n][m] =
          u[m][0] * u[n][0] + u[m][1] * u[n][1] + u[m][2] * u[n][2];
    }
  }
  const T minus_inverse_sin =
      kink_radius > 0
          ? -internal::SmoothedKinkFactor(T(1.0) - cos_beta, kink_radius)
          : -1.0 / sin_beta;
  for (int s = 0; s < 3; ++s) {
    T k[4];
    internal::F1Coefficients(s, dot, inverse_length, cos_beta,
                             minus_inverse_sin, k);
    for (int c = 0; c < 3; ++c) {
      gradient[s][c] = k[0] * e[s][c] + k[1] * e[(s + 1) & 3][c] +
                       k[2] * e[(s + 2) & 3][c] + k[3] * e[(s + 3) & 3][c];
    }
  }
  return sin_beta;
}

// The gradient of pi - theta at the arm ends a and b (corner_angle.h).
template <typename T>
void CornerGradient(const T u[3], const T w[3], T gradient[2][3]) {
  const T cross[3] = {u[1] * w[2] - u[2] * w[1], u[2] * w[0] - u[0] * w[2],
                      u[0] * w[1] - u[1] * w[0]};
  const T inverse_cross = 1.0 / sqrt(cross[0] * cross[0] + cross[1] * cross[1] +
                                     cross[2] * cross[2]);
  const T dot = u[0] * w[0] + u[1] * w[1] + u[2] * w[2];
  const T uu = u[0] * u[0] + u[1] * u[1] + u[2] * u[2];
  const T ww = w[0] * w[0] + w[1] * w[1] + w[2] * w[2];
  const T a_u = -dot / uu * inverse_cross, b_w = -dot / ww * inverse_cross;
  for (int c = 0; c < 3; ++c) {
    gradient[0][c] = a_u * u[c] + inverse_cross * w[c];
    gradient[1][c] = inverse_cross * u[c] + b_w * w[c];
  }
}

// Completes a Hessian whose first `known` 3-blocks of rows and columns are
// filled, with one more point whose rows and columns follow from
// translation invariance (each block row and column sums to zero); then
// makes it exactly symmetric.
template <int Size>
void CompleteByTranslationInvariance(Eigen::Matrix<double, Size, Size>* h) {
  constexpr int known = Size / 3 - 1, last = 3 * known;
  for (int s = 0; s < known; ++s) {
    Eigen::Matrix3d sum = Eigen::Matrix3d::Zero();
    for (int t = 0; t < known; ++t)
      sum += h->template block<3, 3>(3 * s, 3 * t);
    h->template block<3, 3>(3 * s, last) = -sum;
  }
  for (int t = 0; t <= known; ++t) {
    Eigen::Matrix3d sum = Eigen::Matrix3d::Zero();
    for (int s = 0; s < known; ++s)
      sum += h->template block<3, 3>(3 * s, 3 * t);
    h->template block<3, 3>(last, 3 * t) = -sum;
  }
  *h = 0.5 * (*h + h->transpose()).eval();
}

}  // namespace

bool DiamondAngleHessian(const Eigen::Vector3d* const p[4],
                         double singular_sin_threshold,
                         Eigen::Matrix<double, 12, 12>* hessian,
                         double kink_radius) {
  hessian->setZero();
  // The kink smoothing and the singular rule, decided on the very beta and
  // sin beta of the energy's frame.
  const internal::DiamondFrame frame(p);
  const bool smoothed = frame.beta() < kink_radius;
  if (!smoothed && !(frame.sin_beta >= singular_sin_threshold)) return false;
  // Slots: the coordinates of p0, p1, p2, relative to p3 (beta is
  // translation-invariant, and small differences keep the digits).
  Dual9 x[4][3];
  for (int m = 0; m < 4; ++m) {
    for (int c = 0; c < 3; ++c) {
      const double value = (*p[m])[c] - (*p[3])[c];
      x[m][c] = m < 3 ? Dual9::Variable(value, 3 * m + c) : Dual9(value);
    }
  }
  Dual9 gradient[3][3];
  DiamondGradient(x, gradient, smoothed ? kink_radius : 0);
  for (int s = 0; s < 3; ++s) {
    for (int c = 0; c < 3; ++c)
      hessian->block<1, 9>(3 * s + c, 0) =
          gradient[s][c].slots.head<9>().transpose();
  }
  CompleteByTranslationInvariance(hessian);
  return true;
}

bool CornerAngleTermHessian(const Eigen::Vector3d& apex,
                            const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                            double singular_sin_threshold,
                            Eigen::Matrix<double, 9, 9>* hessian) {
  hessian->setZero();
  const Eigen::Vector3d u0 = a - apex, w0 = b - apex;
  const double sin_theta =
      u0.cross(w0).norm() / std::sqrt(u0.squaredNorm() * w0.squaredNorm());
  if (!(sin_theta >= singular_sin_threshold)) return false;
  Dual6 u[3], w[3];
  for (int c = 0; c < 3; ++c) {
    u[c] = Dual6::Variable(u0[c], c);
    w[c] = Dual6::Variable(w0[c], 3 + c);
  }
  Dual6 gradient[2][3];
  CornerGradient(u, w, gradient);
  // The slots are (a, b); the apex goes last in CompleteBy..., then the
  // order is rotated to (apex, a, b).
  Eigen::Matrix<double, 9, 9> h = Eigen::Matrix<double, 9, 9>::Zero();
  for (int s = 0; s < 2; ++s) {
    for (int c = 0; c < 3; ++c)
      h.block<1, 6>(3 * s + c, 0) = gradient[s][c].slots.transpose();
  }
  CompleteByTranslationInvariance(&h);
  Eigen::Matrix<int, 9, 1> order;
  for (int c = 0; c < 3; ++c) {
    order[c] = 6 + c;
    order[3 + c] = c;
    order[6 + c] = 3 + c;
  }
  for (int r = 0; r < 9; ++r) {
    for (int c = 0; c < 9; ++c) (*hessian)(r, c) = h(order[r], order[c]);
  }
  return true;
}

WillmoreHessian::WillmoreHessian(const WillmoreEnergy& energy)
    : WillmoreHessian(energy, [&energy] {
        std::vector<int> all(energy.num_vertices());
        for (int v = 0; v < energy.num_vertices(); ++v) all[v] = v;
        return all;
      }()) {}

WillmoreHessian::WillmoreHessian(const WillmoreEnergy& energy,
                                 std::vector<int> variable_of_vertex)
    : energy_(energy), variable_of_vertex_(std::move(variable_of_vertex)) {
  int num_variables = 0;
  for (int v : variable_of_vertex_)
    num_variables = std::max(num_variables, v + 1);
  // The pattern: variable pairs that share a term.
  std::vector<std::vector<int>> neighbours(num_variables);
  auto couple = [&](const int* vertices, int count) {
    for (int s = 0; s < count; ++s) {
      const int row = variable_of_vertex_[vertices[s]];
      if (row < 0) continue;
      for (int t = 0; t < count; ++t) {
        const int column = variable_of_vertex_[vertices[t]];
        if (column >= 0) neighbours[row].push_back(column);
      }
    }
  };
  for (const DiamondTerm& term : energy.diamond_terms())
    couple(term.diamond.cycle.data(), 4);
  for (const CornerTerm& term : energy.corner_terms()) {
    const int v[3] = {term.apex, term.a, term.b};
    couple(v, 3);
  }
  row_start_.assign(num_variables + 1, 0);
  diagonal_.assign(num_variables, -1);
  for (int i = 0; i < num_variables; ++i) {
    std::vector<int>& n = neighbours[i];
    n.push_back(i);  // a variable with no term still has its (zero) block
    std::sort(n.begin(), n.end());
    n.erase(std::unique(n.begin(), n.end()), n.end());
    row_start_[i + 1] = row_start_[i] + static_cast<int>(n.size());
    for (int j : n) {
      if (j == i) diagonal_[i] = static_cast<int>(column_.size());
      column_.push_back(j);
    }
  }
  blocks_.assign(column_.size(), Eigen::Matrix3d::Zero());
  for (const DiamondTerm& term : energy.diamond_terms()) {
    for (int s = 0; s < 4; ++s) {
      for (int t = 0; t < 4; ++t)
        diamond_blocks_.push_back(
            BlockOf(term.diamond.cycle[s], term.diamond.cycle[t]));
    }
  }
  for (const CornerTerm& term : energy.corner_terms()) {
    const int v[3] = {term.apex, term.a, term.b};
    for (int s = 0; s < 3; ++s) {
      for (int t = 0; t < 3; ++t) corner_blocks_.push_back(BlockOf(v[s], v[t]));
    }
  }
}

int WillmoreHessian::BlockOf(int vs, int vt) const {
  const int row = variable_of_vertex_[vs], column = variable_of_vertex_[vt];
  if (row < 0 || column < 0) return -1;
  const auto begin = column_.begin() + row_start_[row],
             end = column_.begin() + row_start_[row + 1];
  const auto found = std::lower_bound(begin, end, column);
  if (found == end || *found != column) return -1;
  return static_cast<int>(found - column_.begin());
}

void WillmoreHessian::AddMeasureHessians(const Eigen::Matrix3Xd& x,
                                         const Eigen::Matrix3Xi& triangles,
                                         double area_weight,
                                         double volume_weight) {
  Eigen::Matrix<double, 9, 9> area, volume;
  for (int t = 0; t < triangles.cols(); ++t) {
    const int v[3] = {triangles(0, t), triangles(1, t), triangles(2, t)};
    TriangleAreaHessian(x.col(v[0]), x.col(v[1]), x.col(v[2]), &area);
    TriangleVolumeHessian(x.col(v[0]), x.col(v[1]), x.col(v[2]), &volume);
    const Eigen::Matrix<double, 9, 9> sum =
        area_weight * area + volume_weight * volume;
    for (int s = 0; s < 3; ++s) {
      for (int u = 0; u < 3; ++u) {
        const int b = BlockOf(v[s], v[u]);
        if (b >= 0) blocks_[b] += sum.block<3, 3>(3 * s, 3 * u);
      }
    }
  }
}

void TriangleAreaHessian(const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                         const Eigen::Vector3d& c,
                         Eigen::Matrix<double, 9, 9>* hessian) {
  // The gradient at b and c (as duals in b - a and c - a), then the rows
  // and columns of a by translation invariance.  With N = u x w, u = b - a,
  // w = c - a: d|N|/2 / db = w x N / (2 |N|), d/dc = N x u / (2 |N|).
  Dual6 u[3], w[3];
  for (int k = 0; k < 3; ++k) {
    u[k] = Dual6::Variable(b[k] - a[k], k);
    w[k] = Dual6::Variable(c[k] - a[k], 3 + k);
  }
  const Dual6 n[3] = {u[1] * w[2] - u[2] * w[1], u[2] * w[0] - u[0] * w[2],
                      u[0] * w[1] - u[1] * w[0]};
  const Dual6 half_inverse =
      0.5 / sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
  const Dual6 gradient[2][3] = {{(w[1] * n[2] - w[2] * n[1]) * half_inverse,
                                 (w[2] * n[0] - w[0] * n[2]) * half_inverse,
                                 (w[0] * n[1] - w[1] * n[0]) * half_inverse},
                                {(n[1] * u[2] - n[2] * u[1]) * half_inverse,
                                 (n[2] * u[0] - n[0] * u[2]) * half_inverse,
                                 (n[0] * u[1] - n[1] * u[0]) * half_inverse}};
  Eigen::Matrix<double, 9, 9> h = Eigen::Matrix<double, 9, 9>::Zero();
  for (int s = 0; s < 2; ++s) {
    for (int k = 0; k < 3; ++k)
      h.block<1, 6>(3 * s + k, 0) = gradient[s][k].slots.transpose();
  }
  CompleteByTranslationInvariance(&h);
  // (b, c, a) to (a, b, c).
  const int order[3] = {2, 0, 1};
  for (int s = 0; s < 3; ++s) {
    for (int t = 0; t < 3; ++t)
      hessian->block<3, 3>(3 * s, 3 * t) =
          h.block<3, 3>(3 * order[s], 3 * order[t]);
  }
}

void TriangleVolumeHessian(const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                           const Eigen::Vector3d& c,
                           Eigen::Matrix<double, 9, 9>* hessian) {
  // d vol / da = (b x c) / 6, so d^2 vol / da db = -[c]_x / 6 (the cross
  // product matrix), and cyclically.
  auto cross_matrix = [](const Eigen::Vector3d& v) {
    Eigen::Matrix3d m;
    m << 0, -v[2], v[1], v[2], 0, -v[0], -v[1], v[0], 0;
    return m;
  };
  const Eigen::Vector3d p[3] = {a, b, c};
  hessian->setZero();
  for (int s = 0; s < 3; ++s) {
    const int t = (s + 1) % 3, o = (s + 2) % 3;
    // d/dp_t of (p_t x p_o) / 6 at row s: -[p_o]_x / 6.
    hessian->block<3, 3>(3 * s, 3 * t) = -cross_matrix(p[o]) / 6;
    hessian->block<3, 3>(3 * t, 3 * s) = cross_matrix(p[o]) / 6;
  }
}

void WillmoreHessian::Evaluate(const Eigen::Matrix3Xd& x, int num_threads) {
  const std::vector<DiamondTerm>& diamonds = energy_.diamond_terms();
  const std::vector<CornerTerm>& corners = energy_.corner_terms();
  const double threshold = energy_.singular_sin_threshold();
  const double kink_radius = energy_.kink_radius();
  const int num_diamonds = static_cast<int>(diamonds.size());
  // Adds the diamonds [begin, end) (and the corner terms, for the first
  // part) into `blocks`.
  auto accumulate = [&](int begin, int end, bool with_corners,
                        std::vector<Eigen::Matrix3d>* blocks) {
    Eigen::Matrix<double, 12, 12> h;
    for (int d = begin; d < end; ++d) {
      const DiamondTerm& term = diamonds[d];
      const int* index = &diamond_blocks_[16 * d];
      bool any = false;
      for (int b = 0; b < 16 && !any; ++b) any = index[b] >= 0;
      if (!any) continue;
      const std::array<int, 4>& c = term.diamond.cycle;
      const Eigen::Vector3d p[4] = {x.col(c[0]), x.col(c[1]), x.col(c[2]),
                                    x.col(c[3])};
      const Eigen::Vector3d* points[4] = {&p[0], &p[1], &p[2], &p[3]};
      if (!DiamondAngleHessian(points, threshold, &h, kink_radius)) continue;
      for (int s = 0; s < 4; ++s) {
        for (int t = 0; t < 4; ++t) {
          const int b = index[4 * s + t];
          if (b >= 0) (*blocks)[b] += term.weight * h.block<3, 3>(3 * s, 3 * t);
        }
      }
    }
    if (!with_corners) return;
    Eigen::Matrix<double, 9, 9> g;
    for (size_t k = 0; k < corners.size(); ++k) {
      const CornerTerm& term = corners[k];
      if (!CornerAngleTermHessian(x.col(term.apex), x.col(term.a),
                                  x.col(term.b), threshold, &g))
        continue;
      const int* index = &corner_blocks_[9 * k];
      for (int s = 0; s < 3; ++s) {
        for (int t = 0; t < 3; ++t) {
          const int b = index[3 * s + t];
          if (b >= 0) (*blocks)[b] += term.weight * g.block<3, 3>(3 * s, 3 * t);
        }
      }
    }
  };
  for (Eigen::Matrix3d& b : blocks_) b.setZero();
  const int threads = std::max(1, std::min(num_threads, num_diamonds / 2048));
  if (threads == 1) {
    accumulate(0, num_diamonds, true, &blocks_);
    return;
  }
  std::vector<std::vector<Eigen::Matrix3d>> copies(
      threads - 1,
      std::vector<Eigen::Matrix3d>(blocks_.size(), Eigen::Matrix3d::Zero()));
  std::vector<std::thread> workers;
  for (int t = 1; t < threads; ++t) {
    workers.emplace_back([&, t] {
      accumulate(
          static_cast<int>(static_cast<long>(num_diamonds) * t / threads),
          static_cast<int>(static_cast<long>(num_diamonds) * (t + 1) / threads),
          false, &copies[t - 1]);
    });
  }
  accumulate(0, num_diamonds / threads, true, &blocks_);
  for (std::thread& w : workers) w.join();
  for (const std::vector<Eigen::Matrix3d>& copy : copies) {
    for (size_t b = 0; b < blocks_.size(); ++b) blocks_[b] += copy[b];
  }
}

void WillmoreHessian::Multiply(const Eigen::VectorXd& x,
                               Eigen::VectorXd* y) const {
  const int n = num_variable_vertices();
  y->resize(3 * n);
  for (int i = 0; i < n; ++i) {
    Eigen::Vector3d sum = Eigen::Vector3d::Zero();
    for (int b = row_start_[i]; b < row_start_[i + 1]; ++b)
      sum.noalias() += blocks_[b] * x.segment<3>(3 * column_[b]);
    y->segment<3>(3 * i) = sum;
  }
}

Eigen::SparseMatrix<double> WillmoreHessian::ToSparse() const {
  std::vector<Eigen::Triplet<double>> triplets;
  triplets.reserve(9 * blocks_.size());
  for (int i = 0; i < num_variable_vertices(); ++i) {
    for (int b = row_start_[i]; b < row_start_[i + 1]; ++b) {
      for (int r = 0; r < 3; ++r) {
        for (int c = 0; c < 3; ++c)
          triplets.emplace_back(3 * i + r, 3 * column_[b] + c,
                                blocks_[b](r, c));
      }
    }
  }
  Eigen::SparseMatrix<double> H(size(), size());
  H.setFromTriplets(triplets.begin(), triplets.end());
  return H;
}

Eigen::MatrixXd MoebiusFields(const Eigen::Matrix3Xd& positions,
                              const Eigen::Vector3d& center) {
  const int n = static_cast<int>(positions.cols());
  Eigen::MatrixXd fields = Eigen::MatrixXd::Zero(3 * n, 10);
  for (int v = 0; v < n; ++v) {
    const Eigen::Vector3d p = positions.col(v) - center;
    for (int c = 0; c < 3; ++c) {
      const Eigen::Vector3d e = Eigen::Vector3d::Unit(c);
      fields.block<3, 1>(3 * v, c) = e;
      fields.block<3, 1>(3 * v, 3 + c) = e.cross(p);
      fields.block<3, 1>(3 * v, 7 + c) = 2 * p[c] * p - p.squaredNorm() * e;
    }
    fields.block<3, 1>(3 * v, 6) = p;
  }
  return fields;
}

}  // namespace willmore
