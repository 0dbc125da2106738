// Process-wide guards of the snarc tool: SIGINT/SIGTERM stop at a safe point, SIGPIPE turns
// into a checked write error, and standard output is checked before exit 0. The one signal
// mechanism of the tool: run / compare (a sample boundary), the studies (an item boundary) and
// the tuner (an evaluation boundary) all poll stop_flag() under a SignalDefer.
#pragma once

#include <atomic>
#include <string>

namespace snarc::app {

/// Installs the handlers: SIGPIPE is ignored (a closed pipe becomes a write error that is
/// checked); SIGINT and SIGTERM exit at once with 128 + signal and the interrupt note, unless
/// a SignalDefer is alive, in which case they only set stop_flag() and the code polls it.
void install_signal_guards();

/// Set by SIGINT/SIGTERM while a SignalDefer is alive.
const std::atomic<bool>& stop_flag();
/// The signal that set stop_flag() (0 when none).
int stop_signal();
/// "SIGINT" / "SIGTERM".
const char* signal_name(int sig);
/// The exit code after a deferred stop: 128 + stop_signal() (130 SIGINT, 143 SIGTERM).
int stop_exit_code();

/// The line printed when a signal ends the process at once (what was kept).
void set_interrupt_note(const std::string& note);
/// The note set last ("" when none).
std::string interrupt_note();

/// What a second SIGINT/SIGTERM does while a SignalDefer is alive.
enum class SecondSignal {
  Ignore,  ///< only the flag (the run is about to stop at its next sample anyway)
  Exit,    ///< exit at once with 128 + signal and the interrupt note (long studies, the tuner)
};

/// While alive, SIGINT/SIGTERM only set stop_flag(): the simulation stops at a sample
/// boundary (a study at an item, the tuner after an evaluation) and the output folder is left
/// old-complete or new-complete.
class SignalDefer {
 public:
  explicit SignalDefer(SecondSignal second = SecondSignal::Ignore);
  ~SignalDefer();
  SignalDefer(const SignalDefer&) = delete;
  SignalDefer& operator=(const SignalDefer&) = delete;

 private:
  bool exits_;
};

/// Flushes std::cout and stdout; false (with errno's text in why) when anything written to
/// standard output was lost (full disk, /dev/full, a closed pipe).
bool flush_stdout(std::string& why);

}  // namespace snarc::app
