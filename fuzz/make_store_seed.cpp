// make_store_seed - writes the seeds of corpus/fuzz_store: the factory settings as storeSave
// writes them (valid.bin), and the same image with the table plane at 20 in, sealed by the
// target (table200.bin: checksum good, content bad, issue 8). Usage: make_store_seed DIR
#include <cstdio>
#include <string>

#include "ram_hal.h"
#include "settings.h"
#include "store.h"

using namespace spoonful;

namespace {
bool write(const std::string &path, uint8_t flags, const std::vector<uint8_t> &image)
{
    FILE *f = std::fopen(path.c_str(), "wb");
    if (!f)
        return false;
    std::fputc(flags, f);
    std::fwrite(image.data(), 1, storeBytes(), f); // the rest of the chip is blank anyway
    return std::fclose(f) == 0;
}
} // namespace

int main(int argc, char **argv)
{
    if (argc != 2) {
        std::fprintf(stderr, "usage: %s DIR\n", argv[0]);
        return 2;
    }
    spoonful::sim::RamHal hal;
    Settings s;
    loadDefaults(s);
    if (!storeSave(hal, s))
        return 1;
    std::string dir = argv[1];
    std::vector<uint8_t> table = hal.eeprom;
    // The values follow the 7-byte header and the poses (int16 LE each).
    const size_t at = 7 + proto::kSlots * proto::kJoints * 2 + 2 * static_cast<size_t>(proto::Setting::Table);
    table[at] = 200;
    table[at + 1] = 0;
    return write(dir + "/valid.bin", 0, hal.eeprom) && write(dir + "/table200.bin", 1, table) ? 0 : 1;
}
