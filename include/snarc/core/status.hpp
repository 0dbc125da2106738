// Status codes returned by the core. The core never throws; every function that can fail
// returns one of these, and `to_string` gives a fixed message for logs at the edges.
#pragma once

namespace snarc::core {

enum class [[nodiscard]] Status : int {
  Ok = 0,
  // Parameter validation (validate()).
  InvalidSaturationBound = -100,  ///< M <= 0 or not finite.
  InvalidSaturationKnee = -101,   ///< eq. (29) needs 0 < L < M.
  InvalidGain = -102,             ///< a gain is not finite or not positive (definite).
  InvalidNetwork = -103,          ///< centre count, widths or input scaling invalid.
  InvalidProjectionBound = -104,  ///< w_bar, alpha_bar not positive/finite, alpha0 outside [0, alpha_bar].
  InvalidActuatorLimit = -105,    ///< tau_max not positive/finite.
  InvalidGammaD = -106,           ///< gamma_d(t) would not stay positive.
  InvalidSafetyLimit = -107,      ///< input_limit, jump_limit or hold_limit invalid.
  CertificateExceedsLimit = -110, ///< certified bound > actuator limit and not allowed.
  GainCondition26Violated = -120, ///< lambda_min(Lambda) <= 0.5.
  GainCondition27Violated = -121,
  GainCondition28Violated = -122,
  // step() input problems: the sample is rejected, see Controller::step.
  NotReset = -200,                ///< step() before reset().
  InvalidSamplePeriod = -201,     ///< Ts <= 0 or not finite.
  NonFiniteInput = -202,          ///< NaN or Inf in t, q or the reference.
  InputOutOfRange = -203,         ///< |value| above input_limit.
  TimeWentBackwards = -204,       ///< t below the previous sample's t.
  MeasurementJump = -205,         ///< |q - q_hat| above jump_limit (encoder glitch).
  HoldLimitReached = -206,        ///< too many bad samples in a row: output forced to zero.
};

/// True when `s` is Status::Ok.
constexpr bool ok(Status s) { return s == Status::Ok; }

/// A fixed, human-readable description of `s` (static storage, never null).
constexpr const char* to_string(Status s) {
  switch (s) {
    case Status::Ok: return "ok";
    case Status::InvalidSaturationBound: return "saturation bound M must be finite and > 0";
    case Status::InvalidSaturationKnee: return "eq. (29) saturation needs 0 < L < M";
    case Status::InvalidGain: return "gain must be finite and positive (definite)";
    case Status::InvalidNetwork: return "network: centre count, widths or input scaling invalid";
    case Status::InvalidProjectionBound: return "projection bounds must be finite and > 0, alpha0 in [0, alpha_bar]";
    case Status::InvalidActuatorLimit: return "actuator limit must be finite and > 0";
    case Status::InvalidGammaD: return "gamma_d(t) must stay finite and > 0";
    case Status::InvalidSafetyLimit: return "input_limit, jump_limit and hold_limit must be finite and > 0";
    case Status::CertificateExceedsLimit: return "certified output bound exceeds the actuator limit";
    case Status::GainCondition26Violated: return "gain condition (26) violated: lambda_min(Lambda) <= 0.5";
    case Status::GainCondition27Violated: return "gain condition (27) violated for the given model bounds";
    case Status::GainCondition28Violated: return "gain condition (28) violated for the given model bounds";
    case Status::NotReset: return "step() called before reset()";
    case Status::InvalidSamplePeriod: return "sample period Ts must be finite and > 0";
    case Status::NonFiniteInput: return "non-finite input (NaN or Inf)";
    case Status::InputOutOfRange: return "input magnitude above input_limit";
    case Status::TimeWentBackwards: return "time went backwards";
    case Status::MeasurementJump: return "measurement jumped more than jump_limit from the observer estimate";
    case Status::HoldLimitReached: return "too many consecutive bad samples: output forced to zero";
  }
  return "unknown status";
}

}  // namespace snarc::core
