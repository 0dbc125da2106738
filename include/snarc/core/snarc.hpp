// Umbrella header of the embeddable core.
#pragma once

#include "snarc/core/certificate.hpp"
#include "snarc/core/controller.hpp"
#include "snarc/core/controller_params.hpp"
#include "snarc/core/gain_conditions.hpp"
#include "snarc/core/math.hpp"
#include "snarc/core/observer.hpp"
#include "snarc/core/projection.hpp"
#include "snarc/core/rbf.hpp"
#include "snarc/core/saturation.hpp"
#include "snarc/core/status.hpp"
#include "snarc/core/types.hpp"
