// The command line's front end as units: the flag registration
// (command_flags.h), the help and "does not apply" check derived from it
// (command_registry.h), and the progress display (progress_display.h).
#include <gflags/gflags.h>
#include <gtest/gtest.h>

#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "cli/command_flags.h"
#include "cli/command_registry.h"
#include "cli/common_flags.h"
#include "cli/progress_display.h"

namespace willmore {
namespace cli {
namespace {

TEST(CommandFlagsTest, EveryFlagOfTheFrontEndIsRegisteredOnce) {
  // A flag defined with a bare DEFINE_* would escape the help and the
  // "does not apply" check; gflags knows where each was defined.
  std::vector<gflags::CommandLineFlagInfo> all;
  gflags::GetAllFlags(&all);
  int ours = 0;
  for (const gflags::CommandLineFlagInfo& info : all) {
    if (info.filename.find("src/cli/") == std::string::npos) continue;
    ++ours;
    const FlagUse* use = FindFlagUse(info.name);
    ASSERT_NE(use, nullptr)
        << "--" << info.name << " in " << info.filename << " is not registered";
    EXPECT_NE(use->commands, 0u) << info.name;
    EXPECT_EQ(use->commands & ~kEveryCommand, 0u) << info.name;
  }
  EXPECT_GT(ours, 50);
  EXPECT_EQ(ours, static_cast<int>(FlagUses().size()));
  std::set<std::string> names;
  for (const FlagUse& use : FlagUses()) {
    EXPECT_TRUE(names.insert(use.name).second) << use.name;
  }
}

TEST(CommandFlagsTest, EachCommandTakesWhatItsDeclarationsSay) {
  auto takes = [](const std::string& command, const std::string& flag) {
    const std::vector<std::string> flags = FlagsOf(*FindCommand(command));
    return std::find(flags.begin(), flags.end(), flag) != flags.end();
  };
  for (const Command& command : Commands()) {
    EXPECT_TRUE(takes(command.name, "input")) << command.name;
    EXPECT_TRUE(takes(command.name, "repair")) << command.name;
  }
  EXPECT_TRUE(takes("flow", "dt"));
  EXPECT_FALSE(takes("minimize", "dt"));
  EXPECT_TRUE(takes("denoise", "free_sphere"));
  EXPECT_FALSE(takes("fill", "free_sphere"));
  EXPECT_FALSE(takes("energy", "output"));
  EXPECT_TRUE(takes("fill", "holes"));
  EXPECT_FALSE(takes("restore", "holes"));
  // Every command's own flags come before those it shares.
  const std::vector<std::string> fill = FlagsOf(*FindCommand("fill"));
  bool shared_seen = false;
  for (const std::string& name : fill) {
    const bool shared = FindFlagUse(name)->commands != kFillCommand;
    EXPECT_FALSE(shared_seen && !shared) << name << " after a shared flag";
    shared_seen = shared_seen || shared;
  }
  // Path flags, and only they, resolve against a flagfile's project root.
  EXPECT_EQ(FindFlagUse("input")->kind, FlagKind::kPath);
  EXPECT_EQ(FindFlagUse("checkpoint")->kind, FlagKind::kPath);
  EXPECT_EQ(FindFlagUse("free_sphere")->kind, FlagKind::kValue);
  EXPECT_EQ(FindFlagUse("v"), nullptr);  // glog's, not ours
}

TEST(CommandFlagsTest, AFlagOfAnotherCommandDoesNotApply) {
  gflags::FlagSaver saver;
  const Command& minimize = *FindCommand("minimize");
  EXPECT_NO_THROW(CheckFlagsApply(minimize));
  ASSERT_FALSE(gflags::SetCommandLineOption("dt", "0.5").empty());
  try {
    CheckFlagsApply(minimize);
    ADD_FAILURE() << "--dt was taken by minimize";
  } catch (const UsageError& error) {
    EXPECT_STREQ(error.what(),
                 "--dt does not apply to 'willmore minimize' (see willmore "
                 "minimize --help)");
  }
  EXPECT_NO_THROW(CheckFlagsApply(*FindCommand("flow")));
  // glog's flags apply everywhere.
  ASSERT_FALSE(gflags::SetCommandLineOption("v", "1").empty());
  EXPECT_NO_THROW(CheckFlagsApply(*FindCommand("flow")));
}

TEST(CommandRegistryTest, HelpShowsDefaultsAsTypedAndWraps) {
  const std::string help = CommandHelp(*FindCommand("fill"));
  EXPECT_NE(help.find("--border_area (double, default '0.4')"),
            std::string::npos)
      << help;
  EXPECT_NE(help.find("shared with other commands:"), std::string::npos);
  std::istringstream lines(help);
  bool in_flags = false;
  for (std::string line; std::getline(lines, line);) {
    if (line == "flags:") in_flags = true;
    if (in_flags && line.rfind("      ", 0) == 0) {
      EXPECT_LE(line.size(), 80u) << line;
    }
  }
}

ProgressUpdate Update(int iteration, double W) {
  ProgressUpdate update;
  update.record.iteration = iteration;
  update.record.W = W;
  update.record.gradient_norm = 0.5;
  update.record.step = 1;
  return update;
}

TEST(ProgressDisplayTest, ModeFollowsTheReader) {
  using Mode = ProgressDisplay::Mode;
  EXPECT_EQ(ProgressDisplay::ModeFor(true, 0), Mode::kInPlace);
  EXPECT_EQ(ProgressDisplay::ModeFor(false, 0), Mode::kEverySecond);
  EXPECT_EQ(ProgressDisplay::ModeFor(true, 1), Mode::kEveryIteration);
  EXPECT_EQ(ProgressDisplay::ModeFor(false, 2), Mode::kEveryIteration);
}

TEST(ProgressDisplayTest, OneLineInPlaceEndedWithTheLastState) {
  std::ostringstream out;
  ProgressDisplay display(ProgressDisplay::Mode::kInPlace, &out, 60);
  display.Show(Update(0, 4));
  // Within a tenth of a second of the first: not drawn.
  for (int i = 1; i <= 50; ++i) display.Show(Update(i, 4 - 0.01 * i));
  const std::string drawn = out.str();
  EXPECT_EQ(drawn.rfind("\r\033[Kiteration 0: W 4,", 0), 0u) << drawn;
  EXPECT_EQ(drawn.find('\n'), std::string::npos);
  EXPECT_EQ(drawn.find("iteration 50"), std::string::npos);
  // The end brings the line up to date and ends it.
  display.EndLine();
  const std::string ended = out.str();
  EXPECT_NE(ended.find("\r\033[Kiteration 50: W 3.5,"), std::string::npos)
      << ended;
  EXPECT_EQ(ended.back(), '\n');
  // No line is wider than the terminal, so the carriage return works.
  std::istringstream parts(ended);
  for (std::string part; std::getline(parts, part, '\r');) {
    EXPECT_LE(part.size(), 60u + 3) << part;  // "\033[K" and the text
  }
  display.EndLine();  // a second end adds nothing
  EXPECT_EQ(out.str(), ended);
}

TEST(ProgressDisplayTest, ALogLineReplacesTheLineInPlace) {
  std::ostringstream out;
  ProgressDisplay display(ProgressDisplay::Mode::kInPlace, &out);
  display.Show(Update(0, 1));
  display.WriteLogLine("I1217 a log line\n");
  EXPECT_EQ(out.str(), "\r\033[K" + ProgressDisplay::Describe(Update(0, 1)) +
                           "\r\033[KI1217 a log line\n");
  // With no line in place, a log line is written as it is.
  std::ostringstream plain;
  ProgressDisplay log(ProgressDisplay::Mode::kEverySecond, &plain);
  log.WriteLogLine("I1217 a log line\n");
  EXPECT_EQ(plain.str(), "I1217 a log line\n");
}

TEST(ProgressDisplayTest, DescribeNamesTheRejectedStepAndTheTimeLeft) {
  ProgressUpdate update = Update(7, 0.25);
  update.record.accepted = false;
  update.record.wall_time = 0.5;
  update.seconds_left = 6.5;
  EXPECT_EQ(ProgressDisplay::Describe(update),
            "iteration 7: W 0.25, |grad W| 0.5, step 1 (rejected), 0.5 s, "
            "<= 6.5 s left");
}

}  // namespace
}  // namespace cli
}  // namespace willmore
