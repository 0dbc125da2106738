// The host's end of the PIL serial line: a tty (a USB serial device such as /dev/ttyACM0, or a
// pty) set raw at a baud rate, or a Unix-domain socket (QEMU's `-serial unix:PATH,server=on`).
// Every read has a deadline. Errors are exceptions (std::runtime_error) naming the path.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>

namespace snarc::pil {

class SerialLink {
 public:
  /// Opens `path`: a socket is connected, anything else is opened as a terminal and set raw
  /// 8N1 at `baud` (ignored by ptys). Pending input is discarded. Throws std::runtime_error.
  SerialLink(const std::string& path, int baud);
  ~SerialLink();
  SerialLink(const SerialLink&) = delete;
  SerialLink& operator=(const SerialLink&) = delete;

  /// Writes all `n` bytes. Throws std::runtime_error when the line is closed or fails.
  void write(const std::uint8_t* p, std::size_t n);

  /// One byte in `b`: true; false when none arrived within `timeout_ms`. Throws
  /// std::runtime_error when the other end closed the line.
  bool read(std::uint8_t& b, int timeout_ms);

  /// "socket" or "tty".
  const char* kind() const { return socket_ ? "socket" : "tty"; }

 private:
  int fd_ = -1;
  bool socket_ = false;
  std::string path_;
  std::uint8_t buf_[256] = {};
  std::size_t have_ = 0, pos_ = 0;
};

/// Sets `fd` (a terminal) raw 8N1 at `baud` (any rate the driver accepts, e.g. 250000); false
/// on failure (errno set). Linux termios2 (serial_baud.cpp).
bool set_tty_raw(int fd, int baud);

}  // namespace snarc::pil
