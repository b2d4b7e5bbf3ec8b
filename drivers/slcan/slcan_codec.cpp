#include "drivers/slcan/slcan_codec.hpp"

namespace slcan {
namespace {
const char kHex[] = "0123456789ABCDEF";

int hex_value(char c) {
    if (c >= '0' && c <= '9') return c - '0';
    if (c >= 'A' && c <= 'F') return c - 'A' + 10;
    if (c >= 'a' && c <= 'f') return c - 'a' + 10;
    return -1;
}

bool parse_hex(const char* s, size_t digits, uint32_t& value) {
    value = 0;
    for (size_t i = 0; i < digits; ++i) {
        const int v = hex_value(s[i]);
        if (v < 0) return false;
        value = (value << 4) | static_cast<uint32_t>(v);
    }
    return true;
}
}  // namespace

const char* decode_result_name(DecodeResult result) {
    switch (result) {
        case DecodeResult::Ok: return "ok";
        case DecodeResult::Empty: return "empty line";
        case DecodeResult::NotAFrame: return "not a frame";
        case DecodeResult::BadIdentifier: return "bad identifier";
        case DecodeResult::IdOutOfRange: return "identifier out of range";
        case DecodeResult::BadLength: return "bad length digit";
        case DecodeResult::BadData: return "bad data";
        case DecodeResult::TrailingGarbage: return "trailing characters";
    }
    return "?";
}

size_t encode_frame(const hal::CanFrame& frame, char* out, size_t capacity) {
    if (frame.error() || frame.len > 8) {
        return 0;
    }
    const bool ext = frame.extended();
    const size_t id_digits = ext ? 8 : 3;
    const size_t data_digits = frame.remote() ? 0 : 2u * frame.len;
    const size_t total = 1 + id_digits + 1 + data_digits + 1;
    if (capacity < total) {
        return 0;
    }
    size_t n = 0;
    out[n++] = frame.remote() ? (ext ? 'R' : 'r') : (ext ? 'T' : 't');
    const uint32_t id = ext ? (frame.id & 0x1FFFFFFFu) : (frame.id & 0x7FFu);
    for (size_t i = 0; i < id_digits; ++i) {
        out[n++] = kHex[(id >> (4 * (id_digits - 1 - i))) & 0xFu];
    }
    out[n++] = static_cast<char>('0' + frame.len);
    for (size_t i = 0; i < data_digits / 2; ++i) {
        out[n++] = kHex[frame.data[i] >> 4];
        out[n++] = kHex[frame.data[i] & 0xFu];
    }
    out[n++] = '\r';
    return n;
}

DecodeResult decode_frame(const char* line, size_t length, hal::CanFrame& out) {
    if (length > 0 && line[length - 1] == '\r') {
        --length;
    }
    if (length == 0) {
        return DecodeResult::Empty;
    }
    const char kind = line[0];
    const bool ext = kind == 'T' || kind == 'R';
    const bool remote = kind == 'r' || kind == 'R';
    if (kind != 't' && kind != 'T' && kind != 'r' && kind != 'R') {
        return DecodeResult::NotAFrame;
    }
    const size_t id_digits = ext ? 8 : 3;
    uint32_t id = 0;
    if (length < 1 + id_digits || !parse_hex(line + 1, id_digits, id)) {
        return DecodeResult::BadIdentifier;
    }
    if (id > (ext ? 0x1FFFFFFFu : 0x7FFu)) {
        return DecodeResult::IdOutOfRange;
    }
    size_t pos = 1 + id_digits;
    if (pos >= length || line[pos] < '0' || line[pos] > '8') {
        return DecodeResult::BadLength;
    }
    const uint8_t len = static_cast<uint8_t>(line[pos] - '0');
    ++pos;
    hal::CanFrame f;
    f.id = id;
    f.flags = (ext ? hal::CanFrame::kExtendedFlag : 0u) | (remote ? hal::CanFrame::kRemoteFlag : 0u);
    f.len = len;
    if (!remote) {
        if (length - pos < size_t{2} * len) {
            return DecodeResult::BadData;
        }
        for (uint8_t i = 0; i < len; ++i) {
            uint32_t byte = 0;
            if (!parse_hex(line + pos, 2, byte)) {
                return DecodeResult::BadData;
            }
            f.data[i] = static_cast<uint8_t>(byte);
            pos += 2;
        }
    }
    if (pos != length) {
        uint32_t stamp = 0;
        if (length - pos != 4 || !parse_hex(line + pos, 4, stamp)) {
            return DecodeResult::TrailingGarbage;
        }
    }
    out = f;
    return DecodeResult::Ok;
}

bool LineAssembler::push(uint8_t byte) {
    ready_length_ = 0;
    if (byte == '\n' && length_ == 0) {
        return false;  // the LF of a CR LF pair
    }
    if (byte == '\r' || byte == '\n' || byte == 0x07) {
        const bool was_discarding = discarding_;
        discarding_ = false;
        const size_t n = length_;
        length_ = 0;
        if (was_discarding) {
            return false;
        }
        line_[n] = '\0';
        ready_length_ = n;
        // A bare BEL or CR is the adapter's reply; report it as an (empty) line all the same.
        return true;
    }
    if (discarding_) {
        return false;
    }
    if (length_ >= kMaxLineLength) {
        discarding_ = true;
        ++overlong_;
        length_ = 0;
        return false;
    }
    line_[length_++] = static_cast<char>(byte);
    return false;
}

}  // namespace slcan
