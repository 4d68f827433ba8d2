#pragma once
// Runs the steps of a command, records how long each took, and — when stderr is a terminal and the
// tool is not --quiet — shows a progress line for any step that runs longer than a second (the
// delay can be changed with the environment variable MESHQ_PROGRESS_DELAY, in seconds).

#include <chrono>
#include <memory>
#include <string>
#include <utility>
#include <vector>

namespace meshq {
namespace cli {

class StepTimer {
public:
  explicit StepTimer(bool showProgress);

  // Runs `work`, timing it under `label`; returns what it returns. Exceptions pass through (the
  // step is still recorded).
  template <typename Work>
  auto run(const std::string& label, Work&& work) -> decltype(work());

  // (label, seconds) of every step so far, in order.
  const std::vector<std::pair<std::string, double>>& steps() const { return recorded; }

private:
  class ProgressLine;
  bool progressEnabled;
  double progressDelay; // seconds
  std::vector<std::pair<std::string, double>> recorded;

  struct Scope {
    Scope(StepTimer& timer, const std::string& label);
    ~Scope();
    StepTimer& timer;
    std::string label;
    std::chrono::steady_clock::time_point start;
    std::unique_ptr<ProgressLine> progress;
  };
};

// "12.3 ms", "4.56 s".
std::string formatDuration(double seconds);

template <typename Work>
auto StepTimer::run(const std::string& label, Work&& work) -> decltype(work()) {
  Scope scope(*this, label);
  return work();
}

} // namespace cli
} // namespace meshq
