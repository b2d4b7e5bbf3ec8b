#pragma once
#include <cstddef>
#include <cstdint>

#include "firmware/core/byte_sink.hpp"
#include "firmware/core/topic.hpp"

// PX4's ULog file format (docs.px4.io, "ULog File Format", version 1): the encoders of the
// messages this firmware writes. Each returns false, and writes nothing, when the sink has no
// room for the whole message.
namespace core {
namespace ulog {

enum class LogLevel : uint8_t { Error = '3',
                                Warning = '4',
                                Info = '6',
                                Debug = '7' };

// The 16-byte file header (magic, version 1, start time) and the flag-bits message that must
// follow it (no compatible or incompatible flags: nothing appended).
bool write_header(ByteSink& sink, uint64_t timestamp_us);
// 'I': "char[len] key" = text, or "uint32_t key" = value.
bool write_info(ByteSink& sink, const char* key, const char* text);
bool write_info(ByteSink& sink, const char* key, uint32_t value);
// 'P': "float NAME" or "int32_t NAME"; in the definitions the initial value, later a change.
bool write_param_float(ByteSink& sink, const char* name, float value);
bool write_param_int(ByteSink& sink, const char* name, int32_t value);
// 'F': "name:fields" from the topic's visit_fields (the format is named after the topic, so
// topics sharing a struct stay apart).
bool write_format(ByteSink& sink, const TopicBase& topic);
// 'A': a subscription of msg_id to the format of the topic's name.
bool write_add_logged(ByteSink& sink, uint16_t msg_id, const TopicBase& topic);
// 'D': the message of one publication (false as well when the topic no longer keeps it).
bool write_data(ByteSink& sink, uint16_t msg_id, const TopicBase& topic, uint32_t number);
// 'L': a logged string.
bool write_log(ByteSink& sink, LogLevel level, uint64_t timestamp_us, const char* text);

}  // namespace ulog
}  // namespace core
