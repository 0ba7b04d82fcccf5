#include "willmore/flow_checkpoint.h"

#include <cmath>
#include <cstdint>
#include <cstring>

#include "willmore/atomic_file.h"
#include "willmore/polygon_soup.h"

namespace willmore {
namespace {

// Format 2 adds FlowState::reference_edge after dt; format 1 is still read.
constexpr char kMagic[] = "willmore flow checkpoint 2\n";
constexpr char kMagicFormat1[] = "willmore flow checkpoint 1\n";

// FNV-1a over the vertex count and the triangles.
uint64_t Fingerprint(const TriangleMesh& mesh) {
  uint64_t hash = 1469598103934665603ULL;
  auto mix = [&](uint64_t value) {
    for (int b = 0; b < 8; ++b) {
      hash ^= (value >> (8 * b)) & 0xff;
      hash *= 1099511628211ULL;
    }
  };
  mix(static_cast<uint64_t>(mesh.num_vertices()));
  for (int f = 0; f < mesh.num_triangles(); ++f) {
    for (int c = 0; c < 3; ++c)
      mix(static_cast<uint64_t>(mesh.triangles(c, f)));
  }
  return hash;
}

template <typename T>
void Put(std::string* out, T value) {
  char bytes[sizeof(T)];
  std::memcpy(bytes, &value, sizeof(T));
  out->append(bytes, sizeof(T));
}

}  // namespace

void WriteFlowCheckpoint(const std::string& path, const TriangleMesh& mesh,
                         const FlowState& state,
                         const Eigen::Matrix3Xd& positions) {
  std::string out(kMagic);
  Put<uint64_t>(&out, Fingerprint(mesh));
  Put<int64_t>(&out, state.step);
  Put<int64_t>(&out, state.accepted_steps);
  Put<int64_t>(&out, state.consecutive_rejections);
  Put<double>(&out, state.dt);
  Put<double>(&out, state.reference_edge);
  Put<int64_t>(&out, positions.cols());
  out.append(reinterpret_cast<const char*>(positions.data()),
             sizeof(double) * positions.size());
  WriteFileAtomically(path, out);
}

void ReadFlowCheckpoint(const std::string& path, const TriangleMesh& mesh,
                        FlowState* state, Eigen::Matrix3Xd* positions) {
  const std::string in = ReadWholeFile(path);
  const size_t magic = sizeof(kMagic) - 1;
  static_assert(sizeof(kMagic) == sizeof(kMagicFormat1));
  const bool format1 =
      in.size() >= magic && in.compare(0, magic, kMagicFormat1) == 0;
  const size_t header = magic + 8 * (format1 ? 6 : 7);
  if (in.size() < header || (!format1 && in.compare(0, magic, kMagic) != 0)) {
    throw InputError(path + ": not a willmore flow checkpoint");
  }
  size_t at = magic;
  auto get = [&](auto* value) {
    std::memcpy(value, in.data() + at, sizeof(*value));
    at += sizeof(*value);
  };
  uint64_t fingerprint;
  int64_t step, accepted, rejections, cols;
  double dt, reference_edge = 0;
  get(&fingerprint);
  get(&step);
  get(&accepted);
  get(&rejections);
  get(&dt);
  if (!format1) get(&reference_edge);
  get(&cols);
  if (fingerprint != Fingerprint(mesh) || cols != mesh.num_vertices()) {
    throw InputError(path + ": the checkpoint belongs to another mesh");
  }
  if (in.size() != header + sizeof(double) * 3 * static_cast<size_t>(cols) ||
      step < 0 || accepted < 0 || rejections < 0 ||
      !(dt > 0 && std::isfinite(dt)) ||
      !(reference_edge >= 0 && std::isfinite(reference_edge))) {
    throw InputError(path + ": the checkpoint is truncated or corrupt");
  }
  state->step = static_cast<int>(step);
  state->accepted_steps = static_cast<int>(accepted);
  state->consecutive_rejections = static_cast<int>(rejections);
  state->dt = dt;
  state->reference_edge = reference_edge;
  positions->resize(3, cols);
  std::memcpy(positions->data(), in.data() + header,
              sizeof(double) * positions->size());
  if (!positions->allFinite()) {
    throw InputError(path + ": the checkpoint holds non-finite positions");
  }
}

}  // namespace willmore
