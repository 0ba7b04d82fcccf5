// The discrete Willmore energy of Bobenko and Schroeder, with its gradient,
// under each boundary convention.
//
// Per vertex, W_v = (sum of beta over the edges at v) - 2 pi >= 0.  The
// energy is a sum of W_v over the vertices that count:
//   closed mesh:  all vertices, W = 2 sum_e beta_e - 2 pi |V|;
//   fixed:        interior vertices only (all their edges are interior);
//   free:         every boundary loop is closed by one vertex at infinity.
//                 Circles through infinity are lines, which adds an angle
//                 beta2 = pi - (opposite triangle angle) on each boundary
//                 edge and beta3 = pi - (angle between the two boundary
//                 edges) on each edge to infinity.  All vertices count, the
//                 infinite ones too: W = 2 (sum beta + sum beta2 + sum beta3)
//                 - 2 pi (|V| + loops).
//   mixed:        a choice of free loops; the others are fixed.
// W_bobenko = W / 2 is the normalisation of Bobenko's later papers and of
// Surface Evolver's circle_willmore; it approximates the integral of
// (H^2 - K) dA.
//
// Each angle term adds its angle to the sums of two "slots": the two
// endpoints of its edge, where slots num_vertices + L are the infinite
// vertices of the loops L.  Summing W_v slot by slot, rather than
// 2 sum beta - 2 pi |V| at once, keeps W accurate to roundoff near zero.
#ifndef WILLMORE_WILLMORE_ENERGY_H_
#define WILLMORE_WILLMORE_ENERGY_H_

#include <Eigen/Core>
#include <array>
#include <string>
#include <utility>
#include <vector>

#include "willmore/diamond_angle.h"
#include "willmore/topology.h"

namespace willmore {

enum class BoundaryMode {
  kNone,   // the mesh is closed
  kFixed,  // boundary vertices do not count (their positions are data)
  kFree,   // boundary loops closed at infinity
};

// "none", "fixed", "free".
std::string BoundaryModeName(BoundaryMode mode);
// Parses "fixed" or "free"; false otherwise.
bool ParseBoundaryMode(const std::string& text, BoundaryMode* mode);

struct EnergyOptions {
  // For meshes with a boundary; a closed mesh is always kNone.
  BoundaryMode boundary = BoundaryMode::kFixed;
  // If not empty, one entry per boundary loop: true for free loops, false
  // for fixed ones (mixed boundary).  Overrides `boundary`.
  std::vector<bool> free_loops;
  // |sin beta| below this makes a diamond's gradient zero.
  double singular_sin_threshold = kDefaultSingularSinBeta;
  // Radians; > 0 replaces each diamond's beta within this radius of a cone
  // point by the smoothed h_r(beta) of diamond_angle.h, so that gradient
  // solvers and Newton can move through cocircular diamonds.  At most
  // kMaxKinkRadius; 0 (the default) is the energy itself.  The free
  // boundary's corner angles are not smoothed.
  double kink_radius = 0;
  // Threads for the fused loop on large meshes (0: the hardware's).  The
  // result is bit-identical for a given count.
  int num_threads = 1;
};

// A diamond's beta, counted in slots[0] and slots[1] (-1 where the slot
// does not count); weight = the number of counted slots.
struct DiamondTerm {
  Diamond diamond;
  std::array<int, 2> slots;
  double weight;
};

// pi - (angle at apex between the arms to a and b), likewise counted.
struct CornerTerm {
  int apex, a, b;
  std::array<int, 2> slots;
  double weight;
};

struct EnergyStatistics {
  double W = 0;
  // Smallest beta among the diamonds that enter W (pi if there are none).
  double min_beta = 0;
  // Diamonds that enter W with |sin beta| < the singular threshold.
  int cocircular_edges = 0;
};

class WillmoreEnergy {
 public:
  WillmoreEnergy(const MeshTopology& topology, const EnergyOptions& options);

  // W at `positions` (3 x num_vertices); with `gradient`, also dW/dx.
  double Evaluate(const Eigen::Matrix3Xd& positions,
                  Eigen::Matrix3Xd* gradient = nullptr) const;

  // W_v per mesh vertex; zero for vertices that do not count (the boundary
  // under a fixed boundary).
  Eigen::VectorXd VertexEnergies(const Eigen::Matrix3Xd& positions) const;
  // W_v of the infinite vertex of each free loop (0 for fixed loops).
  Eigen::VectorXd InfiniteVertexEnergies(
      const Eigen::Matrix3Xd& positions) const;

  EnergyStatistics Statistics(const Eigen::Matrix3Xd& positions) const;

  BoundaryMode boundary() const { return boundary_; }
  int num_vertices() const { return num_vertices_; }
  double singular_sin_threshold() const { return singular_sin_threshold_; }
  double kink_radius() const { return kink_radius_; }
  // The threads of the fused loop (EnergyOptions::num_threads, 0 resolved).
  int num_threads() const { return num_threads_; }
  const std::vector<DiamondTerm>& diamond_terms() const { return diamonds_; }
  const std::vector<CornerTerm>& corner_terms() const { return corners_; }
  // Number of counted vertices, infinite ones included: W = sum of the
  // terms' weighted angles - 2 pi num_counted_slots().
  int num_counted_slots() const { return num_counted_slots_; }
  // True for the slots (mesh vertices, then infinite vertices) that count.
  const std::vector<char>& counted_slots() const { return counted_; }

 private:
  // Per-slot sums of the angles, and the gradient unless it is null.
  // Valid until the next call on this thread.  With `statistics` (only
  // without the kink smoothing, whose angles are not beta), also the
  // smallest beta and the singular diamonds, from the same pass.
  const std::vector<double>& SlotSums(
      const Eigen::Matrix3Xd& positions, Eigen::Matrix3Xd* gradient,
      EnergyStatistics* statistics = nullptr) const;

  BoundaryMode boundary_;
  int num_vertices_;
  double singular_sin_threshold_;
  double kink_radius_;
  int num_threads_;
  std::vector<char> counted_;
  int num_counted_slots_ = 0;
  std::vector<DiamondTerm> diamonds_;
  std::vector<CornerTerm> corners_;
};

// Every edge of the energy's diamonds (interior edges and the rims of their
// two triangles), once, as (smaller, larger) in ascending order: the graph of
// the bi-Laplace preconditioner and the edges the collapse guard watches.
std::vector<std::pair<int, int>> DiamondEdges(const WillmoreEnergy& energy);

// For every vertex, the vertices that share an energy term (a diamond or a
// corner term) with it, itself included when it is in a term, ascending:
// the pattern of K's rows (linearized_operator.h), of the Hessian, and of
// J^T J for the per-term residuals.
std::vector<std::vector<int>> TermNeighbourhoods(const WillmoreEnergy& energy);

// Discrete Gauss curvature K_v = 2 pi - (sum of the triangle angles at v),
// for every vertex (boundary vertices included: there it is the angle
// defect against a full turn, not the geodesic curvature).
Eigen::VectorXd GaussCurvature(const TriangleMesh& mesh);

}  // namespace willmore

#endif  // WILLMORE_WILLMORE_ENERGY_H_
