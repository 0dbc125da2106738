// Line formatting: integers by repeated division, fixed point by scaling and rounding.
#include "line.hpp"

#include "platform.hpp"

namespace snarc::fw {

// One character; silently truncates at the capacity.
void Line::put(char c) {
  if (len_ < kCapacity) buf_[len_++] = c;
}

Line& Line::str(const char* text) {
  while (*text != '\0') put(*text++);
  return *this;
}

// Decimal digits, least significant first, then reversed into the buffer.
Line& Line::num(std::int64_t value) {
  std::uint64_t mag = value < 0 ? 0u - static_cast<std::uint64_t>(value) : static_cast<std::uint64_t>(value);
  if (value < 0) put('-');
  char digits[20];
  int n = 0;
  do {
    digits[n++] = static_cast<char>('0' + static_cast<int>(mag % 10u));
    mag /= 10u;
  } while (mag != 0u);
  while (n > 0) put(digits[--n]);
  return *this;
}

// Scaled to an integer with rounding; non-finite values print as "nan"/"inf".
Line& Line::fixed(double value, int decimals) {
  if (value != value) return str("nan");
  if (value > 9.0e15 || value < -9.0e15) return str(value < 0.0 ? "-inf" : "inf");
  std::uint64_t scale = 1;
  for (int i = 0; i < decimals; ++i) scale *= 10u;
  const bool negative = value < 0.0;
  const double mag = (negative ? -value : value) * static_cast<double>(scale) + 0.5;
  const auto scaled = static_cast<std::uint64_t>(mag);
  if (negative && scaled != 0u) put('-');
  num(static_cast<std::int64_t>(scaled / scale));
  if (decimals > 0) {
    put('.');
    std::uint64_t frac = scaled % scale;
    for (std::uint64_t div = scale / 10u; div > 0u; div /= 10u) {
      put(static_cast<char>('0' + static_cast<int>(frac / div)));
      frac %= div;
    }
  }
  return *this;
}

// Terminate, write, reset.
void Line::emit() {
  buf_[len_] = '\n';
  buf_[len_ + 1] = '\0';
  platform::write(buf_);
  len_ = 0;
}

}  // namespace snarc::fw
