// DcMotorParams validation.
#include "snarc/plant/dc_motor.hpp"

#include <cmath>

namespace snarc::plant {

namespace {
bool finite_nonneg(double v) { return std::isfinite(v) && v >= 0.0; }
bool finite_pos(double v) { return std::isfinite(v) && v > 0.0; }
}  // namespace

// Check every field, first failure wins.
Validation DcMotorParams::validate() const {
  if (!finite_nonneg(Kt)) return invalid("Kt");
  if (!finite_nonneg(Kb)) return invalid("Kb");
  if (!finite_pos(R)) return invalid("R");
  if (!finite_nonneg(Lm)) return invalid("Lm");
  if (!(std::isfinite(n) && n >= 1.0)) return invalid("n");
  if (!(std::isfinite(eta) && eta > 0.0 && eta <= 1.0)) return invalid("eta");
  if (!finite_nonneg(Jm)) return invalid("Jm");
  if (!finite_nonneg(bm)) return invalid("bm");
  if (!finite_pos(u_max)) return invalid("u_max");
  return {};
}

}  // namespace snarc::plant
