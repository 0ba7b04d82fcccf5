#include "willmore/willmore_energy.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <thread>

#include "diamond_batch.h"
#include "willmore/corner_angle.h"

namespace willmore {

std::string BoundaryModeName(BoundaryMode mode) {
  switch (mode) {
    case BoundaryMode::kNone:
      return "none";
    case BoundaryMode::kFixed:
      return "fixed";
    case BoundaryMode::kFree:
      return "free";
  }
  return "?";
}

bool ParseBoundaryMode(const std::string& text, BoundaryMode* mode) {
  if (text == "fixed") {
    *mode = BoundaryMode::kFixed;
  } else if (text == "free") {
    *mode = BoundaryMode::kFree;
  } else {
    return false;
  }
  return true;
}

WillmoreEnergy::WillmoreEnergy(const MeshTopology& topology,
                               const EnergyOptions& options)
    : num_vertices_(topology.num_vertices),
      singular_sin_threshold_(options.singular_sin_threshold),
      kink_radius_(options.kink_radius),
      num_threads_(
          options.num_threads > 0
              ? options.num_threads
              : std::max(
                    1, static_cast<int>(std::thread::hardware_concurrency()))) {
  const int num_loops = topology.num_boundary_loops();
  std::vector<bool> loop_free(num_loops,
                              options.boundary == BoundaryMode::kFree);
  if (!options.free_loops.empty()) {
    for (int l = 0;
         l < num_loops && l < static_cast<int>(options.free_loops.size());
         ++l) {
      loop_free[l] = options.free_loops[l];
    }
  }
  if (topology.is_closed()) {
    boundary_ = BoundaryMode::kNone;
  } else {
    boundary_ = std::any_of(loop_free.begin(), loop_free.end(),
                            [](bool f) { return f; })
                    ? BoundaryMode::kFree
                    : BoundaryMode::kFixed;
  }

  // Which slots count: interior vertices, vertices of free loops, and the
  // infinite vertex of each free loop.
  counted_.assign(num_vertices_ + num_loops, 0);
  for (int v = 0; v < num_vertices_; ++v) {
    const int loop = topology.loop_of_vertex[v];
    counted_[v] = loop < 0 || loop_free[loop];
  }
  for (int l = 0; l < num_loops; ++l)
    counted_[num_vertices_ + l] = loop_free[l];
  num_counted_slots_ =
      static_cast<int>(std::count(counted_.begin(), counted_.end(), 1));

  auto make_slots = [&](int s0, int s1) {
    return std::array<int, 2>{counted_[s0] ? s0 : -1, counted_[s1] ? s1 : -1};
  };
  auto weight = [](const std::array<int, 2>& slots) {
    return static_cast<double>((slots[0] >= 0) + (slots[1] >= 0));
  };
  diamonds_.reserve(topology.diamonds.size());
  for (const Diamond& d : topology.diamonds) {
    const std::array<int, 2> slots = make_slots(d.i(), d.j());
    if (slots[0] < 0 && slots[1] < 0) continue;
    diamonds_.push_back({d, slots, weight(slots)});
  }
  // beta2 on the boundary edges of free loops: pi minus the angle opposite.
  for (const BoundaryEdge& e : topology.boundary_edges) {
    if (!loop_free[topology.loop_of_vertex[e.from]]) continue;
    const std::array<int, 2> slots = make_slots(e.from, e.to);
    corners_.push_back({e.opposite, e.from, e.to, slots, weight(slots)});
  }
  // beta3 on the edges from free-loop vertices to infinity: pi minus the
  // angle between the two boundary edges at the vertex.
  for (int l = 0; l < num_loops; ++l) {
    if (!loop_free[l]) continue;
    const std::vector<int>& loop = topology.boundary_loops[l];
    const int n = static_cast<int>(loop.size());
    for (int m = 0; m < n; ++m) {
      const int previous = loop[(m + n - 1) % n], v = loop[m],
                next = loop[(m + 1) % n];
      const std::array<int, 2> slots = make_slots(v, num_vertices_ + l);
      corners_.push_back({v, previous, next, slots, weight(slots)});
    }
  }
}

namespace {

// Adds the diamonds [begin, end)'s betas into `sums` and, unless
// `gradient` is null, their weighted gradients (3 x n, column-major).
// Diamonds go through the SIMD kernel in batches; the last batch is padded
// with copies of its first diamond whose results are dropped.
WILLMORE_DIAMOND_KERNEL_CLONES
void AccumulateDiamonds(const std::vector<DiamondTerm>& diamonds, int begin,
                        int end, const Eigen::Matrix3Xd& x,
                        double singular_sin_threshold, double kink_radius,
                        double* sums, double* gradient,
                        EnergyStatistics* statistics) {
  internal::DiamondBatch batch;
  constexpr int kBatch = internal::kDiamondBatch;
  for (int first = begin; first < end; first += kBatch) {
    const int count = std::min(kBatch, end - first);
    for (int l = 0; l < kBatch; ++l) {
      const std::array<int, 4>& c =
          diamonds[first + (l < count ? l : 0)].diamond.cycle;
      for (int m = 0; m < 4; ++m) {
        const double* p = x.col(c[m]).data();
        batch.point[m][0][l] = p[0];
        batch.point[m][1][l] = p[1];
        batch.point[m][2][l] = p[2];
      }
    }
    if (kink_radius > 0) {
      internal::EvaluateDiamondBatch<true>(singular_sin_threshold, kink_radius,
                                           &batch);
    } else {
      internal::EvaluateDiamondBatch<false>(singular_sin_threshold, 0, &batch);
    }
    if (statistics != nullptr) {
      for (int l = 0; l < count; ++l) {
        statistics->min_beta = std::min(statistics->min_beta, batch.beta[l]);
        statistics->cocircular_edges += batch.singular[l] != 0;
      }
    }
    for (int l = 0; l < count; ++l) {
      const DiamondTerm& term = diamonds[first + l];
      if (term.slots[0] >= 0) sums[term.slots[0]] += batch.beta[l];
      if (term.slots[1] >= 0) sums[term.slots[1]] += batch.beta[l];
      if (gradient == nullptr) continue;
      for (int m = 0; m < 4; ++m) {
        double* g = gradient + 3 * term.diamond.cycle[m];
        g[0] += term.weight * batch.gradient[m][0][l];
        g[1] += term.weight * batch.gradient[m][1][l];
        g[2] += term.weight * batch.gradient[m][2][l];
      }
    }
  }
}

// Below this many diamonds a second thread costs more than it saves.
constexpr int kMinDiamondsPerThread = 20000;

}  // namespace

const std::vector<double>& WillmoreEnergy::SlotSums(
    const Eigen::Matrix3Xd& x, Eigen::Matrix3Xd* gradient,
    EnergyStatistics* statistics) const {
  // Reused across calls (per thread): fresh multi-megabyte buffers on every
  // evaluation cost more in page faults than the evaluation itself.
  thread_local std::vector<double> sums;
  sums.assign(counted_.size(), 0.0);
  if (gradient != nullptr) gradient->setZero(3, num_vertices_);
  // The energy alone goes through the same kernel as the energy with its
  // gradient, so that W is bit for bit the same with and without it.  With
  // several threads each takes a fixed contiguous share of the diamonds
  // into its own buffers, added up in a fixed order: the result depends on
  // the thread count only, never on timing.
  const int num_diamonds = static_cast<int>(diamonds_.size());
  const int threads =
      std::max(1, std::min(num_threads_, num_diamonds / kMinDiamondsPerThread));
  double* gradient_data = gradient != nullptr ? gradient->data() : nullptr;
  if (threads == 1) {
    AccumulateDiamonds(diamonds_, 0, num_diamonds, x, singular_sin_threshold_,
                       kink_radius_, sums.data(), gradient_data, statistics);
  } else {
    // The workers' buffers, like `sums`, belong to the calling thread and
    // are reused across its calls: fresh ones are fresh pages, which the
    // operating system zeroes (the 100k-vertex denoise of
    // tools/denoise_benchmark --speed: 0.33 s of system time, now 0.05 s).
    // The workers reach them through these references, not by name, which
    // would give them their own thread_local copies.
    thread_local std::vector<std::vector<double>> caller_thread_sums;
    thread_local std::vector<Eigen::Matrix3Xd> caller_thread_gradients;
    std::vector<std::vector<double>>& thread_sums = caller_thread_sums;
    std::vector<Eigen::Matrix3Xd>& thread_gradients = caller_thread_gradients;
    if (thread_sums.size() < static_cast<size_t>(threads - 1)) {
      thread_sums.resize(threads - 1);
      thread_gradients.resize(threads - 1);
    }
    EnergyStatistics unscanned;
    unscanned.min_beta = M_PI;
    std::vector<EnergyStatistics> thread_statistics(threads - 1, unscanned);
    std::vector<std::thread> workers;
    auto share = [&](int t) {
      return static_cast<int>(int64_t(num_diamonds) * t / threads);
    };
    for (int t = 1; t < threads; ++t) {
      thread_sums[t - 1].assign(counted_.size(), 0.0);
      if (gradient != nullptr)
        thread_gradients[t - 1].setZero(3, num_vertices_);
      workers.emplace_back([&, t] {
        AccumulateDiamonds(
            diamonds_, share(t), share(t + 1), x, singular_sin_threshold_,
            kink_radius_, thread_sums[t - 1].data(),
            gradient != nullptr ? thread_gradients[t - 1].data() : nullptr,
            statistics != nullptr ? &thread_statistics[t - 1] : nullptr);
      });
    }
    AccumulateDiamonds(diamonds_, 0, share(1), x, singular_sin_threshold_,
                       kink_radius_, sums.data(), gradient_data, statistics);
    for (std::thread& worker : workers) worker.join();
    for (int t = 1; t < threads; ++t) {
      for (size_t s = 0; s < sums.size(); ++s) sums[s] += thread_sums[t - 1][s];
      if (gradient != nullptr) *gradient += thread_gradients[t - 1];
      if (statistics != nullptr) {
        statistics->min_beta =
            std::min(statistics->min_beta, thread_statistics[t - 1].min_beta);
        statistics->cocircular_edges +=
            thread_statistics[t - 1].cocircular_edges;
      }
    }
  }
  CornerAngleDerivative a;
  for (const CornerTerm& term : corners_) {
    const Eigen::Vector3d o = x.col(term.apex), pa = x.col(term.a),
                          pb = x.col(term.b);
    CornerAngleTermAndDerivative(o, pa, pb, singular_sin_threshold_, &a);
    if (term.slots[0] >= 0) sums[term.slots[0]] += a.value;
    if (term.slots[1] >= 0) sums[term.slots[1]] += a.value;
    if (gradient == nullptr || a.singular) continue;
    const Eigen::Vector3d u = pa - o, w = pb - o;
    const Eigen::Vector3d ga = term.weight * (a.arm_a_u * u + a.arm_a_w * w);
    const Eigen::Vector3d gb = term.weight * (a.arm_b_u * u + a.arm_b_w * w);
    gradient->col(term.a) += ga;
    gradient->col(term.b) += gb;
    gradient->col(term.apex) -= ga + gb;
  }
  return sums;
}

double WillmoreEnergy::Evaluate(const Eigen::Matrix3Xd& x,
                                Eigen::Matrix3Xd* gradient) const {
  const std::vector<double>& sums = SlotSums(x, gradient);
  double W = 0;
  for (size_t s = 0; s < sums.size(); ++s) {
    if (counted_[s]) W += sums[s] - 2 * M_PI;
  }
  return W;
}

Eigen::VectorXd WillmoreEnergy::VertexEnergies(
    const Eigen::Matrix3Xd& x) const {
  const std::vector<double>& sums = SlotSums(x, nullptr);
  Eigen::VectorXd energies = Eigen::VectorXd::Zero(num_vertices_);
  for (int v = 0; v < num_vertices_; ++v) {
    if (counted_[v]) energies[v] = sums[v] - 2 * M_PI;
  }
  return energies;
}

Eigen::VectorXd WillmoreEnergy::InfiniteVertexEnergies(
    const Eigen::Matrix3Xd& x) const {
  const std::vector<double>& sums = SlotSums(x, nullptr);
  const int num_loops = static_cast<int>(counted_.size()) - num_vertices_;
  Eigen::VectorXd energies = Eigen::VectorXd::Zero(num_loops);
  for (int l = 0; l < num_loops; ++l) {
    if (counted_[num_vertices_ + l])
      energies[l] = sums[num_vertices_ + l] - 2 * M_PI;
  }
  return energies;
}

EnergyStatistics WillmoreEnergy::Statistics(const Eigen::Matrix3Xd& x) const {
  EnergyStatistics statistics;
  statistics.min_beta = M_PI;
  if (kink_radius_ <= 0) {
    // One pass: the batch kernel's beta is beta itself here, and it
    // decides the singular rule as the gradient does.
    const std::vector<double>& sums = SlotSums(x, nullptr, &statistics);
    for (size_t s = 0; s < sums.size(); ++s) {
      if (counted_[s]) statistics.W += sums[s] - 2 * M_PI;
    }
    return statistics;
  }
  statistics.W = Evaluate(x);
  // Smoothed angles are not beta: the smallest beta and the cocircular
  // diamonds from the frames, each thread over its own contiguous share
  // (the minimum and the count do not depend on the order).
  const int num_diamonds = static_cast<int>(diamonds_.size());
  const int threads =
      std::max(1, std::min(num_threads_, num_diamonds / kMinDiamondsPerThread));
  std::vector<double> min_beta(threads, M_PI);
  std::vector<int> cocircular(threads, 0);
  auto scan = [&](int t) {
    const int begin = static_cast<int>(int64_t(num_diamonds) * t / threads);
    const int end = static_cast<int>(int64_t(num_diamonds) * (t + 1) / threads);
    for (int k = begin; k < end; ++k) {
      const std::array<int, 4>& c = diamonds_[k].diamond.cycle;
      const Eigen::Vector3d p[4] = {x.col(c[0]), x.col(c[1]), x.col(c[2]),
                                    x.col(c[3])};
      const Eigen::Vector3d* points[4] = {&p[0], &p[1], &p[2], &p[3]};
      // beta and the singular rule as DiamondAngleAndDerivative has them,
      // without the derivative's coefficients.
      const internal::DiamondFrame frame(points);
      min_beta[t] = std::min(min_beta[t], frame.beta());
      if (!(frame.sin_beta >= singular_sin_threshold_)) ++cocircular[t];
    }
  };
  std::vector<std::thread> workers;
  for (int t = 1; t < threads; ++t) workers.emplace_back(scan, t);
  scan(0);
  for (std::thread& worker : workers) worker.join();
  statistics.min_beta = *std::min_element(min_beta.begin(), min_beta.end());
  for (int count : cocircular) statistics.cocircular_edges += count;
  return statistics;
}

std::vector<std::pair<int, int>> DiamondEdges(const WillmoreEnergy& energy) {
  std::vector<std::pair<int, int>> edges;
  for (const DiamondTerm& term : energy.diamond_terms()) {
    const std::array<int, 4>& c = term.diamond.cycle;
    edges.emplace_back(std::min(c[1], c[3]), std::max(c[1], c[3]));
    for (int s = 0; s < 4; ++s) {
      edges.emplace_back(std::min(c[s], c[(s + 1) % 4]),
                         std::max(c[s], c[(s + 1) % 4]));
    }
  }
  std::sort(edges.begin(), edges.end());
  edges.erase(std::unique(edges.begin(), edges.end()), edges.end());
  return edges;
}

std::vector<std::vector<int>> TermNeighbourhoods(const WillmoreEnergy& energy) {
  std::vector<std::vector<int>> neighbourhoods(energy.num_vertices());
  auto add_clique = [&neighbourhoods](const int* v, int count) {
    for (int a = 0; a < count; ++a) {
      for (int b = 0; b < count; ++b) neighbourhoods[v[a]].push_back(v[b]);
    }
  };
  for (const DiamondTerm& term : energy.diamond_terms())
    add_clique(term.diamond.cycle.data(), 4);
  for (const CornerTerm& term : energy.corner_terms()) {
    const int v[3] = {term.apex, term.a, term.b};
    add_clique(v, 3);
  }
  for (std::vector<int>& n : neighbourhoods) {
    std::sort(n.begin(), n.end());
    n.erase(std::unique(n.begin(), n.end()), n.end());
  }
  return neighbourhoods;
}

Eigen::VectorXd GaussCurvature(const TriangleMesh& mesh) {
  Eigen::VectorXd curvature =
      Eigen::VectorXd::Constant(mesh.num_vertices(), 2 * M_PI);
  for (int f = 0; f < mesh.num_triangles(); ++f) {
    for (int c = 0; c < 3; ++c) {
      const Eigen::Vector3d o = mesh.positions.col(mesh.triangles(c, f));
      const Eigen::Vector3d u =
          mesh.positions.col(mesh.triangles((c + 1) % 3, f)) - o;
      const Eigen::Vector3d w =
          mesh.positions.col(mesh.triangles((c + 2) % 3, f)) - o;
      curvature[mesh.triangles(c, f)] -=
          std::atan2(u.cross(w).norm(), u.dot(w));
    }
  }
  return curvature;
}

}  // namespace willmore
