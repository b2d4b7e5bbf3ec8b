#include "firmware/modules/mavlink/param_protocol.hpp"

#include <cstring>

#include "firmware/core/printer.hpp"

namespace mavlink_link {

mavlink::ParamValue ParamProtocol::value(core::ParamHandle h) const {
    mavlink::ParamValue v;
    const core::ParamDef& d = registry_.def(h);
    std::strncpy(v.id, d.name, mavlink::ParamValue::kIdLen);
    v.id[mavlink::ParamValue::kIdLen] = '\0';
    v.count = static_cast<uint16_t>(registry_.size());
    v.index = h.index;
    if (d.type == core::ParamType::Int32) {
        v.type = kParamTypeInt32;
        v.value = static_cast<float>(registry_.get_int(h));
    } else {
        v.type = kParamTypeReal32;
        v.value = registry_.get_float(h);
    }
    return v;
}

bool ParamProtocol::next(mavlink::ParamValue& out) {
    if (!listing()) return false;
    out = value(registry_.at(next_++));
    return true;
}

bool ParamProtocol::read(const mavlink::ParamRequestRead& request, mavlink::ParamValue& out) const {
    core::ParamHandle h = request.index < 0 ? registry_.find(request.id) : registry_.at(static_cast<size_t>(request.index));
    if (!h.valid()) return false;
    out = value(h);
    return true;
}

core::ParamSetResult ParamProtocol::set(const mavlink::ParamSet& request, mavlink::ParamValue& out, char* reason,
                                        size_t reason_size) {
    const core::ParamHandle h = registry_.find(request.id);
    core::BufferPrinter why(reason, reason_size);
    if (!h.valid()) {
        why.printf("%s: no such parameter", request.id);
        return core::ParamSetResult::UnknownName;
    }
    const core::ParamSetResult result = registry_.set(h, request.value);
    if (result != core::ParamSetResult::Ok) {
        // Short enough for one STATUSTEXT (50 characters) with a 16-character name.
        const core::ParamDef& d = registry_.def(h);
        const char* what = result == core::ParamSetResult::NotAnInteger ? "not an integer"
                         : result == core::ParamSetResult::NotANumber   ? "not a number"
                                                                        : "range";
        why.printf("%s=%g refused: %s [%g, %g]", d.name, static_cast<double>(request.value), what,
                   static_cast<double>(d.min_value), static_cast<double>(d.max_value));
    }
    out = value(h);
    return result;
}

}  // namespace mavlink_link
