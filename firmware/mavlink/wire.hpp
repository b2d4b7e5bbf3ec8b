#pragma once
#include <cstddef>
#include <cstdint>
#include <cstring>

namespace mavlink {

// Little-endian field access at a byte offset: MAVLink's wire order, spelled out byte by byte so
// it holds on any host and needs no alignment.
inline void put_u8(uint8_t* p, size_t at, uint8_t v) { p[at] = v; }
inline void put_u16(uint8_t* p, size_t at, uint16_t v) {
    p[at] = static_cast<uint8_t>(v);
    p[at + 1] = static_cast<uint8_t>(v >> 8);
}
inline void put_u32(uint8_t* p, size_t at, uint32_t v) {
    for (size_t k = 0; k < 4; ++k) p[at + k] = static_cast<uint8_t>(v >> (8 * k));
}
inline void put_u64(uint8_t* p, size_t at, uint64_t v) {
    for (size_t k = 0; k < 8; ++k) p[at + k] = static_cast<uint8_t>(v >> (8 * k));
}
inline void put_i16(uint8_t* p, size_t at, int16_t v) { put_u16(p, at, static_cast<uint16_t>(v)); }
inline void put_i32(uint8_t* p, size_t at, int32_t v) { put_u32(p, at, static_cast<uint32_t>(v)); }
inline void put_f32(uint8_t* p, size_t at, float v) {
    uint32_t bits;
    std::memcpy(&bits, &v, sizeof(bits));
    put_u32(p, at, bits);
}

inline uint8_t get_u8(const uint8_t* p, size_t at) { return p[at]; }
inline uint16_t get_u16(const uint8_t* p, size_t at) {
    return static_cast<uint16_t>(p[at] | (static_cast<uint16_t>(p[at + 1]) << 8));
}
inline uint32_t get_u32(const uint8_t* p, size_t at) {
    uint32_t v = 0;
    for (size_t k = 0; k < 4; ++k) v |= static_cast<uint32_t>(p[at + k]) << (8 * k);
    return v;
}
inline int16_t get_i16(const uint8_t* p, size_t at) { return static_cast<int16_t>(get_u16(p, at)); }
inline int32_t get_i32(const uint8_t* p, size_t at) { return static_cast<int32_t>(get_u32(p, at)); }
inline float get_f32(const uint8_t* p, size_t at) {
    uint32_t bits = get_u32(p, at);
    float v;
    std::memcpy(&v, &bits, sizeof(v));
    return v;
}

// A char[N] field: copied up to N characters, NUL-padded (MAVLink omits the NUL when the text
// fills the field).
inline void put_chars(uint8_t* p, size_t at, size_t n, const char* text) {
    size_t k = 0;
    for (; k < n && text[k] != '\0'; ++k) p[at + k] = static_cast<uint8_t>(text[k]);
    for (; k < n; ++k) p[at + k] = 0;
}
// Reads a char[N] field into out[N + 1], always terminated.
inline void get_chars(const uint8_t* p, size_t at, size_t n, char* out) {
    size_t k = 0;
    for (; k < n && p[at + k] != 0; ++k) out[k] = static_cast<char>(p[at + k]);
    out[k] = '\0';
}

}  // namespace mavlink
