#include "boards/common/sector_param_store.hpp"

#include <cstring>

namespace boards {

namespace {
uint32_t word_at(const uint8_t* base, uint32_t offset) {
    uint32_t w;
    std::memcpy(&w, base + offset, sizeof w);
    return w;
}
}  // namespace

size_t SectorParamStore::read(uint8_t* dst, size_t max_len) {
    const uint8_t* base = sector_.data();
    if (word_at(base, 0) != kMagic) return 0;  // erased, or a write that never completed
    const uint32_t length = word_at(base, 4);
    if (length > capacity()) return 0;
    const size_t n = length < max_len ? length : max_len;
    std::memcpy(dst, base + kHeaderBytes, n);
    return n;
}

bool SectorParamStore::write(const uint8_t* src, size_t len) {
    if (len > capacity()) return false;  // refused before anything is erased
    bool ok = sector_.erase();
    for (size_t offset = 0; ok && offset < len; offset += 4) {
        uint32_t word = 0xFFFFFFFFu;  // a partial last word keeps its erased bytes
        std::memcpy(&word, src + offset, len - offset < 4 ? len - offset : 4);
        ok = sector_.program_word(kHeaderBytes + static_cast<uint32_t>(offset), word);
    }
    ok = ok && sector_.program_word(4, static_cast<uint32_t>(len));
    ok = ok && sector_.program_word(0, kMagic);
    if (!ok) ++write_failures_;
    return ok;
}

}  // namespace boards
