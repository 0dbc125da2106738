// The host's infinity path sampled into the firmware's reference struct.
#include "reference.hpp"

namespace snarc::fw {

bool Figure8::eval(double t, JointReference& r) const {
  sim::Reference<2> ref;
  if (!sim::InfinityPath(params).joint(t, ref)) return false;
  r.q = ref.q;
  r.qd = ref.qd;
  r.qdd = ref.qdd;
  return true;
}

}  // namespace snarc::fw
