#include "common_flags.h"

#include <glog/logging.h>
#include <sys/stat.h>

#include <algorithm>
#include <cctype>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <sstream>
#include <vector>

#include "command_flags.h"
#include "willmore/mesh_io.h"

WILLMORE_PATH_FLAG(input, "", kEveryCommand,
                   "Input mesh (.obj, .off, .ply or .stl).");
WILLMORE_FLAG(string, boundary, "", kEveryCommand,
              "Boundary convention for meshes with a boundary: 'fixed' (the "
              "default; only interior vertices count) or 'free' (each loop "
              "closed by a vertex at infinity).");
WILLMORE_FLAG(
    string, free_loops, "", kEveryCommand & ~kFillCommand,
    "Mixed boundary: comma-separated 0-based indices of the boundary "
    "loops that are free (closed at infinity); the others are fixed.  "
    "Loops are numbered by their lowest vertex, as `energy` counts them.");
WILLMORE_FLAG(
    bool, repair, false, kEveryCommand,
    "Instead of refusing a broken mesh, drop degenerate, duplicate and "
    "non-manifold faces, orient consistently, and keep the largest "
    "component; the removals are reported on stderr.");
WILLMORE_FLAG(double, singular_sin, willmore::kDefaultSingularSinBeta,
              kEveryCommand,
              "Diamonds with |sin beta| below this have zero gradient; must "
              "lie in (0, 1).");
WILLMORE_FLAG(bool, overwrite, false, kWritingCommands | kEnergyCommand,
              "Allow an output file to replace the input.");

namespace willmore {
namespace cli {

void CheckFlagfiles(int argc, char** argv) {
  auto is_path_flag = [](const std::string& name) {
    const FlagUse* use = FindFlagUse(name);
    return use != nullptr && use->kind == FlagKind::kPath;
  };
  // "--name=value" or "-name=value" -> name, value.
  auto split = [](const std::string& arg, std::string* name,
                  std::string* value) {
    size_t start = arg.rfind("--", 0) == 0 ? 2 : arg.rfind("-", 0) == 0 ? 1 : 0;
    if (start == 0) return false;
    const size_t equals = arg.find('=');
    if (equals == std::string::npos) return false;
    *name = arg.substr(start, equals - start);
    *value = arg.substr(equals + 1);
    return true;
  };
  std::vector<std::string> flagfiles, direct;
  for (int i = 1; i < argc; ++i) {
    std::string name, value;
    if (!split(argv[i], &name, &value)) continue;
    if (name == "flagfile") {
      flagfiles.push_back(value);
    } else {
      direct.push_back(name);
    }
  }
  for (const std::string& flagfile : flagfiles) {
    std::string folder = ".";
    const size_t slash = flagfile.rfind('/');
    if (slash != std::string::npos) folder = flagfile.substr(0, slash);
    if (folder.empty()) folder = "/";
    const size_t last = folder.rfind('/');
    const std::string base =
        last == std::string::npos ? folder : folder.substr(last + 1);
    std::string root = folder;
    if (base == "configs") {
      root = last == std::string::npos ? "." : folder.substr(0, last);
      if (root.empty()) root = "/";
    }
    std::ifstream in(flagfile);
    std::string line;
    int line_number = 0;
    while (std::getline(in, line)) {
      ++line_number;
      while (!line.empty() &&
             std::isspace(static_cast<unsigned char>(line.back()))) {
        line.pop_back();
      }
      size_t first = 0;
      while (first < line.size() &&
             std::isspace(static_cast<unsigned char>(line[first]))) {
        ++first;
      }
      line = line.substr(first);
      if (line.empty() || line[0] == '#') continue;
      // gflags skips unknown flags and bare words in a flagfile without a
      // word; a config must not fail silently.
      const std::string where =
          flagfile + ": line " + std::to_string(line_number) + ": ";
      std::string name, value;
      if (!split(line, &name, &value)) {
        name = line.substr(line.rfind("--", 0) == 0 ? 2 : line[0] == '-');
        if (line[0] != '-' || name.empty()) {
          throw UsageError(where + "expected --flag=value, not '" + line + "'");
        }
      }
      gflags::CommandLineFlagInfo info;
      const bool known =
          gflags::GetCommandLineFlagInfo(name.c_str(), &info) ||
          (name.rfind("no", 0) == 0 &&
           gflags::GetCommandLineFlagInfo(name.substr(2).c_str(), &info) &&
           info.type == "bool");
      if (!known) throw UsageError(where + "unknown flag --" + name);
      if (root == ".") continue;  // already relative to the working folder
      if (!is_path_flag(name)) continue;
      if (value.empty() || value[0] == '/') continue;
      if (std::find(direct.begin(), direct.end(), name) != direct.end())
        continue;
      gflags::SetCommandLineOption(name.c_str(), (root + "/" + value).c_str());
    }
  }
}

TriangleMesh LoadInputMesh(MeshRepairReport* report) {
  if (FLAGS_input.empty()) throw UsageError("--input is required");
  MeshRepairOptions options;
  options.repair = FLAGS_repair;
  TriangleMesh mesh = ReadMesh(FLAGS_input, options, report);
  if (FLAGS_repair) {
    std::cerr << FLAGS_input << ": repair " << report->Summary() << "\n";
  } else {
    if (report->flipped_faces > 0) {
      std::cerr << FLAGS_input << ": re-oriented " << report->flipped_faces
                << " faces to agree with their neighbours\n";
    }
    // Not a line of its own by default: where an orientation is needed the
    // refusal says why in its one line.
    if (report->non_orientable_components > 0) {
      VLOG(1) << FLAGS_input
              << ": cannot be oriented (like a Moebius strip or a Klein "
                 "bottle); W needs no orientation, and each face is kept as "
                 "it came";
    }
  }
  return mesh;
}

void RequireOrientation(const MeshTopology& topology, const std::string& what) {
  if (topology.consistently_oriented) return;
  throw InputError(FLAGS_input + ": " + what +
                   " needs an orientation (normals, an inside), and this mesh "
                   "cannot be oriented");
}

EnergyOptions EnergyOptionsFromFlags() {
  EnergyOptions options;
  if (!FLAGS_boundary.empty() &&
      !ParseBoundaryMode(FLAGS_boundary, &options.boundary)) {
    throw UsageError("--boundary must be 'fixed' or 'free', not '" +
                     FLAGS_boundary + "'");
  }
  if (!(FLAGS_singular_sin > 0 && FLAGS_singular_sin < 1)) {
    throw UsageError("--singular_sin must lie in (0, 1)");
  }
  options.singular_sin_threshold = FLAGS_singular_sin;
  if (!FLAGS_free_loops.empty()) {
    if (!FLAGS_boundary.empty()) {
      throw UsageError("--free_loops and --boundary exclude each other");
    }
    std::stringstream stream(FLAGS_free_loops);
    for (std::string item; std::getline(stream, item, ',');) {
      char* end = nullptr;
      const long loop = std::strtol(item.c_str(), &end, 10);
      if (item.empty() || *end != '\0' || loop < 0 || loop > 1000000) {
        throw UsageError(
            "--free_loops must list loop indices, like 0,2; not '" +
            FLAGS_free_loops + "'");
      }
      if (static_cast<long>(options.free_loops.size()) <= loop) {
        options.free_loops.resize(loop + 1, false);
      }
      options.free_loops[loop] = true;
    }
  }
  return options;
}

void CheckFreeLoops(const EnergyOptions& options, int num_loops) {
  if (static_cast<int>(options.free_loops.size()) > num_loops) {
    throw UsageError("--free_loops names loop " +
                     std::to_string(options.free_loops.size() - 1) + ", but " +
                     FLAGS_input + " has " + std::to_string(num_loops) +
                     " boundary loops");
  }
}

namespace {

bool SameFile(const std::string& a, const std::string& b) {
  struct stat sa, sb;
  if (stat(a.c_str(), &sa) != 0 || stat(b.c_str(), &sb) != 0) return false;
  return sa.st_dev == sb.st_dev && sa.st_ino == sb.st_ino;
}

}  // namespace

void CheckOutputPath(const std::string& flag, const std::string& path) {
  if (!FLAGS_input.empty() && SameFile(FLAGS_input, path) && !FLAGS_overwrite) {
    throw UsageError("--" + flag + "=" + path +
                     " is the input file; pass --overwrite to replace it");
  }
  const size_t slash = path.find_last_of('/');
  const std::string folder =
      slash == std::string::npos ? "." : path.substr(0, slash);
  struct stat info;
  if (stat(folder.empty() ? "/" : folder.c_str(), &info) != 0 ||
      !S_ISDIR(info.st_mode)) {
    throw UsageError("--" + flag + "=" + path + ": the folder '" + folder +
                     "' does not exist");
  }
}

}  // namespace cli
}  // namespace willmore
