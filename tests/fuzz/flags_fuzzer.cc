// libFuzzer target: flagfile contents and selection files.
//
// The input is read as a flagfile (gflags parses it; our checks then judge
// the values, as every command does before any work) and as a selection
// index list.  Every outcome must be accepted values or a UsageError or
// InputError: no crash.
#include <gflags/gflags.h>

#include <cstdint>
#include <cstdlib>
#include <fstream>
#include <string>

#include "../../src/cli/common_flags.h"
#include "../../src/cli/solve_flags.h"
#include "willmore/polygon_soup.h"
#include "willmore/vertex_selection.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  using namespace willmore;
  try {
    ParseIndexList("fuzz.txt", text);
  } catch (const InputError&) {
  }
  // The same text as a flagfile, through the line-by-line check every
  // command runs on its flagfiles (it judges each line's flag and value and
  // acts on none, so gflags' own flags may appear here too).
  {
    static const std::string path = [] {
      char folder[] = "/tmp/willmore-flags-fuzz-XXXXXX";
      if (mkdtemp(folder) == nullptr) std::abort();
      return std::string(folder) + "/fuzz.flags";
    }();
    {
      std::ofstream out(path, std::ios::binary | std::ios::trunc);
      out << text;
    }
    gflags::FlagSaver saver;
    std::string argument = "--flagfile=" + path;
    char program[] = "fuzz";
    char* argv[] = {program, argument.data(), nullptr};
    try {
      cli::CheckFlagfiles(2, argv);
    } catch (const cli::UsageError&) {
    } catch (const InputError&) {
    }
  }
  // gflags acts on its own flags (--help*, --version, --flagfile,
  // --fromenv, ...) by printing, reading other files or exiting the
  // process: gflags' behaviour, not the checks fuzzed here.
  for (const char* builtin : {"help", "version", "flagfile", "fromenv"}) {
    if (text.find(builtin) != std::string::npos) return 0;
  }
  gflags::FlagSaver saver;  // restores every flag afterwards
  gflags::ReadFlagsFromString(text, "fuzz", /*errors_are_fatal=*/false);
  try {
    cli::EnergyOptionsFromFlags();
    cli::SolverOptionsFromFlags("lm");
    cli::StoppingRulesFromFlags(FLAGS_max_iterations);
  } catch (const cli::UsageError&) {
  }
  return 0;
}
