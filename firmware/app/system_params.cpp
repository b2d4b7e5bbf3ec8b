#include "firmware/app/system_params.hpp"

namespace app {

const core::ParamDef kSystemParams[] = {
    {"SCHED_RATE_HZ", core::ParamType::Int32, 250.f, 50.f, 1000.f, "Hz",
     "scheduler base rate (the control loop); takes effect at the next start"},
    {"SYS_LOG_LEVEL", core::ParamType::Int32, 1.f, 0.f, 4.f, "", "console log level: 0 debug, 1 info, 2 warn, 3 error, 4 off"},
};
const size_t kSystemParamCount = sizeof(kSystemParams) / sizeof(kSystemParams[0]);

}  // namespace app
