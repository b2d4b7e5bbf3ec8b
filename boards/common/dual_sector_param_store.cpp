#include "boards/common/dual_sector_param_store.hpp"

#include <cstring>

#include "firmware/core/crc32.hpp"

namespace boards {

namespace {
constexpr uint32_t kMagicOffset = 0;
constexpr uint32_t kSequenceOffset = 4;
constexpr uint32_t kLengthOffset = 8;
constexpr uint32_t kCrcOffset = 12;

uint32_t word_at(const uint8_t* base, uint32_t offset) {
    uint32_t w;
    std::memcpy(&w, base + offset, sizeof w);
    return w;
}
}  // namespace

size_t DualSectorParamStore::capacity() const {
    const uint32_t a = sectors_[0]->size_bytes();
    const uint32_t b = sectors_[1]->size_bytes();
    return (a < b ? a : b) - kHeaderBytes;
}

bool DualSectorParamStore::valid(int sector) const {
    const uint8_t* base = sectors_[sector]->data();
    if (word_at(base, kMagicOffset) != kMagic) return false;
    const uint32_t length = word_at(base, kLengthOffset);
    if (length > capacity()) return false;
    return core::crc32(base + kHeaderBytes, length) == word_at(base, kCrcOffset);
}

uint32_t DualSectorParamStore::sequence(int sector) const { return word_at(sectors_[sector]->data(), kSequenceOffset); }

int DualSectorParamStore::newest() const {
    const bool a = valid(0);
    const bool b = valid(1);
    if (a && b) {
        // Later modulo 2^32: the sequence number may wrap in a long life of saves.
        const auto ahead = static_cast<int32_t>(sequence(1) - sequence(0));
        return ahead > 0 ? 1 : 0;
    }
    if (a) return 0;
    if (b) return 1;
    return -1;
}

size_t DualSectorParamStore::read(uint8_t* dst, size_t max_len) {
    const int n = newest();
    if (n < 0) return 0;  // never saved, or both copies damaged
    const uint8_t* base = sectors_[n]->data();
    const uint32_t length = word_at(base, kLengthOffset);
    const size_t count = length < max_len ? length : max_len;
    std::memcpy(dst, base + kHeaderBytes, count);
    return count;
}

bool DualSectorParamStore::write(const uint8_t* src, size_t len) {
    if (len > capacity()) return false;  // refused before anything is erased
    const int keep = newest();
    const int target = keep == 0 ? 1 : 0;
    const uint32_t sequence_number = keep < 0 ? 1u : sequence(keep) + 1u;
    FlashSector& s = *sectors_[target];
    bool ok = s.erase();
    for (size_t offset = 0; ok && offset < len; offset += 4) {
        uint32_t word = 0xFFFFFFFFu;  // a partial last word keeps its erased bytes
        std::memcpy(&word, src + offset, len - offset < 4 ? len - offset : 4);
        ok = s.program_word(kHeaderBytes + static_cast<uint32_t>(offset), word);
    }
    ok = ok && s.program_word(kSequenceOffset, sequence_number);
    ok = ok && s.program_word(kLengthOffset, static_cast<uint32_t>(len));
    ok = ok && s.program_word(kCrcOffset, core::crc32(src, len));
    ok = ok && s.program_word(kMagicOffset, kMagic);
    if (!ok) ++write_failures_;
    return ok;
}

}  // namespace boards
