#include "firmware/app/system_params.hpp"

namespace app {

const core::ParamField<SystemParams> kSystemParams[1] = {
    core::param(&SystemParams::log_level, "SYS_LOG_LEVEL", 1.f, 0.f, 4.f, "",
                "console log level: 0 debug, 1 info, 2 warn, 3 error, 4 off"),
};

}  // namespace app
