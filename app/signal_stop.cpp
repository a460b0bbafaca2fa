#include "signal_stop.hpp"

#include <atomic>
#include <chrono>

namespace stance::app {
namespace {

std::atomic<int> received{0};  // lock-free: safe to store from a handler
static_assert(std::atomic<int>::is_always_lock_free);

extern "C" void onStopSignal(int number) { received.store(number); }

}  // namespace

SignalStop::SignalStop() {
  received.store(0);
  struct sigaction action {};
  action.sa_handler = onStopSignal;
  sigemptyset(&action.sa_mask);
  sigaction(SIGINT, &action, &previousInt_);
  sigaction(SIGTERM, &action, &previousTerm_);
  watcher_ = std::jthread([this](std::stop_token done) {
    while (!done.stop_requested()) {
      if (received.load() != 0) {
        source_.request_stop();
        return;
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
  });
}

SignalStop::~SignalStop() {
  watcher_.request_stop();
  watcher_.join();
  sigaction(SIGINT, &previousInt_, nullptr);
  sigaction(SIGTERM, &previousTerm_, nullptr);
}

int SignalStop::signal() const { return received.load(); }

}  // namespace stance::app
