// Ctrl-C and `kill` for long commands (docs/robustness.md, "Interrupts").
//
// installInterruptHandlers() makes SIGINT and SIGTERM set a flag instead of ending the process at
// once; the long loops poll interruptRequested() and stop cleanly: they remove their temporary
// folders, say so on stderr and exit with kExitInterrupted (130, the shell's 128 + SIGINT, for
// both signals). A second signal while the first is being handled ends the process at once
// (the default action), for a user who does not want to wait for the clean-up.
//
// Only async-signal-safe work happens in the handler (one store to a sig_atomic_t, restoring the
// default action). Header-only, so that any command (run, sweep) can share one flag.
#pragma once

#include <signal.h>

#include <csignal>
#include <stdexcept>
#include <string>

namespace impnav {

inline constexpr int kExitInterrupted = 130;

namespace detail {
inline volatile std::sig_atomic_t g_interrupt_signal = 0;

extern "C" inline void impnavInterruptHandler(int sig) {
  g_interrupt_signal = sig;
  // The next one of these signals takes its default action (ends the process).
  struct sigaction dfl {};
  dfl.sa_handler = SIG_DFL;
  sigemptyset(&dfl.sa_mask);
  ::sigaction(sig, &dfl, nullptr);
}
}  // namespace detail

// Installs the handlers for SIGINT and SIGTERM (idempotent; re-arms them after a handled signal).
inline void installInterruptHandlers() {
  struct sigaction sa {};
  sa.sa_handler = &detail::impnavInterruptHandler;
  sigemptyset(&sa.sa_mask);
  sa.sa_flags = 0;  // no SA_RESTART: a blocking read or wait returns EINTR and the loop checks
  ::sigaction(SIGINT, &sa, nullptr);
  ::sigaction(SIGTERM, &sa, nullptr);
}

// True once SIGINT or SIGTERM arrived (after installInterruptHandlers()).
inline bool interruptRequested() { return detail::g_interrupt_signal != 0; }

// The signal that arrived (SIGINT, SIGTERM), 0 if none.
inline int interruptSignal() { return detail::g_interrupt_signal; }

// "SIGINT" / "SIGTERM" / "signal N".
inline std::string signalName(int sig) {
  if (sig == SIGINT) return "SIGINT";
  if (sig == SIGTERM) return "SIGTERM";
  return "signal " + std::to_string(sig);
}

// Thrown by the long operations when interruptRequested() (after their clean-up); the CLI's main
// catches it, prints what() and exits with kExitInterrupted.
class Interrupted : public std::runtime_error {
 public:
  explicit Interrupted(const std::string& what) : std::runtime_error(what) {}
};

}  // namespace impnav
