// Checkpoints of a running flow, so that a stopped flow can be resumed and
// end at exactly the positions an uninterrupted one reaches.
//
// A checkpoint holds the integrator's whole state (step, dt, the step
// counters) and the positions in full precision, plus a fingerprint of the
// mesh's connectivity so that it cannot be resumed on another mesh.  It is
// written atomically (atomic_file.h).
#ifndef WILLMORE_FLOW_CHECKPOINT_H_
#define WILLMORE_FLOW_CHECKPOINT_H_

#include <Eigen/Core>
#include <string>

#include "willmore/mesh.h"

namespace willmore {

// Where a flow stands after `step` steps; what it needs to go on.
struct FlowState {
  int step = 0;
  int accepted_steps = 0;
  int consecutive_rejections = 0;
  double dt = 0;
  // The shortest edge with a free end when the flow began: the collapse
  // guard's yardstick (StoppingRules::min_edge_ratio), kept so that a
  // resumed flow stops where an uninterrupted one would.  0: not known (a
  // checkpoint of format 1), then measured again on resuming.
  double reference_edge = 0;
};

void WriteFlowCheckpoint(const std::string& path, const TriangleMesh& mesh,
                         const FlowState& state,
                         const Eigen::Matrix3Xd& positions);

// Throws InputError naming `path` if the file is not a checkpoint of a flow
// on `mesh`'s connectivity.
void ReadFlowCheckpoint(const std::string& path, const TriangleMesh& mesh,
                        FlowState* state, Eigen::Matrix3Xd* positions);

}  // namespace willmore

#endif  // WILLMORE_FLOW_CHECKPOINT_H_
