// The commands of the `willmore` program, their help, and which flags each
// one takes.
#ifndef WILLMORE_CLI_COMMAND_REGISTRY_H_
#define WILLMORE_CLI_COMMAND_REGISTRY_H_

#include <string>
#include <vector>

namespace willmore {
namespace cli {

struct Command {
  std::string name;
  std::string summary;      // one line for `willmore --help`
  std::string usage;        // the synopsis line
  std::string description;  // a paragraph for `willmore NAME --help`
  std::vector<std::string> flags;
  int (*run)();
};

const std::vector<Command>& Commands();
const Command* FindCommand(const std::string& name);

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
