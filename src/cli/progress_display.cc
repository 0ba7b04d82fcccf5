#include "progress_display.h"

#include <gflags/gflags.h>
#include <glog/logging.h>
#include <sys/ioctl.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <iostream>

namespace willmore {
namespace cli {

ProgressDisplay::Mode ProgressDisplay::ModeFor(bool is_terminal,
                                               int verbosity) {
  if (verbosity >= 1) return Mode::kEveryIteration;
  return is_terminal ? Mode::kInPlace : Mode::kEverySecond;
}

ProgressDisplay::ProgressDisplay(Mode mode, std::ostream* out, int width)
    : mode_(mode), out_(out), width_(width < 20 ? 20 : width) {}

std::string ProgressDisplay::Describe(const ProgressUpdate& update) {
  const IterationRecord& r = update.record;
  char text[256];
  std::snprintf(text, sizeof(text),
                "iteration %d: W %.9g, |grad W| %.3g, step %.3g%s, %.3g s, "
                "<= %.3g s left",
                r.iteration, r.W, r.gradient_norm, r.step,
                r.accepted ? "" : " (rejected)", r.wall_time,
                update.seconds_left);
  return text;
}

void ProgressDisplay::Show(const ProgressUpdate& update) {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    const auto now = std::chrono::steady_clock::now();
    const double since =
        std::chrono::duration<double>(now - last_shown_).count();
    bool show = true;
    switch (mode_) {
      case Mode::kInPlace:
        show = !shown_any_ || since >= 0.1;
        break;
      case Mode::kEverySecond:
        show = !shown_any_ || update.record.iteration == 0 || since >= 1;
        break;
      case Mode::kEveryIteration:
        break;
    }
    last_ = update;
    last_is_drawn_ = show;
    if (!show) return;
    shown_any_ = true;
    last_shown_ = now;
    if (mode_ == Mode::kInPlace) {
      DrawInPlace(update);
      return;
    }
  }
  // A log line, outside the lock: it comes back through WriteLogLine.
  LOG(INFO) << Describe(update);
}

void ProgressDisplay::DrawInPlace(const ProgressUpdate& update) {
  std::string text = Describe(update);
  if (static_cast<int>(text.size()) > width_ - 1) text.resize(width_ - 1);
  // Carriage return, erase to the end of the line, the text.
  *out_ << "\r\033[K" << text << std::flush;
  line_open_ = true;
}

void ProgressDisplay::WriteLogLine(const std::string& line) {
  std::lock_guard<std::mutex> lock(mutex_);
  if (line_open_) *out_ << "\r\033[K";
  line_open_ = false;
  *out_ << line << std::flush;
}

void ProgressDisplay::EndLine() {
  ProgressUpdate last;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (!shown_any_ || (last_is_drawn_ && !line_open_)) return;
    if (mode_ == Mode::kInPlace) {
      if (!last_is_drawn_ || !line_open_) DrawInPlace(last_);
      *out_ << "\n" << std::flush;
      line_open_ = false;
      last_is_drawn_ = true;
      return;
    }
    last_is_drawn_ = true;
    last = last_;
  }
  // In a log, where the solve ended, unless its last line said so.
  LOG(INFO) << Describe(last);
}

namespace {

int TerminalWidth() {
  struct winsize size;
  if (ioctl(STDERR_FILENO, TIOCGWINSZ, &size) == 0 && size.ws_col > 0)
    return size.ws_col;
  return 80;
}

bool StderrIsATerminal() {
  const char* term = std::getenv("TERM");
  return isatty(STDERR_FILENO) &&
         !(term != nullptr && !std::strcmp(term, "dumb"));
}

// Every glog line, formatted as glog would, through the display.
class DisplaySink : public google::LogSink {
 public:
  void send(google::LogSeverity severity, const char* /*full_filename*/,
            const char* base_filename, int line,
            const google::LogMessageTime& time, const char* message,
            size_t message_length) override {
    StderrDisplay().WriteLogLine(
        ToString(severity, base_filename, line, time, message, message_length) +
        "\n");
  }
};

}  // namespace

ProgressDisplay& StderrDisplay() {
  static ProgressDisplay display(
      ProgressDisplay::ModeFor(StderrIsATerminal(), FLAGS_v), &std::cerr,
      TerminalWidth());
  return display;
}

std::function<void(const ProgressUpdate&)> ShowProgressOnStderr() {
  return [](const ProgressUpdate& update) { StderrDisplay().Show(update); };
}

void InstallLogging(const char* program) {
  // glog writes nothing itself, neither to stderr nor to files: the sink
  // does, so that its lines and the line in place take turns.
  FLAGS_logtostderr = false;
  FLAGS_alsologtostderr = false;
  FLAGS_stderrthreshold = google::NUM_SEVERITIES;
  google::InitGoogleLogging(program);
  for (int severity = 0; severity < google::NUM_SEVERITIES; ++severity)
    google::SetLogDestination(severity, "");
  static DisplaySink sink;
  google::AddLogSink(&sink);
}

}  // namespace cli
}  // namespace willmore
