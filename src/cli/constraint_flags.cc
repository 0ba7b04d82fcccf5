#include "constraint_flags.h"

#include <cmath>
#include <string>

#include "command_flags.h"
#include "common_flags.h"
#include "willmore/errors.h"

WILLMORE_FLAG(bool, keep_area, false, kMinimizeCommand | kFlowCommand,
              "Hold the input's total area (the multiplier is the tension).");
WILLMORE_FLAG(bool, keep_volume, false,
              kMinimizeCommand | kFlowCommand | kDenoiseCommand,
              "Hold the volume the input encloses (a closed, oriented mesh; "
              "the multiplier is the pressure).  denoise holds it by "
              "rescaling, and does so unless --keep_volume=false.");
WILLMORE_FLAG(double, area, 0, kMinimizeCommand | kFlowCommand,
              "Prescribe the total area (> 0).");
WILLMORE_FLAG(double, volume, 0, kMinimizeCommand | kFlowCommand,
              "Prescribe the enclosed volume (> 0; a closed, oriented mesh).");
WILLMORE_FLAG(double, reduced_volume, 0, kMinimizeCommand | kFlowCommand,
              "Prescribe the reduced volume v = 6 sqrt(pi) V / A^(3/2) in "
              "(0, 1] at the input's area (or --area), which is held too "
              "(configs/rbc.flags: 0.62 from an oblate start, toward the red "
              "blood cell).");

namespace willmore {
namespace cli {
namespace {

std::string Text(double value) {
  char text[64];
  std::snprintf(text, sizeof(text), "%.17g", value);
  return text;
}

}  // namespace

bool ConstraintFlagsGiven() {
  return FLAGS_keep_area || FLAGS_keep_volume || WILLMORE_FLAG_GIVEN(area) ||
         WILLMORE_FLAG_GIVEN(volume) || WILLMORE_FLAG_GIVEN(reduced_volume);
}

SurfaceConstraints ConstraintsFromFlags(const TriangleMesh& mesh,
                                        const EnergyOptions& energy) {
  if (!ConstraintFlagsGiven()) return {};
  // The values first, each named by its flag.
  if (WILLMORE_FLAG_GIVEN(area) &&
      !(FLAGS_area > 0 && std::isfinite(FLAGS_area)))
    throw UsageError("--area must be > 0, not " + Text(FLAGS_area));
  if (WILLMORE_FLAG_GIVEN(volume) &&
      !(FLAGS_volume > 0 && std::isfinite(FLAGS_volume)))
    throw UsageError("--volume must be > 0, not " + Text(FLAGS_volume));
  if (WILLMORE_FLAG_GIVEN(reduced_volume) &&
      !(FLAGS_reduced_volume > 0 && FLAGS_reduced_volume <= 1))
    throw UsageError("--reduced_volume must lie in (0, 1], not " +
                     Text(FLAGS_reduced_volume));
  if (FLAGS_keep_area && WILLMORE_FLAG_GIVEN(area))
    throw UsageError("--keep_area and --area: give one");
  const int volume_flags = (FLAGS_keep_volume ? 1 : 0) +
                           (WILLMORE_FLAG_GIVEN(volume) ? 1 : 0) +
                           (WILLMORE_FLAG_GIVEN(reduced_volume) ? 1 : 0);
  if (volume_flags > 1)
    throw UsageError(
        "--keep_volume, --volume and --reduced_volume: give at most one");
  if (energy.boundary == BoundaryMode::kFree) {
    throw UsageError(
        "area and volume constraints do not go with --boundary=free (its "
        "vertices at infinity have no area or volume)");
  }
  ConstraintRequest request;
  request.keep_area = FLAGS_keep_area;
  request.keep_volume = FLAGS_keep_volume;
  if (WILLMORE_FLAG_GIVEN(area)) request.area = FLAGS_area;
  if (WILLMORE_FLAG_GIVEN(volume)) request.volume = FLAGS_volume;
  if (WILLMORE_FLAG_GIVEN(reduced_volume))
    request.reduced_volume = FLAGS_reduced_volume;
  try {
    return ConstraintsForMesh(request, mesh.positions, mesh.triangles,
                              FLAGS_input);
  } catch (const OptionsError& error) {
    throw UsageError(error.what());
  }
}

void WriteConstraintReport(const ConstraintReport& report, JsonWriter* json) {
  json->Key("constraints").BeginObject();
  if (report.targets.area)
    json->Key("target_area").Number(*report.targets.area);
  if (report.targets.volume)
    json->Key("target_volume").Number(*report.targets.volume);
  json->Key("area").Number(report.area);
  json->Key("volume").Number(report.volume);
  json->Key("reduced_volume").Number(report.reduced_volume);
  json->Key("relative_violation").Number(report.relative_violation);
  json->Key("pressure").Number(report.multipliers.pressure);
  json->Key("tension").Number(report.multipliers.tension);
  json->Key("stationarity").Number(report.multipliers.stationarity);
  json->EndObject();
}

}  // namespace cli
}  // namespace willmore
