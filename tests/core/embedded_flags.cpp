// Compiled with -fno-exceptions -fno-rtti -Wdouble-promotion -Werror (see CMakeLists.txt): proof
// that the core builds under the embedded flags, in float and in double, the reference and the
// vectorised step (vector_step.hpp). Runs a few steps.
#include "snarc/core/snarc.hpp"
#include "snarc/core/vector_step.hpp"

namespace {
template <class Scalar, template <class, std::size_t, std::size_t> class Ctl>
int run() {
  snarc::core::ControllerParams<Scalar, 2, 8> p;
  p.network.set_width(Scalar(0.5));
  p.weight_set.bound = {Scalar(1), Scalar(1)};
  Ctl<Scalar, 2, 8> c;
  if (!snarc::core::ok(c.configure(p))) return 1;
  c.reset({Scalar(0), Scalar(0)});
  snarc::core::Vec<Scalar, 2> u{};
  for (int k = 0; k < 100; ++k) {
    const Scalar t = static_cast<Scalar>(k) * Scalar(1e-3);
    if (!snarc::core::ok(c.step(t, Scalar(1e-3), {Scalar(0.01), Scalar(0)}, {Scalar(0), Scalar(0)}, {Scalar(0), Scalar(0)},
                                {Scalar(0), Scalar(0)}, u)))
      return 2;
  }
  return u[0] < Scalar(0) ? 0 : 3;  // ahead of the reference: negative command
}
}  // namespace

int main() {
  using snarc::core::Controller;
  using snarc::core::VectorController;
  return run<float, Controller>() + run<double, Controller>() + run<float, VectorController>() +
         run<double, VectorController>();
}
