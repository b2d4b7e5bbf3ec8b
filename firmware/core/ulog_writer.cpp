#include "firmware/core/ulog_writer.hpp"

#include <cstring>

#include "firmware/core/format.hpp"

namespace core {
namespace ulog {
namespace {

constexpr size_t kHeaderBytes = 3;  // uint16_t size, uint8_t type
constexpr size_t kMaxMessage = 0xFFFF;

// A message's 3-byte header after reserving room for it and its payload.
bool begin(ByteSink& sink, char type, size_t payload) {
    if (payload > kMaxMessage || !sink.reserve(kHeaderBytes + payload)) return false;
    const uint8_t header[kHeaderBytes] = {static_cast<uint8_t>(payload & 0xFF), static_cast<uint8_t>(payload >> 8),
                                          static_cast<uint8_t>(type)};
    sink.put(header, sizeof(header));
    return true;
}

// 'I' and 'P' share a layout: uint8_t key_len, the key "type name", the value's bytes.
bool write_keyed(ByteSink& sink, char type, const char* key, const void* value, size_t value_len) {
    const size_t key_len = std::strlen(key);
    if (key_len > 0xFF) return false;
    if (!begin(sink, type, 1 + key_len + value_len)) return false;
    const uint8_t len = static_cast<uint8_t>(key_len);
    sink.put(&len, 1);
    sink.put(key, key_len);
    sink.put(value, value_len);
    return true;
}

bool write_param(ByteSink& sink, const char* type, const char* name, const void* value) {
    char key[48];
    const int n = format(key, sizeof(key), "%s %s", type, name);
    if (n < 0 || static_cast<size_t>(n) >= sizeof(key)) return false;
    return write_keyed(sink, 'P', key, value, 4);
}

}  // namespace

bool write_header(ByteSink& sink, uint64_t timestamp_us) {
    constexpr size_t kFlagBits = 8 + 8 + 3 * 8;
    if (!sink.reserve(16 + kHeaderBytes + kFlagBits)) return false;
    const uint8_t magic[8] = {0x55, 0x4c, 0x6f, 0x67, 0x01, 0x12, 0x35, 0x01};
    sink.put(magic, sizeof(magic));
    sink.put(&timestamp_us, sizeof(timestamp_us));
    begin(sink, 'B', kFlagBits);
    const uint8_t zeros[kFlagBits] = {};
    sink.put(zeros, sizeof(zeros));
    return true;
}

bool write_info(ByteSink& sink, const char* key, const char* text) {
    char typed[48];
    const size_t len = std::strlen(text);
    const int n = format(typed, sizeof(typed), "char[%u] %s", static_cast<unsigned>(len), key);
    if (n < 0 || static_cast<size_t>(n) >= sizeof(typed)) return false;
    return write_keyed(sink, 'I', typed, text, len);
}

bool write_info(ByteSink& sink, const char* key, uint32_t value) {
    char typed[48];
    const int n = format(typed, sizeof(typed), "uint32_t %s", key);
    if (n < 0 || static_cast<size_t>(n) >= sizeof(typed)) return false;
    return write_keyed(sink, 'I', typed, &value, sizeof(value));
}

bool write_param_float(ByteSink& sink, const char* name, float value) { return write_param(sink, "float", name, &value); }

bool write_param_int(ByteSink& sink, const char* name, int32_t value) { return write_param(sink, "int32_t", name, &value); }

bool write_format(ByteSink& sink, const TopicBase& topic) {
    FormatVisitor count(nullptr);
    topic.log_format(count);
    const size_t name_len = std::strlen(topic.name());
    if (count.length() == 0 || !begin(sink, 'F', name_len + 1 + count.length())) return false;
    sink.put(topic.name(), name_len);
    sink.put(":", 1);
    FormatVisitor out(&sink);
    topic.log_format(out);
    return true;
}

bool write_add_logged(ByteSink& sink, uint16_t msg_id, const TopicBase& topic) {
    const size_t name_len = std::strlen(topic.name());
    if (!begin(sink, 'A', 1 + 2 + name_len)) return false;
    const uint8_t multi_id = 0;
    sink.put(&multi_id, 1);
    sink.put(&msg_id, 2);
    sink.put(topic.name(), name_len);
    return true;
}

bool write_data(ByteSink& sink, uint16_t msg_id, const TopicBase& topic, uint32_t number) {
    const uint32_t back = topic.generation() - number;
    if (number == 0 || back >= topic.depth() || topic.log_size() == 0) return false;
    if (!begin(sink, 'D', 2 + topic.log_size())) return false;
    sink.put(&msg_id, 2);
    return topic.log_message(number, sink);
}

bool write_log(ByteSink& sink, LogLevel level, uint64_t timestamp_us, const char* text) {
    const size_t len = std::strlen(text);
    if (!begin(sink, 'L', 1 + 8 + len)) return false;
    const uint8_t l = static_cast<uint8_t>(level);
    sink.put(&l, 1);
    sink.put(&timestamp_us, 8);
    sink.put(text, len);
    return true;
}

}  // namespace ulog
}  // namespace core
