// libFuzzer target: a parameter store image at boot, any bytes. The input is split in two
// halves, the two copies of a DualSectorParamStore on RAM sectors; the firmware's loader then
// reads whatever the store offers into a registry of float and integer parameters. Nothing may
// crash, and every value the loader applied must be inside its parameter's range.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <cstring>

#include "boards/common/dual_sector_param_store.hpp"
#include "boards/common/ram_sector.hpp"
#include "firmware/core/param_storage.hpp"
#include "firmware/core/params.hpp"

namespace {
constexpr uint32_t kCopy = 512;
const core::ParamDef kDefs[] = {
    {"FZ_GAIN", core::ParamType::Float, 1.f, 0.f, 10.f, "", ""},
    {"FZ_SPEED", core::ParamType::Float, 2.f, -5.f, 5.f, "m/s", ""},
    {"FZ_COUNT", core::ParamType::Int32, 3.f, 0.f, 100.f, "", ""},
    {"FZ_MODE", core::ParamType::Int32, 0.f, -1.f, 1.f, "", ""},
};
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    alignas(4) static uint8_t a[kCopy];
    alignas(4) static uint8_t b[kCopy];
    std::memset(a, 0xFF, kCopy);
    std::memset(b, 0xFF, kCopy);
    const size_t half = size / 2;
    std::memcpy(a, data, half < kCopy ? half : kCopy);
    std::memcpy(b, data + half, size - half < kCopy ? size - half : kCopy);
    boards::RamSector<kCopy> sa(a);
    boards::RamSector<kCopy> sb(b);
    boards::DualSectorParamStore store(sa, sb);
    core::ParamRegistry registry;
    if (!registry.add(kDefs, 4)) std::abort();
    core::ParamStorage storage(registry, store);
    storage.load();
    for (size_t k = 0; k < registry.size(); ++k) {
        const core::ParamHandle h = registry.at(k);
        const core::ParamDef& d = registry.def(h);
        const float v = d.type == core::ParamType::Float ? registry.get_float(h) : static_cast<float>(registry.get_int(h));
        if (!(v >= d.min_value && v <= d.max_value)) std::abort();  // NaN fails too
    }
    return 0;
}
