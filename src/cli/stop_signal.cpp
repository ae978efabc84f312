// SPDX-License-Identifier: MIT
// The stop request behind stop_signal.hpp: one lock-free flag, set from the signal handler.
#include "stop_signal.hpp"

#include <atomic>
#include <csignal>

namespace seacable::cli {
namespace {

std::atomic<bool> stop_signal{false};
static_assert(std::atomic<bool>::is_always_lock_free, "a signal handler may only touch a lock-free atomic");

extern "C" void on_stop_signal(int) {
  stop_signal.store(true);
}

}  // namespace

void catch_stop_signals() {
  std::signal(SIGTERM, on_stop_signal);
  std::signal(SIGINT, on_stop_signal);
}

bool stop_requested() {
  return stop_signal.load();
}

}  // namespace seacable::cli
