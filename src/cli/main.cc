// The `willmore` program: a thin front end over the library.  It picks the
// command, parses its flags with gflags, and turns every refusal into one
// line on stderr and exit status 1.
#include <gflags/gflags.h>
#include <glog/logging.h>

#include <cstring>
#include <exception>
#include <iostream>
#include <string>
#include <vector>

#include "allocator_tuning.h"
#include "command_registry.h"
#include "common_flags.h"
#include "progress_display.h"

int main(int argc, char** argv) {
  using willmore::cli::Command;
  willmore::RestartWithHugePages(argv);
  willmore::KeepLargeAllocationsOnTheHeap();
  auto is_help = [](const char* arg) {
    return !std::strcmp(arg, "--help") || !std::strcmp(arg, "-h") ||
           !std::strcmp(arg, "-help") || !std::strcmp(arg, "help");
  };
  if (argc < 2 || is_help(argv[1])) {
    std::cout << willmore::cli::ProgramHelp();
    return argc < 2 ? 1 : 0;
  }
  if (!std::strcmp(argv[1], "--version")) {
    std::cout << "willmore 0.1.0\n";
    return 0;
  }
  // The command is the first word that is not a flag, so that flags may
  // come before it too (willmore --flagfile=F denoise): every flag takes
  // the form --name=value, so no flag value stands alone.
  int command_at = 1;
  while (command_at < argc && argv[command_at][0] == '-') ++command_at;
  if (command_at == argc) {
    std::cerr << "willmore: error: no command given (see willmore --help)\n";
    return 1;
  }
  const Command* command = willmore::cli::FindCommand(argv[command_at]);
  if (command == nullptr) {
    std::cerr << "willmore: error: unknown command '" << argv[command_at]
              << "' (see willmore --help)\n";
    return 1;
  }
  for (int i = 1; i < argc; ++i) {
    if (i != command_at && is_help(argv[i])) {
      std::cout << willmore::cli::CommandHelp(*command);
      return 0;
    }
  }
  // Hand gflags everything but the command word.
  std::vector<char*> args;
  args.push_back(argv[0]);
  for (int i = 1; i < argc; ++i) {
    if (i != command_at) args.push_back(argv[i]);
  }
  int num_args = static_cast<int>(args.size());
  char** arg_pointer = args.data();
  gflags::SetUsageMessage("see willmore --help");
  gflags::ParseCommandLineFlags(&num_args, &arg_pointer, /*remove_flags=*/true);
  willmore::cli::InstallLogging(argv[0]);
  try {
    if (num_args > 1) {
      throw willmore::cli::UsageError(std::string("unexpected argument '") +
                                      arg_pointer[1] +
                                      "' (flags take the form --name=value)");
    }
    willmore::cli::CheckFlagfiles(argc, argv);
    willmore::cli::CheckFlagsApply(*command);
    const int status = command->run();
    willmore::cli::StderrDisplay().EndLine();
    return status;
  } catch (const std::exception& error) {
    willmore::cli::StderrDisplay().EndLine();
    std::cerr << "willmore: error: " << error.what() << "\n";
    return 1;
  }
}
