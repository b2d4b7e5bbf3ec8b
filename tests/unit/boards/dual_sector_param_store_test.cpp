#include "boards/common/dual_sector_param_store.hpp"

#include <gtest/gtest.h>

#include <cstring>
#include <vector>

#include "boards/common/ram_sector.hpp"
#include "firmware/core/crc32.hpp"
#include "firmware/core/param_storage.hpp"
#include "firmware/core/params.hpp"

namespace {

using boards::DualSectorParamStore;

// NOR flash as the STM32 has it: erase sets all bits, programming only clears bits (the word
// becomes old AND new), words are 32-bit aligned. A power cut is a byte budget shared by the
// two sectors of a store: the erase or the program that exhausts it is done only as far as
// the budget goes (an erase sets the first bytes of the sector, a program clears the first
// bytes of its word), and everything after it fails and changes nothing.
struct PowerSupply {
    long budget = -1;  // bytes still erased or programmed before the cut; -1: never cut
    // How much of an operation of n bytes is done; spends it.
    size_t take(size_t n) {
        if (budget < 0) return n;
        const size_t done = static_cast<size_t>(budget) < n ? static_cast<size_t>(budget) : n;
        budget -= static_cast<long>(done);
        return done;
    }
};

class FakeFlash : public boards::FlashSector {
public:
    FakeFlash(uint32_t size, PowerSupply& power) : bytes(size, 0x00), power_(power) {}  // garbage: not erased
    uint32_t size_bytes() const override { return static_cast<uint32_t>(bytes.size()); }
    const uint8_t* data() const override { return bytes.data(); }
    bool erase() override {
        const size_t done = power_.take(bytes.size());
        std::fill(bytes.begin(), bytes.begin() + static_cast<long>(done), 0xFF);
        return done == bytes.size();
    }
    bool program_word(uint32_t offset, uint32_t value) override {
        if (offset % 4 != 0 || offset + 4 > bytes.size()) return false;
        const size_t done = power_.take(4);
        uint8_t v[4];
        std::memcpy(v, &value, 4);
        for (size_t k = 0; k < done; ++k) bytes[offset + k] &= v[k];
        return done == 4 && std::memcmp(&bytes[offset], v, 4) == 0;
    }
    std::vector<uint8_t> bytes;

private:
    PowerSupply& power_;
};

std::vector<uint8_t> table(size_t n, uint8_t salt) {
    std::vector<uint8_t> v(n);
    for (size_t k = 0; k < n; ++k) v[k] = static_cast<uint8_t>(k * 37 + salt);
    return v;
}

std::vector<uint8_t> read_all(DualSectorParamStore& store) {
    std::vector<uint8_t> buf(store.capacity());
    buf.resize(store.read(buf.data(), buf.size()));
    return buf;
}

struct Store {
    PowerSupply power;
    FakeFlash a{256, power};
    FakeFlash b{256, power};
    DualSectorParamStore store{a, b};
};

}  // namespace

TEST(DualSectorParamStore, NeverWrittenReadsEmpty) {
    Store s;
    EXPECT_EQ(s.store.capacity(), 256u - DualSectorParamStore::kHeaderBytes);
    EXPECT_TRUE(read_all(s.store).empty());
    EXPECT_EQ(s.store.newest(), -1);
}

TEST(DualSectorParamStore, SavesAlternateBetweenTheSectorsAndTheLatestIsRead) {
    Store s;
    for (uint8_t k = 1; k <= 5; ++k) {
        const std::vector<uint8_t> t = table(40 + k, k);  // odd lengths too: a partial last word
        ASSERT_TRUE(s.store.write(t.data(), t.size()));
        EXPECT_EQ(read_all(s.store), t);
        EXPECT_EQ(s.store.newest(), (k - 1) % 2);  // A, B, A, ...
        EXPECT_EQ(s.store.sequence(s.store.newest()), k);
    }
}

TEST(DualSectorParamStore, ATableLargerThanACopyIsRefusedAndNothingIsErased) {
    Store s;
    const std::vector<uint8_t> old = table(30, 3);
    ASSERT_TRUE(s.store.write(old.data(), old.size()));
    const std::vector<uint8_t> big = table(s.store.capacity() + 1, 9);
    EXPECT_FALSE(s.store.write(big.data(), big.size()));
    EXPECT_EQ(read_all(s.store), old);
}

// The test: power cut at every byte of a save, after the store already holds two
// saves (so the save overwrites a valid older copy); each time the store reads the old table
// or the new one, whole, never nothing and never a mix.
TEST(DualSectorParamStore, APowerCutAtAnyByteOfASaveLeavesTheOldTableOrTheNew) {
    const std::vector<uint8_t> older = table(60, 1);
    const std::vector<uint8_t> old = table(72, 2);
    const std::vector<uint8_t> fresh = table(53, 3);
    // Bytes a whole save touches: the erase of one sector, the words of the table, 4 header words.
    const long save_bytes = 256 + static_cast<long>((fresh.size() + 3) / 4 * 4) + 16;
    int saw_old = 0, saw_new = 0;
    for (long cut = 0; cut <= save_bytes; ++cut) {
        Store s;
        ASSERT_TRUE(s.store.write(older.data(), older.size()));
        ASSERT_TRUE(s.store.write(old.data(), old.size()));
        s.power.budget = cut;
        const bool completed = s.store.write(fresh.data(), fresh.size());
        s.power.budget = -1;  // power back: a new boot reads the store
        DualSectorParamStore rebooted(s.a, s.b);
        const std::vector<uint8_t> got = read_all(rebooted);
        if (got == fresh) {
            ++saw_new;
        } else {
            ASSERT_EQ(got, old) << "cut after " << cut << " bytes";
            ++saw_old;
        }
        EXPECT_EQ(completed, cut == save_bytes) << "cut after " << cut << " bytes";
        if (completed) {
            EXPECT_EQ(got, fresh);
        }
    }
    EXPECT_EQ(saw_new, 1);  // only the whole save, the magic's last byte included, makes it new
    EXPECT_EQ(saw_old, save_bytes);
}

// After a cut save, the next save still goes where it does no harm: the newest valid copy stays.
TEST(DualSectorParamStore, ASaveAfterACutSaveStillKeepsTheNewestCopy) {
    Store s;
    const std::vector<uint8_t> old = table(40, 5);
    ASSERT_TRUE(s.store.write(old.data(), old.size()));  // in A
    s.power.budget = 100;                                // the next save dies in the erase of B
    const std::vector<uint8_t> lost = table(40, 6);
    EXPECT_FALSE(s.store.write(lost.data(), lost.size()));
    s.power.budget = -1;
    EXPECT_EQ(s.store.write_failures(), 1u);
    EXPECT_EQ(read_all(s.store), old);
    const std::vector<uint8_t> next = table(44, 7);
    ASSERT_TRUE(s.store.write(next.data(), next.size()));  // B again, A untouched
    EXPECT_EQ(s.store.newest(), 1);
    EXPECT_EQ(read_all(s.store), next);
}

TEST(DualSectorParamStore, ACorruptCopyIsPassedOverForTheOther) {
    Store s;
    const std::vector<uint8_t> first = table(40, 1);
    const std::vector<uint8_t> second = table(40, 2);
    ASSERT_TRUE(s.store.write(first.data(), first.size()));     // A
    ASSERT_TRUE(s.store.write(second.data(), second.size()));   // B, newer
    s.b.bytes[DualSectorParamStore::kHeaderBytes + 7] ^= 0x10;  // a bit lost in B's table
    EXPECT_EQ(read_all(s.store), first);
}

TEST(DualSectorParamStore, TheSequenceNumberIsComparedAcrossItsWrap) {
    Store s;
    const std::vector<uint8_t> t = table(20, 1);
    ASSERT_TRUE(s.store.write(t.data(), t.size()));
    // Forge A as the copy numbered 0xFFFFFFFF: its successor is numbered 0 and must win.
    s.a.bytes.assign(s.a.bytes.size(), 0xFF);
    ASSERT_TRUE(s.a.program_word(16, 0x01020304u));
    ASSERT_TRUE(s.a.program_word(4, 0xFFFFFFFFu));
    ASSERT_TRUE(s.a.program_word(8, 4u));
    const uint8_t payload[4] = {4, 3, 2, 1};
    ASSERT_TRUE(s.a.program_word(12, core::crc32(payload, 4)));
    ASSERT_TRUE(s.a.program_word(0, DualSectorParamStore::kMagic));
    ASSERT_EQ(s.store.newest(), 0);
    const std::vector<uint8_t> next = table(24, 2);
    ASSERT_TRUE(s.store.write(next.data(), next.size()));
    EXPECT_EQ(s.store.sequence(1), 0u);
    EXPECT_EQ(read_all(s.store), next);
}

TEST(RamSector, BehavesAsNorFlash) {
    alignas(4) static uint8_t bytes[64];
    boards::RamSector<64> sector(bytes);
    ASSERT_TRUE(sector.erase());
    EXPECT_EQ(bytes[0], 0xFF);
    EXPECT_TRUE(sector.program_word(8, 0x12345678u));
    EXPECT_FALSE(sector.program_word(8, 0xFFFFFFFFu));  // bits cannot be set again without an erase
    EXPECT_FALSE(sector.program_word(6, 0u));           // unaligned
    EXPECT_FALSE(sector.program_word(64, 0u));          // past the end
    uint32_t w;
    std::memcpy(&w, bytes + 8, 4);
    EXPECT_EQ(w, 0x12345678u);
}

// The same through the firmware's `param save` / load at boot: a save of three changed
// parameters cut at every byte loads, at the next boot, as the old three values or the new
// three, never as defaults (the table is never lost) and never with some old and some new.
TEST(DualSectorParamStore, ParamSaveCutAtAnyByteBootsWithTheOldOrTheNewValues) {
    static const core::ParamDef defs[] = {
        {"TST_A", core::ParamType::Float, 1.f, 0.f, 100.f, "", ""},
        {"TST_B", core::ParamType::Float, 2.f, 0.f, 100.f, "", ""},
        {"TST_C", core::ParamType::Int32, 3.f, 0.f, 100.f, "", ""},
    };
    const auto set_all = [](core::ParamRegistry& r, float v) {
        EXPECT_EQ(r.set("TST_A", v), core::ParamSetResult::Ok);
        EXPECT_EQ(r.set("TST_B", v + 1.f), core::ParamSetResult::Ok);
        EXPECT_EQ(r.set("TST_C", v + 2.f), core::ParamSetResult::Ok);
    };
    int saw_old = 0, saw_new = 0;
    for (long cut = 0;; ++cut) {
        Store s;
        core::ParamRegistry before;
        ASSERT_TRUE(before.add(defs, 3));
        core::ParamStorage storage(before, s.store);
        set_all(before, 10.f);
        ASSERT_TRUE(storage.save());
        set_all(before, 20.f);
        ASSERT_TRUE(storage.save());  // both sectors hold a table: 10 in A, 20 in B
        set_all(before, 30.f);
        s.power.budget = cut;
        const bool completed = storage.save();
        s.power.budget = -1;

        core::ParamRegistry after;  // the next boot
        ASSERT_TRUE(after.add(defs, 3));
        core::ParamStorage booted(after, s.store);
        const core::ParamLoadReport report = booted.load();
        ASSERT_EQ(report.status, core::ParamLoadReport::Status::Loaded) << "cut after " << cut << " bytes";
        const float a = after.get_float(after.find("TST_A"));
        const float b = after.get_float(after.find("TST_B"));
        const int32_t c = after.get_int(after.find("TST_C"));
        const bool is_old = a == 20.f && b == 21.f && c == 22;
        const bool is_new = a == 30.f && b == 31.f && c == 32;
        ASSERT_TRUE(is_old || is_new) << "cut after " << cut << " bytes: " << a << " " << b << " " << c;
        saw_old += is_old ? 1 : 0;
        saw_new += is_new ? 1 : 0;
        if (completed) break;  // the budget covered the whole save: every earlier cut was tried
    }
    EXPECT_EQ(saw_new, 1);
    EXPECT_GT(saw_old, 256);  // at least every byte of the erase
}
