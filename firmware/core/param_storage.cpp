#include "firmware/core/param_storage.hpp"

#include <cstring>

#include "firmware/core/crc32.hpp"

namespace core {
namespace {

constexpr size_t kHeaderSize = 12;  // magic u32, version u16, count u16, crc u32
constexpr size_t kRecordSize = ParamRegistry::kMaxNameLength + 4;
constexpr size_t kMaxImage = kHeaderSize + ParamRegistry::kCapacity * kRecordSize;

void put_u32(uint8_t* p, uint32_t v) {
    for (int k = 0; k < 4; ++k) p[k] = static_cast<uint8_t>(v >> (8 * k));
}
void put_u16(uint8_t* p, uint16_t v) {
    p[0] = static_cast<uint8_t>(v);
    p[1] = static_cast<uint8_t>(v >> 8);
}
uint32_t get_u32(const uint8_t* p) {
    return static_cast<uint32_t>(p[0]) | static_cast<uint32_t>(p[1]) << 8 | static_cast<uint32_t>(p[2]) << 16 |
           static_cast<uint32_t>(p[3]) << 24;
}
uint16_t get_u16(const uint8_t* p) { return static_cast<uint16_t>(p[0] | p[1] << 8); }

// One image buffer, static: saving happens from the console task, never re-entrantly.
uint8_t g_image[kMaxImage];

}  // namespace

bool ParamStorage::save() {
    uint16_t count = 0;
    uint8_t* record = g_image + kHeaderSize;
    for (size_t k = 0; k < registry_.size(); ++k) {
        ParamHandle h = registry_.at(k);
        if (registry_.is_default(h)) continue;
        const ParamDef& d = registry_.def(h);
        std::memset(record, 0, kRecordSize);
        std::memcpy(record, d.name, std::strlen(d.name));
        uint32_t bits;
        if (d.type == ParamType::Float) {
            float f = registry_.get_float(h);
            std::memcpy(&bits, &f, 4);
        } else {
            bits = static_cast<uint32_t>(registry_.get_int(h));
        }
        put_u32(record + ParamRegistry::kMaxNameLength, bits);
        record += kRecordSize;
        ++count;
    }
    size_t len = kHeaderSize + count * kRecordSize;
    put_u32(g_image, kMagic);
    put_u16(g_image + 4, kVersion);
    put_u16(g_image + 6, count);
    put_u32(g_image + 8, crc32(g_image + kHeaderSize, count * kRecordSize));
    if (len > store_.capacity()) return false;
    return store_.write(g_image, len);
}

ParamLoadReport ParamStorage::load() {
    ParamLoadReport report;
    size_t len = store_.read(g_image, sizeof(g_image));
    auto fail = [&](ParamLoadReport::Status s) {
        registry_.reset_all();
        report.status = s;
        return report;
    };
    if (len == 0) {
        report.status = ParamLoadReport::Status::Empty;
        return report;
    }
    if (len < kHeaderSize) return fail(ParamLoadReport::Status::Truncated);
    if (get_u32(g_image) != kMagic) return fail(ParamLoadReport::Status::BadMagic);
    if (get_u16(g_image + 4) != kVersion) return fail(ParamLoadReport::Status::BadVersion);
    uint16_t count = get_u16(g_image + 6);
    if (count > ParamRegistry::kCapacity || len < kHeaderSize + count * kRecordSize) {
        return fail(ParamLoadReport::Status::Truncated);
    }
    if (crc32(g_image + kHeaderSize, count * kRecordSize) != get_u32(g_image + 8)) {
        return fail(ParamLoadReport::Status::BadCrc);
    }
    registry_.reset_all();
    for (uint16_t k = 0; k < count; ++k) {
        const uint8_t* record = g_image + kHeaderSize + k * kRecordSize;
        char name[ParamRegistry::kMaxNameLength + 1] = {};
        std::memcpy(name, record, ParamRegistry::kMaxNameLength);
        uint32_t bits = get_u32(record + ParamRegistry::kMaxNameLength);
        ParamHandle h = registry_.find(name);
        if (!h.valid()) {
            ++report.unknown;
            continue;
        }
        float value;
        if (registry_.def(h).type == ParamType::Float) {
            std::memcpy(&value, &bits, 4);
        } else {
            value = static_cast<float>(static_cast<int32_t>(bits));
        }
        if (registry_.set(h, value) == ParamSetResult::Ok) {
            ++report.applied;
        } else {
            ++report.rejected;
        }
    }
    report.status = ParamLoadReport::Status::Loaded;
    return report;
}

const char* ParamStorage::describe(ParamLoadReport::Status status) {
    switch (status) {
        case ParamLoadReport::Status::Loaded: return "loaded";
        case ParamLoadReport::Status::Empty: return "store empty, defaults in use";
        case ParamLoadReport::Status::BadMagic: return "store corrupt (bad magic), defaults in use";
        case ParamLoadReport::Status::BadVersion: return "store has another format version, defaults in use";
        case ParamLoadReport::Status::Truncated: return "store truncated, defaults in use";
        case ParamLoadReport::Status::BadCrc: return "store corrupt (CRC mismatch), defaults in use";
    }
    return "?";
}

}  // namespace core
