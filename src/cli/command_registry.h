// The commands of the `willmore` program and their help.  Which flags each
// one takes is declared with the flags (command_flags.h).
#ifndef WILLMORE_CLI_COMMAND_REGISTRY_H_
#define WILLMORE_CLI_COMMAND_REGISTRY_H_

#include <string>
#include <vector>

#include "command_flags.h"

namespace willmore {
namespace cli {

struct Command {
  std::string name;
  unsigned bit;             // its CommandBit: the flags naming it apply
  std::string summary;      // one line for `willmore --help`
  std::string usage;        // the synopsis line
  std::string description;  // a paragraph for `willmore NAME --help`
  int (*run)();
};

const std::vector<Command>& Commands();
const Command* FindCommand(const std::string& name);

// The names of the flags the command takes (command_flags.h).
std::vector<std::string> FlagsOf(const Command& command);

std::string ProgramHelp();
// The command's help, with each flag's description and default from gflags.
std::string CommandHelp(const Command& command);

// Throws UsageError if a flag that `command` does not take was set.
void CheckFlagsApply(const Command& command);

// The commands themselves.
int RunEnergyCommand();
int RunMinimizeCommand();
int RunFlowCommand();
int RunRestoreCommand();
int RunDenoiseCommand();
int RunFillCommand();
int RunCompareCommand();

}  // namespace cli
}  // namespace willmore

#endif  // WILLMORE_CLI_COMMAND_REGISTRY_H_
