// Checks on a compiled model that MuJoCo 2.2.2 itself lets through: its size (the work of
// every plant step and of the sampling grows with it) and the joint and option numbers that
// must be finite and non-negative. Internal to snarc::model (model_import.cpp calls it).
#pragma once

#include <string>

struct mjModel_;

namespace snarc::model {

/// Degrees of freedom a model may have (the driven joints, the passive ones and free/ball
/// bodies): every plant step integrates all of them and `inspect` samples M(q) of all of them.
inline constexpr int kMaxModelDofs = 128;

/// Throws std::runtime_error ("snarc::model: 'path': ...", naming the element, the field, the
/// value found and the allowed range) for a model above kMaxModelDofs, a non-finite gravity,
/// a joint with negative or non-finite damping, armature or frictionloss, or a limited joint
/// with a non-finite range.
void check_compiled(const mjModel_* m, const std::string& path);

}  // namespace snarc::model
