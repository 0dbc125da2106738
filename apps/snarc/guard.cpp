// Signal handlers and the standard-output check.
#include "guard.hpp"

#include <signal.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <iostream>

namespace snarc::app {

namespace {

std::atomic<bool> g_stop{false};
std::atomic<int> g_signal{0};
std::atomic<int> g_defer{0};
std::atomic<int> g_second_exits{0};  // live SignalDefer(SecondSignal::Exit)
std::array<char, 1024> g_note{};
std::atomic<std::size_t> g_note_len{0};

// Async-signal-safe: atomics, write(2), _exit(2).
void on_signal(int sig) {
  const bool again = g_stop.exchange(true);
  if (!again) g_signal.store(sig);
  if (g_defer.load() > 0 && !(again && g_second_exits.load() > 0)) return;
  const char* head = again ? (sig == SIGINT ? "snarc: interrupted again by SIGINT, stopped at once; "
                                            : "snarc: interrupted again by SIGTERM, stopped at once; ")
                           : (sig == SIGINT ? "snarc: interrupted by SIGINT; " : "snarc: interrupted by SIGTERM; ");
  ssize_t ignored = ::write(2, head, std::strlen(head));
  const std::size_t n = g_note_len.load();
  if (n > 0) ignored = ::write(2, g_note.data(), n);
  else ignored = ::write(2, "nothing was written\n", 20);
  (void)ignored;
  ::_exit(128 + sig);
}

}  // namespace

void install_signal_guards() {
  struct sigaction sa {};
  sa.sa_handler = on_signal;
  sigemptyset(&sa.sa_mask);
  sa.sa_flags = SA_RESTART;
  sigaction(SIGINT, &sa, nullptr);
  sigaction(SIGTERM, &sa, nullptr);
  struct sigaction ign {};
  ign.sa_handler = SIG_IGN;
  sigemptyset(&ign.sa_mask);
  sigaction(SIGPIPE, &ign, nullptr);
}

const std::atomic<bool>& stop_flag() { return g_stop; }
int stop_signal() { return g_signal.load(); }
const char* signal_name(int sig) { return sig == SIGINT ? "SIGINT" : sig == SIGTERM ? "SIGTERM" : "a signal"; }
int stop_exit_code() { return 128 + (g_signal.load() != 0 ? g_signal.load() : SIGINT); }

void set_interrupt_note(const std::string& note) {
  g_note_len.store(0);
  if (note.empty()) return;
  const std::size_t n = std::min(note.size(), g_note.size() - 2);
  std::memcpy(g_note.data(), note.data(), n);
  g_note[n] = '\n';
  g_note_len.store(n + 1);
}

std::string interrupt_note() {
  const std::size_t n = g_note_len.load();
  return n > 0 ? std::string(g_note.data(), n - 1) : std::string();
}

SignalDefer::SignalDefer(SecondSignal second) : exits_(second == SecondSignal::Exit) {
  if (exits_) g_second_exits.fetch_add(1);
  g_defer.fetch_add(1);
}
SignalDefer::~SignalDefer() {
  g_defer.fetch_sub(1);
  if (exits_) g_second_exits.fetch_sub(1);
}

bool flush_stdout(std::string& why) {
  errno = 0;
  std::cout.flush();
  const bool cpp_ok = !std::cout.fail();
  const int e1 = errno;
  const bool c_ok = std::fflush(stdout) == 0 && std::ferror(stdout) == 0;
  const int e2 = errno;
  if (cpp_ok && c_ok) return true;
  const int e = e2 != 0 ? e2 : e1;
  why = e != 0 ? std::strerror(e) : "write failed";
  return false;
}

}  // namespace snarc::app
