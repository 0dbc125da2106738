// Builds against the installed core and takes one step.
#include <snarc/core/snarc.hpp>

int main() {
  snarc::core::ControllerParams<float, 2, 8> p;
  p.weight_set.bound = {1.0f, 1.0f};
  snarc::core::Controller<float, 2, 8> c;
  if (!snarc::core::ok(c.configure(p))) return 1;
  c.reset({0.0f, 0.0f});
  snarc::core::Vec<float, 2> u{};
  return snarc::core::ok(c.step(0.0f, 1e-3f, {0.01f, 0.0f}, {0.0f, 0.0f}, {0.0f, 0.0f}, {0.0f, 0.0f}, u)) ? 0 : 2;
}
