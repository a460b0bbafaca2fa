#pragma once
// SIGINT and SIGTERM as a stop request: while a SignalStop lives, either signal asks
// its stop source to stop (the planner's PlanControl::stop, planMotion's stop) instead
// of killing the process, so that a search interrupted from the terminal or by a
// supervisor ends cleanly and writes nothing half-made. The handler only stores the
// signal (async-signal-safe); a watcher thread turns it into the request within
// 10 ms. The previous handlers come back on destruction.
#include <csignal>
#include <stop_token>
#include <thread>

namespace stance::app {

class SignalStop {
 public:
  SignalStop();
  ~SignalStop();
  SignalStop(const SignalStop&) = delete;
  SignalStop& operator=(const SignalStop&) = delete;

  std::stop_token token() const { return source_.get_token(); }
  // The signal received (SIGINT, SIGTERM), or 0.
  int signal() const;

 private:
  std::stop_source source_;
  struct sigaction previousInt_ {}, previousTerm_ {};
  std::jthread watcher_;
};

}  // namespace stance::app
