#pragma once
#include "firmware/core/param_set.hpp"

namespace app {

// The application's own parameters (the modules' are in their folders).
struct SystemParams {
    core::IntParam log_level;  // SYS_LOG_LEVEL
};

extern const core::ParamField<SystemParams> kSystemParams[1];

}  // namespace app
