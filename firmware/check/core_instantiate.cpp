// Explicit use of the core's templates with Scalar = float, N = 2, so the M3 build checks
// the template bodies too, not only the declarations.
#include "snarc/core/controller.hpp"
#include "snarc/core/math.hpp"
#include "snarc/core/status.hpp"
#include "snarc/core/types.hpp"

namespace snarc::fw::check {

using Scalar = SNARC_FW_SCALAR;
constexpr std::size_t N = 2;

// Vector/matrix helpers and scalar maths at the firmware's scalar type.
Scalar use_types(const core::Vec<Scalar, N>& x, const core::Mat<Scalar, N, N>& a) {
  const auto y = core::mul(a, x);
  const auto d = core::diag(core::filled<Scalar, N>(Scalar(2)));
  return core::dot(y, core::mul(d, x)) + core::math::tanh(x[0]) + core::math::exp(x[1]) +
         core::math::sqrt(core::math::abs(x[0]));
}

const char* use_status(core::Status s) { return core::to_string(s); }

}  // namespace snarc::fw::check

// Every member of the controller, at the firmware's scalar type, for N = 2 and ell = 32.
template class snarc::core::Controller<SNARC_FW_SCALAR, 2, 32>;

// The fast variant too (include/snarc/core/fast), for ell = 32.
#include "snarc/core/fast/controller.hpp"
template class snarc::core::fast::Controller<2, 32>;
