// The PIL serial line on the host (include/snarc/pil/link.hpp): poll(2) deadlines on every read.
#include "snarc/pil/link.hpp"

#include <fcntl.h>
#include <poll.h>
#include <sys/socket.h>
#include <sys/stat.h>
#include <sys/un.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstring>
#include <stdexcept>

namespace snarc::pil {
namespace {

std::runtime_error failure(const std::string& path, const char* what) {
  return std::runtime_error("pil: " + path + ": " + what + " (" + std::strerror(errno) + ")");
}

}  // namespace

SerialLink::SerialLink(const std::string& path, int baud) : path_(path) {
  struct stat st {};
  if (::stat(path.c_str(), &st) != 0) throw failure(path, "cannot open the serial port");
  if (S_ISSOCK(st.st_mode)) {
    socket_ = true;
    sockaddr_un addr{};
    addr.sun_family = AF_UNIX;
    if (path.size() >= sizeof addr.sun_path) throw std::runtime_error("pil: " + path + ": socket path too long");
    std::memcpy(addr.sun_path, path.c_str(), path.size() + 1);
    fd_ = ::socket(AF_UNIX, SOCK_STREAM | SOCK_CLOEXEC, 0);
    if (fd_ < 0) throw failure(path, "cannot create a socket");
    if (::connect(fd_, reinterpret_cast<const sockaddr*>(&addr), sizeof addr) != 0) {
      const int e = errno;
      ::close(fd_);
      errno = e;
      throw failure(path, "cannot connect to the socket");
    }
    return;
  }
  fd_ = ::open(path.c_str(), O_RDWR | O_NOCTTY | O_CLOEXEC);
  if (fd_ < 0) throw failure(path, "cannot open the serial port");
  if (!set_tty_raw(fd_, baud)) {
    const int e = errno;
    ::close(fd_);
    errno = e;
    throw failure(path, "not a terminal, or the baud rate is not accepted");
  }
}

SerialLink::~SerialLink() {
  if (fd_ >= 0) ::close(fd_);
}

void SerialLink::write(const std::uint8_t* p, std::size_t n) {
  while (n > 0) {
    const ssize_t w = socket_ ? ::send(fd_, p, n, MSG_NOSIGNAL) : ::write(fd_, p, n);
    if (w < 0 && errno == EINTR) continue;
    if (w <= 0) throw failure(path_, "write failed: the line is closed");
    p += w;
    n -= static_cast<std::size_t>(w);
  }
}

bool SerialLink::read(std::uint8_t& b, int timeout_ms) {
  if (pos_ < have_) {
    b = buf_[pos_++];
    return true;
  }
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::milliseconds(timeout_ms);
  for (;;) {
    const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(deadline - std::chrono::steady_clock::now()).count();
    if (left < 0) return false;
    pollfd pf{fd_, POLLIN, 0};
    const int r = ::poll(&pf, 1, static_cast<int>(left));
    if (r < 0 && errno == EINTR) continue;
    if (r < 0) throw failure(path_, "poll failed");
    if (r == 0) return false;
    const ssize_t n = ::read(fd_, buf_, sizeof buf_);
    if (n < 0 && (errno == EINTR || errno == EAGAIN)) continue;
    if (n < 0) throw failure(path_, "read failed");
    if (n == 0) throw std::runtime_error("pil: " + path_ + ": the other end closed the line");
    have_ = static_cast<std::size_t>(n);
    pos_ = 1;
    b = buf_[0];
    return true;
  }
}

}  // namespace snarc::pil
