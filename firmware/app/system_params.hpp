#pragma once
#include <cstddef>

#include "firmware/core/params.hpp"

namespace app {

// Parameters of the application itself (not of a module).
extern const core::ParamDef kSystemParams[];
extern const size_t kSystemParamCount;

}  // namespace app
