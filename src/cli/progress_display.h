// How the `willmore` program shows a solve's progress and its log lines.
//
// A short solve must not flood its reader (a 0.3 s fill once printed 200
// lines), and a long one must say where it is.  On a terminal, one line is
// rewritten in place: iteration, W, |grad W| and the time left.  In a log or
// a pipe, a line a second (and the first iteration of each solve).  With
// glog's -v=1 or more, every iteration.  glog's own lines go through the
// same display, so that they never land in the middle of the line in
// place.
#ifndef WILLMORE_CLI_PROGRESS_DISPLAY_H_
#define WILLMORE_CLI_PROGRESS_DISPLAY_H_

#include <chrono>
#include <functional>
#include <mutex>
#include <ostream>
#include <string>

#include "willmore/solve_summary.h"

namespace willmore {
namespace cli {

class ProgressDisplay {
 public:
  enum class Mode {
    kInPlace,         // a terminal: one line, rewritten
    kEverySecond,     // a log or a pipe: a line a second
    kEveryIteration,  // asked for with -v
  };
  static Mode ModeFor(bool is_terminal, int verbosity);

  // Writes to `out` (not owned); `width` bounds the line in place, which
  // must not wrap for the carriage return to reach its start.
  ProgressDisplay(Mode mode, std::ostream* out, int width = 80);

  // Shows `update` if its mode says so now.
  void Show(const ProgressUpdate& update);
  // Writes one log line (with its newline), above the line in place.
  void WriteLogLine(const std::string& line);
  // Leaves the line in place, brought up to date, on a line of its own, so
  // that what follows starts on a fresh one.
  void EndLine();

  // "iteration 12: W 0.25, |grad W| 3.1e-05, step 1, 0.4 s, <= 2 s left",
  // with "(rejected)" after the step for a rejected one; the time left is
  // what the remaining iterations would take at the pace so far.
  static std::string Describe(const ProgressUpdate& update);

 private:
  void DrawInPlace(const ProgressUpdate& update);  // with mutex_ held

  const Mode mode_;
  std::ostream* const out_;
  const int width_;
  std::mutex mutex_;
  std::chrono::steady_clock::time_point last_shown_;
  bool shown_any_ = false;
  bool line_open_ = false;  // the line in place is on screen, unended
  bool last_is_drawn_ = true;
  ProgressUpdate last_;
};

// The program's display on stderr, in the mode its stderr and -v call for;
// InstallLogging sends glog's lines through it.
ProgressDisplay& StderrDisplay();
// A StoppingRules::on_progress that shows on StderrDisplay().
std::function<void(const ProgressUpdate&)> ShowProgressOnStderr();
// Starts glog with its lines written through StderrDisplay(), and no log
// files.
void InstallLogging(const char* program);

}  // namespace cli
}  // namespace willmore

#endif  // WILLMORE_CLI_PROGRESS_DISPLAY_H_
