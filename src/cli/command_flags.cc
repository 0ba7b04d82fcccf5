#include "command_flags.h"

#include <cstdlib>
#include <iostream>

namespace willmore {
namespace cli {
namespace {

// A function's static, so that registrations from other files' static
// initialisers find it constructed whatever their order.
std::vector<FlagUse>& MutableFlagUses() {
  static std::vector<FlagUse> uses;
  return uses;
}

}  // namespace

const std::vector<FlagUse>& FlagUses() { return MutableFlagUses(); }

const FlagUse* FindFlagUse(const std::string& name) {
  for (const FlagUse& use : FlagUses()) {
    if (use.name == name) return &use;
  }
  return nullptr;
}

FlagUseRegistrar::FlagUseRegistrar(const char* name, unsigned commands,
                                   FlagKind kind) {
  // A programming error, caught by the first run of any test: gflags itself
  // refuses a name defined twice, and a flag no command takes is dead.
  if (commands == 0 || FindFlagUse(name) != nullptr) {
    std::cerr << "willmore: flag --" << name
              << " is registered twice or for no command\n";
    std::abort();
  }
  MutableFlagUses().push_back({name, commands, kind});
}

}  // namespace cli
}  // namespace willmore
