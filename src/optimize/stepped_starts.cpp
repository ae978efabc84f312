// SPDX-License-Identifier: MIT
// Threads that take turns: only the start whose turn it is runs; it hands the turn back when it asks for
// a point or ends.
#include "stepped_starts.hpp"

#include <exception>

namespace seacable::optimize::detail {

SteppedStarts::SteppedStarts(std::vector<Optimise> starts)
    : optimise_(std::move(starts)), slots_(optimise_.size()) {
  for (std::size_t k = 0; k < optimise_.size(); ++k)
    threads_.emplace_back([this, k] { body(k, optimise_[k]); });
}

SteppedStarts::~SteppedStarts() {
  // Every start still waiting is told to stop, so that its thread ends before the slots go.
  for (;;) {
    bool waiting = false;
    for (auto& s : slots_)
      if (s.state == State::waiting || s.state == State::idle) {
        s.answer.stop = true;
        waiting = true;
      }
    if (!waiting) break;
    (void)step();
  }
  for (auto& t : threads_)
    t.join();
}

void SteppedStarts::body(std::size_t k, const Optimise& optimise) {
  Slot& slot = slots_[k];
  {
    std::unique_lock lock(mutex_);
    changed_.wait(lock, [&] { return turn_ == k; });
  }
  const Ask ask = [&](const std::vector<double>& x) {
    std::unique_lock lock(mutex_);
    slot.x = x;
    slot.state = State::waiting;
    turn_ = nobody;
    changed_.notify_all();
    changed_.wait(lock, [&] { return turn_ == k; });
    return slot.answer;
  };
  std::string outcome;
  if (!slot.answer.stop) {
    try {
      outcome = optimise(ask);
    } catch (const std::exception& e) {
      outcome = e.what();
    }
  } else {
    outcome = "FORCED_STOP";
  }
  std::unique_lock lock(mutex_);
  slot.outcome = std::move(outcome);
  slot.state = State::done;
  turn_ = nobody;
  changed_.notify_all();
}

std::vector<std::size_t> SteppedStarts::step() {
  std::vector<std::size_t> waiting;
  for (std::size_t k = 0; k < slots_.size(); ++k) {
    std::unique_lock lock(mutex_);
    if (slots_[k].state == State::done) continue;
    slots_[k].state = State::running;
    turn_ = k;
    changed_.notify_all();
    changed_.wait(lock, [&] { return turn_ == nobody; });
    if (slots_[k].state == State::waiting) waiting.push_back(k);
  }
  return waiting;
}

}  // namespace seacable::optimize::detail
