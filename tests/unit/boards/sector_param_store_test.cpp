#include "boards/common/sector_param_store.hpp"

#include <gtest/gtest.h>

#include <cstring>
#include <vector>

namespace {

using boards::SectorParamStore;

// NOR flash as the STM32 has it: erase sets all bits, programming only clears bits (the word
// becomes old AND new), words are 32-bit aligned. power_budget counts programmed words until a
// simulated power loss: later program calls fail and change nothing.
class FakeFlash : public boards::FlashSector {
public:
    explicit FakeFlash(uint32_t size) : bytes(size, 0x00) {}  // power-on garbage: not erased
    uint32_t size_bytes() const override { return static_cast<uint32_t>(bytes.size()); }
    const uint8_t* data() const override { return bytes.data(); }
    bool erase() override {
        ++erases;
        if (power_budget == 0) return false;
        std::fill(bytes.begin(), bytes.end(), 0xFF);
        return true;
    }
    bool program_word(uint32_t offset, uint32_t value) override {
        if (offset % 4 != 0 || offset + 4 > bytes.size()) return false;
        if (power_budget == 0) return false;
        if (power_budget > 0) --power_budget;
        uint32_t old;
        std::memcpy(&old, &bytes[offset], 4);
        const uint32_t now = old & value;
        std::memcpy(&bytes[offset], &now, 4);
        return now == value;
    }
    std::vector<uint8_t> bytes;
    int power_budget = -1;  // -1: unlimited
    int erases = 0;
};

std::vector<uint8_t> pattern(size_t n) {
    std::vector<uint8_t> v(n);
    for (size_t k = 0; k < n; ++k) v[k] = static_cast<uint8_t>(k * 37 + 11);
    return v;
}

TEST(SectorParamStore, UnwrittenAndErasedSectorsReadEmpty) {
    FakeFlash flash(1024);
    SectorParamStore store(flash);
    uint8_t buf[16];
    EXPECT_EQ(store.read(buf, sizeof buf), 0u);  // zeros: no magic
    flash.erase();
    EXPECT_EQ(store.read(buf, sizeof buf), 0u);  // 0xFF: no magic
    EXPECT_EQ(store.capacity(), 1024u - 8u);
}

TEST(SectorParamStore, RoundTripsEveryLengthAroundWordBoundaries) {
    FakeFlash flash(1024);
    SectorParamStore store(flash);
    for (size_t n : {0u, 1u, 2u, 3u, 4u, 5u, 7u, 8u, 9u, 500u, 1016u}) {
        const std::vector<uint8_t> data = pattern(n);
        ASSERT_TRUE(store.write(data.data(), n)) << n;
        std::vector<uint8_t> back(1100, 0xEE);
        ASSERT_EQ(store.read(back.data(), back.size()), n);
        EXPECT_TRUE(std::equal(data.begin(), data.end(), back.begin())) << n;
    }
    // The layout: magic "PST1", length, then the bytes (hand check of the last write).
    uint32_t magic, length;
    std::memcpy(&magic, flash.data(), 4);
    std::memcpy(&length, flash.data() + 4, 4);
    EXPECT_EQ(magic, 0x31545350u);
    EXPECT_EQ(length, 1016u);
}

TEST(SectorParamStore, ShortReadBufferGetsThePrefix) {
    FakeFlash flash(256);
    SectorParamStore store(flash);
    const std::vector<uint8_t> data = pattern(40);
    ASSERT_TRUE(store.write(data.data(), data.size()));
    uint8_t buf[10];
    ASSERT_EQ(store.read(buf, sizeof buf), 10u);
    EXPECT_EQ(std::memcmp(buf, data.data(), 10), 0);
}

TEST(SectorParamStore, OversizeIsRefusedWithoutTouchingTheStoredTable) {
    FakeFlash flash(64);
    SectorParamStore store(flash);
    const std::vector<uint8_t> small = pattern(20);
    ASSERT_TRUE(store.write(small.data(), small.size()));
    const int erases = flash.erases;
    const std::vector<uint8_t> big = pattern(57);  // capacity is 56
    EXPECT_FALSE(store.write(big.data(), big.size()));
    EXPECT_EQ(flash.erases, erases);
    uint8_t buf[64];
    EXPECT_EQ(store.read(buf, sizeof buf), 20u);
}

// Power lost at every point of a write: before the erase the old table stays whole; after it,
// the store is empty until the very last word (the magic) is programmed; never a truncated or
// half-old table.
TEST(SectorParamStore, TornWritesReadEmptyNeverPartial) {
    const std::vector<uint8_t> data = pattern(30);  // 8 data words + length + magic = 10 words
    for (int budget = 0; budget <= 10; ++budget) {
        FakeFlash flash(256);
        SectorParamStore store(flash);
        const std::vector<uint8_t> old = pattern(12);
        ASSERT_TRUE(store.write(old.data(), old.size()));
        flash.power_budget = budget;
        const bool ok = store.write(data.data(), data.size());
        uint8_t buf[64];
        const size_t n = store.read(buf, sizeof buf);
        if (budget == 10) {
            EXPECT_TRUE(ok);
            ASSERT_EQ(n, 30u);
            EXPECT_EQ(std::memcmp(buf, data.data(), 30), 0);
        } else if (budget == 0) {  // the erase itself failed
            EXPECT_FALSE(ok);
            ASSERT_EQ(n, 12u);
            EXPECT_EQ(std::memcmp(buf, old.data(), 12), 0);
        } else {
            EXPECT_FALSE(ok) << budget;
            EXPECT_EQ(n, 0u) << "power lost after " << budget << " words";
            EXPECT_EQ(store.write_failures(), 1u);
        }
        // The next complete write recovers.
        flash.power_budget = -1;
        ASSERT_TRUE(store.write(data.data(), data.size()));
        EXPECT_EQ(store.read(buf, sizeof buf), 30u);
    }
}

TEST(SectorParamStore, CorruptLengthReadsEmpty) {
    FakeFlash flash(128);
    SectorParamStore store(flash);
    const std::vector<uint8_t> data = pattern(16);
    ASSERT_TRUE(store.write(data.data(), data.size()));
    const uint32_t bad = 5000;  // beyond the sector
    std::memcpy(&flash.bytes[4], &bad, 4);
    uint8_t buf[64];
    EXPECT_EQ(store.read(buf, sizeof buf), 0u);
}

}  // namespace
