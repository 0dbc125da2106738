// Raw 8N1 at an arbitrary baud rate (250,000 for the Due's console): Linux termios2 with BOTHER.
// Separate from serial_link.cpp because <asm/termbits.h> and <termios.h> cannot be mixed.
#include <asm/termbits.h>
#include <sys/ioctl.h>

#include "snarc/pil/link.hpp"

namespace snarc::pil {

bool set_tty_raw(int fd, int baud) {
  termios2 t{};
  if (::ioctl(fd, TCGETS2, &t) != 0) return false;
  t.c_iflag &= ~static_cast<tcflag_t>(IGNBRK | BRKINT | PARMRK | ISTRIP | INLCR | IGNCR | ICRNL | IXON | IXOFF | IXANY);
  t.c_oflag &= ~static_cast<tcflag_t>(OPOST);
  t.c_lflag &= ~static_cast<tcflag_t>(ECHO | ECHONL | ICANON | ISIG | IEXTEN);
  t.c_cflag &= ~static_cast<tcflag_t>(CSIZE | PARENB | CSTOPB | CRTSCTS | CBAUD);
  t.c_cflag &= ~static_cast<tcflag_t>(CBAUD << IBSHIFT);
  t.c_cflag |= static_cast<tcflag_t>(CS8 | CREAD | CLOCAL | BOTHER | (BOTHER << IBSHIFT));
  t.c_ispeed = t.c_ospeed = static_cast<speed_t>(baud);
  t.c_cc[VMIN] = 0;
  t.c_cc[VTIME] = 0;
  if (::ioctl(fd, TCSETS2, &t) != 0) return false;
  return ::ioctl(fd, TCFLSH, TCIFLUSH) == 0;  // discard what arrived before the run
}

}  // namespace snarc::pil
