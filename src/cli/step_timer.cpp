#include "step_timer.h"

#include "cli_errors.h"
#include "text_format.h"

#include <cmath>
#include <condition_variable>
#include <cstdio>
#include <cstdlib>
#include <mutex>
#include <thread>
#include <unistd.h>

namespace meshq {
namespace cli {

std::string formatDuration(double seconds) {
  char text[32];
  if (seconds < 1.) {
    std::snprintf(text, sizeof text, "%.1f ms", seconds * 1e3);
  } else {
    std::snprintf(text, sizeof text, "%.2f s", seconds);
  }
  return text;
}

// A watcher thread: silent for `delay` seconds, then "meshq: <label> ... 2.5 s" rewritten in place
// four times a second; on completion the line is finished with the final time.
class StepTimer::ProgressLine {
public:
  ProgressLine(const std::string& label_, double delay_)
      : label(label_), delay(delay_), watcher([this]() { watch(); }) {}
  ~ProgressLine() {
    {
      std::lock_guard<std::mutex> lock(mutex);
      finished = true;
    }
    wake.notify_all();
    watcher.join();
  }

private:
  void watch() {
    auto start = std::chrono::steady_clock::now();
    auto elapsed = [start]() {
      return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    };
    auto done = [this, &elapsed]() {
      std::fprintf(stderr, "\rmeshq: %s ... done in %.1f s\033[K\n", label.c_str(), elapsed());
      std::fflush(stderr);
    };
    std::unique_lock<std::mutex> lock(mutex);
    if (wake.wait_for(lock, std::chrono::duration<double>(delay), [this]() { return finished; })) {
      if (elapsed() >= delay) done(); // finished within the delay: a line only for a zero delay
      return;
    }
    for (;;) {
      std::fprintf(stderr, "\rmeshq: %s ... %.1f s\033[K", label.c_str(), elapsed());
      std::fflush(stderr);
      if (wake.wait_for(lock, std::chrono::milliseconds(250), [this]() { return finished; })) {
        done();
        return;
      }
    }
  }

  std::string label;
  double delay;
  std::mutex mutex;
  std::condition_variable wake;
  bool finished = false;
  std::thread watcher; // last: starts after the members it uses exist
};

namespace {

// MESHQ_PROGRESS_DELAY: a number of seconds >= 0 (surrounding blanks allowed); unset or empty
// means 1 s. Anything else is refused rather than silently replaced by the default.
double progressDelayFromEnvironment() {
  const char* text = std::getenv("MESHQ_PROGRESS_DELAY");
  if (!text || std::string(text).find_first_not_of(" \t") == std::string::npos) return 1.;
  char* end = nullptr;
  double seconds = std::strtod(text, &end);
  while (end != text && (*end == ' ' || *end == '\t')) end++;
  if (end == text || *end != '\0' || !(seconds >= 0.) || !std::isfinite(seconds)) {
    throw UsageError("MESHQ_PROGRESS_DELAY='" + singleLine(text) +
                     "': expected a number of seconds >= 0 before a step's progress line appears, e.g. 0.5");
  }
  return seconds;
}

} // namespace

StepTimer::StepTimer(bool showProgress)
    : progressEnabled(showProgress && isatty(STDERR_FILENO)), progressDelay(progressDelayFromEnvironment()) {}

StepTimer::Scope::Scope(StepTimer& timer_, const std::string& label_)
    : timer(timer_), label(label_), start(std::chrono::steady_clock::now()),
      progress(timer_.progressEnabled ? std::make_unique<ProgressLine>(label_, timer_.progressDelay) : nullptr) {}

StepTimer::Scope::~Scope() {
  progress.reset(); // finishes the progress line first
  double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  timer.recorded.emplace_back(label, seconds);
}

} // namespace cli
} // namespace meshq
