// SPDX-License-Identifier: MIT
// NLopt asks for one point at a time from inside its own loop. Each start's NLopt runs in its own thread
// and blocks in its objective until the caller has evaluated the point; the caller steps the threads one
// at a time, in start order, so the NLopt code of the starts never runs at once (its random numbers and
// the order of the points are then the same on every run and every rank), and collects the points they
// wait on into one batch (private to optimize).
#pragma once

#include <condition_variable>
#include <cstdint>
#include <functional>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

namespace seacable::optimize::detail {

/// What the optimiser is told about a point: objective (minimised) and constraints (<= 0 holds).
struct Answer {
  double objective = 0.0;
  std::vector<double> constraints;
  bool stop = false;  ///< end the optimisation (a signal): NLopt is forced to stop
};

/// One start: runs `optimise` in a thread; `optimise` calls `ask` for every point it wants.
using Ask = std::function<Answer(const std::vector<double>& x)>;
using Optimise = std::function<std::string(const Ask& ask)>;  ///< returns NLopt's outcome

class SteppedStarts {
 public:
  explicit SteppedStarts(std::vector<Optimise> starts);
  SteppedStarts(const SteppedStarts&) = delete;
  SteppedStarts& operator=(const SteppedStarts&) = delete;
  ~SteppedStarts();

  /// Lets every start that is waiting on an answer (or not started) run, one after the other, until it
  /// asks again or ends. Returns the starts now waiting, in order, with their points.
  std::vector<std::size_t> step();
  [[nodiscard]] const std::vector<double>& point(std::size_t start) const { return slots_[start].x; }
  void answer(std::size_t start, Answer a) { slots_[start].answer = std::move(a); }
  [[nodiscard]] const std::string& outcome(std::size_t start) const { return slots_[start].outcome; }

 private:
  enum class State { idle, running, waiting, done };
  struct Slot {
    State state = State::idle;
    std::vector<double> x;
    Answer answer;
    std::string outcome;
  };
  void body(std::size_t k, const Optimise& optimise);

  std::vector<Optimise> optimise_;
  std::vector<Slot> slots_;
  std::vector<std::thread> threads_;
  std::mutex mutex_;
  std::condition_variable changed_;
  static constexpr std::size_t nobody = static_cast<std::size_t>(-1);
  std::size_t turn_ = nobody;  ///< the start allowed to run
};

}  // namespace seacable::optimize::detail
