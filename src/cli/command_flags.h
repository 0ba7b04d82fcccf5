// Which commands take each flag, declared with the flag itself.
//
// Every flag of the `willmore` program is defined once, with the commands
// that take it, through WILLMORE_FLAG or WILLMORE_PATH_FLAG (a gflags
// DEFINE_* plus a registration).  A command's --help, its "does not apply"
// check, the report's options object and the flagfile's path resolution all
// read that registration, so no flag name is typed a second time.
#ifndef WILLMORE_CLI_COMMAND_FLAGS_H_
#define WILLMORE_CLI_COMMAND_FLAGS_H_

#include <gflags/gflags.h>

#include <string>
#include <vector>

namespace willmore {
namespace cli {

// One bit per command.
enum CommandBit : unsigned {
  kEnergyCommand = 1u << 0,
  kMinimizeCommand = 1u << 1,
  kFlowCommand = 1u << 2,
  kRestoreCommand = 1u << 3,
  kDenoiseCommand = 1u << 4,
  kFillCommand = 1u << 5,
  kCompareCommand = 1u << 6,
};

// The families the flags are shared by.
inline constexpr unsigned kEveryCommand =
    kEnergyCommand | kMinimizeCommand | kFlowCommand | kRestoreCommand |
    kDenoiseCommand | kFillCommand | kCompareCommand;
// The commands that write a mesh.
inline constexpr unsigned kWritingCommands = kMinimizeCommand | kFlowCommand |
                                             kRestoreCommand | kDenoiseCommand |
                                             kFillCommand;
// The commands that run one of the solvers of minimizer.h.
inline constexpr unsigned kSolvingCommands =
    kMinimizeCommand | kFlowCommand | kRestoreCommand | kFillCommand;
// The commands that take a selection of free vertices (--free_*).
inline constexpr unsigned kSelectingCommands =
    kRestoreCommand | kDenoiseCommand | kCompareCommand;

// A path flag given in a flagfile resolves against the project root
// (CheckFlagfiles); a value flag is taken as written.
enum class FlagKind { kValue, kPath };

struct FlagUse {
  std::string name;
  unsigned commands;  // CommandBit values
  FlagKind kind;
};

// Every registered flag, in the order of registration.
const std::vector<FlagUse>& FlagUses();
// The registration of `name`, or nullptr for a flag that is not ours (the
// ones of gflags and glog).
const FlagUse* FindFlagUse(const std::string& name);

// Registers a flag at static initialisation; use the macros below.
class FlagUseRegistrar {
 public:
  FlagUseRegistrar(const char* name, unsigned commands, FlagKind kind);
};

}  // namespace cli
}  // namespace willmore

// WILLMORE_FLAG(string|bool|int32|double, name, default, commands, help),
// at file scope; `commands` ORs CommandBit values and the families above,
// named without their namespace.
#define WILLMORE_FLAG(type, name, value, commands, help) \
  DEFINE_##type(name, value, help);                      \
  WILLMORE_REGISTER_FLAG_USE(name, commands, kValue)

// A string flag holding a file or folder path.
#define WILLMORE_PATH_FLAG(name, value, commands, help) \
  DEFINE_string(name, value, help);                     \
  WILLMORE_REGISTER_FLAG_USE(name, commands, kPath)

// Whether the flag was given (on the command line or in a flagfile), for
// options whose library default differs from the flag's.
#define WILLMORE_FLAG_GIVEN(name) \
  ((void)FLAGS_##name, !::gflags::GetCommandLineFlagInfoOrDie(#name).is_default)

#define WILLMORE_REGISTER_FLAG_USE(name, commands, kind)                    \
  [[maybe_unused]] static const ::willmore::cli::FlagUseRegistrar           \
      willmore_flag_use_##name(                                             \
          #name,                                                            \
          [] {                                                              \
            using namespace ::willmore::cli; /* NOLINT(build/namespaces) */ \
            return static_cast<unsigned>(commands);                         \
          }(),                                                              \
          ::willmore::cli::FlagKind::kind)

#endif  // WILLMORE_CLI_COMMAND_FLAGS_H_
