#pragma once
#include <cstdint>

#include "firmware/core/params.hpp"
#include "hal/param_store.hpp"

namespace core {

// The stored form of the parameter table: a header (magic, format version, entry count, CRC-32
// over the entries) then one record per non-default parameter: its name and its value's bits.
// Saving by name, not index, keeps a store valid when a firmware update adds parameters.
struct ParamLoadReport {
    enum class Status : uint8_t { Loaded,
                                  Empty,
                                  BadMagic,
                                  BadVersion,
                                  Truncated,
                                  BadCrc };
    Status status = Status::Empty;
    uint16_t applied = 0;
    uint16_t unknown = 0;   // names this firmware does not have: skipped
    uint16_t rejected = 0;  // values outside today's range: skipped, default kept
};

class ParamStorage {
public:
    static constexpr uint32_t kMagic = 0x50434431;  // "PCD1"
    static constexpr uint16_t kVersion = 1;

    ParamStorage(ParamRegistry& registry, hal::ParamStore& store) : registry_(registry), store_(store) {}

    // False when the store is too small or refuses the write.
    bool save();
    // Anything but Loaded or Empty resets every parameter to its default, so a corrupt store
    // never leaves a half-applied table.
    ParamLoadReport load();

    static const char* describe(ParamLoadReport::Status status);

private:
    ParamRegistry& registry_;
    hal::ParamStore& store_;
};

}  // namespace core
