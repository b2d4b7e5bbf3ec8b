#pragma once
#include <cstddef>
#include <cstdint>

#include "firmware/core/params.hpp"
#include "firmware/mavlink/messages.hpp"

namespace mavlink_link {

// MAV_PARAM_TYPE of the two parameter types.
constexpr uint8_t kParamTypeInt32 = 6;
constexpr uint8_t kParamTypeReal32 = 9;

// The MAVLink parameter protocol over the firmware's parameter table. Values travel as floats
// cast from the parameter's type (integers are exact to 2^24, as the table's bounds are); the
// index is the table's order, which is fixed for a given firmware.
class ParamProtocol {
public:
    explicit ParamProtocol(core::ParamRegistry& registry) : registry_(registry) {}

    // PARAM_REQUEST_LIST: the whole table follows, next() by next().
    void request_list() { next_ = 0; }
    bool next(mavlink::ParamValue& out);
    // The value next() gave could not be sent (a UART's transmit ring full): it comes again.
    void unsend() {
        if (next_ > 0 && next_ <= registry_.size()) --next_;
    }
    bool listing() const { return next_ < registry_.size(); }

    // PARAM_REQUEST_READ by name (index -1) or index; false when there is no such parameter.
    bool read(const mavlink::ParamRequestRead& request, mavlink::ParamValue& out) const;

    // PARAM_SET. out is the value the parameter has afterwards, the unchanged one when refused
    // (then reason holds why, with the allowed range, and the result says so). UnknownName
    // leaves out untouched: there is no value to answer with.
    core::ParamSetResult set(const mavlink::ParamSet& request, mavlink::ParamValue& out, char* reason,
                             size_t reason_size);

    mavlink::ParamValue value(core::ParamHandle h) const;

private:
    core::ParamRegistry& registry_;
    size_t next_ = static_cast<size_t>(-1) >> 1;  // past the end: no list in progress
};

}  // namespace mavlink_link
