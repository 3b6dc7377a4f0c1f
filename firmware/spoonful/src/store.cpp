// store.cpp - the settings in the EEPROM: layout v3 (v1 and v2 still load), CRC-16, write
// order, read-back check.
//
// docs/eeprom.md describes the layout and why the writes come in the order they do. The image is
// produced and parsed byte by byte, with no buffer (the Uno's SRAM is 2 KB): the payload of
// layout v3 is the Settings struct's own bytes, which the static_asserts below hold to it on
// every compiler (no padding, little-endian words).
#include "codegen.h" // first: see codegen.h
#include "store.h"
#include "kinematics.h"

#include <stddef.h>
#include <string.h>

namespace spoonful {

namespace {

using proto::kFoodNameMax;
using proto::kJoints;
using proto::kMaxBowls;
using proto::kNumericSettings;
using proto::kSlots;

// Header at address 0: 'S' 'F', layout version, payload length (LE), CRC of the payload (LE).
constexpr uint8_t kMagic0 = 'S';
constexpr uint8_t kMagic1 = 'F';
constexpr uint8_t kLayoutVersion = 3;
// Older layouts still load, and are saved as the present one: v1 had names of 11 characters,
// v1 and v2 had the 17 values up to dir4 (the settings of switches and gestures take their
// defaults).
constexpr uint8_t kValuesV2 = 17;
constexpr uint8_t kFoodBytesV1 = 12;
constexpr uint8_t kVersionWriting = 0; // marks the image invalid while a save is under way
constexpr uint16_t kAddrVersion = 2;
constexpr uint16_t kHeaderBytes = 7;

constexpr uint8_t kFoodBytes = kFoodNameMax + 1; // fixed 17 bytes, NUL-padded
constexpr uint16_t kPoseBytes = kSlots * kJoints * 2;
constexpr uint16_t kValueBytes = kNumericSettings * 2;
constexpr uint16_t kPayloadBytes = kPoseBytes + kValueBytes + kMaxBowls * kFoodBytes;
constexpr uint16_t kTotalBytes = kHeaderBytes + kPayloadBytes;
static_assert(kFoodBytes == 17 && kPayloadBytes == 332, "layout v3: docs/eeprom.md");

// Settings holds the payload of layout v3 byte for byte: the poses, the values (int16_t arrays,
// no padding, little-endian on the AVR and the host alike) and then the names, so the image is
// read and written through the struct's own bytes (less of the Uno's flash than word by word).
static_assert(offsetof(Settings, values) == offsetof(Settings, poses) + sizeof(Settings::poses),
              "the values follow the poses");
static_assert(offsetof(Settings, poses) == 0 && offsetof(Settings, foods) == kPoseBytes + kValueBytes &&
                  sizeof(Settings) == kPayloadBytes,
              "Settings is the payload of layout v3");
static_assert(__BYTE_ORDER__ == __ORDER_LITTLE_ENDIAN__, "the image's words are little-endian");
const uint8_t *bytes(const Settings &s) { return reinterpret_cast<const uint8_t *>(&s); }

// CRC-16/CCITT-FALSE: polynomial 0x1021, initial 0xFFFF, no reflection, no final xor.
// Bitwise rather than a 512-byte table: flash matters more than the microseconds here.
__attribute__((noinline)) uint16_t crcUpdate(uint16_t crc, uint8_t byte)
{
    crc = static_cast<uint16_t>(crc ^ (static_cast<uint16_t>(byte) << 8));
    for (uint8_t bit = 0; bit < 8; ++bit)
        crc = (crc & 0x8000) ? static_cast<uint16_t>((crc << 1) ^ 0x1021)
                             : static_cast<uint16_t>(crc << 1);
    return crc;
}

// Byte i of the payload that s serialises to. Food names are written up to their NUL and as
// zeros after it, so the image does not depend on stale bytes behind a shorter name.
uint8_t payloadByte(const Settings &s, uint16_t i)
{
    constexpr uint16_t kFoodStart = kPoseBytes + kValueBytes;
    if (i >= kFoodStart) {
        const uint16_t at = static_cast<uint16_t>((i - kFoodStart) % kFoodBytes);
        for (uint16_t c = static_cast<uint16_t>(i - at); c < i; ++c)
            if (bytes(s)[c] == 0)
                return 0;
    }
    return bytes(s)[i];
}

uint16_t payloadCrc(const Settings &s)
{
    uint16_t crc = 0xFFFF;
    for (uint16_t i = 0; i < kPayloadBytes; ++i)
        crc = crcUpdate(crc, payloadByte(s, i));
    return crc;
}

uint8_t headerByte(uint16_t i, uint16_t crc)
{
    switch (i) {
    case 0: return kMagic0;
    case 1: return kMagic1;
    case 2: return kLayoutVersion;
    case 3: return static_cast<uint8_t>(kPayloadBytes & 0xFF);
    case 4: return static_cast<uint8_t>(kPayloadBytes >> 8);
    case 5: return static_cast<uint8_t>(crc & 0xFF);
    default: return static_cast<uint8_t>(crc >> 8);
    }
}

uint8_t imageByte(const Settings &s, uint16_t crc, uint16_t address)
{
    return address < kHeaderBytes ? headerByte(address, crc)
                                  : payloadByte(s, static_cast<uint16_t>(address - kHeaderBytes));
}

bool storeHolds(Board &hal, const Settings &s, uint16_t crc)
{
    for (uint16_t a = 0; a < kTotalBytes; ++a)
        if (hal.storeRead(a) != imageByte(s, crc, a))
            return false;
    return true;
}

// Writes only a byte that differs: an EEPROM cell lasts about 100,000 erase/write cycles, and a
// write takes 3.3 ms on the Uno, long enough that the watchdog is kicked for each one.
void update(Board &hal, uint16_t address, uint8_t value)
{
    if (hal.storeRead(address) == value)
        return;
    hal.storeWrite(address, value);
    hal.watchdogKick();
}

// n bytes of the EEPROM from address on.
void readBytes(Board &hal, void *to, uint16_t address, uint16_t n)
{
    uint8_t *p = static_cast<uint8_t *>(to);
    while (n-- > 0)
        *p++ = hal.storeRead(address++);
}

// What an image of an older layout holds: fewer values, shorter names; the poses sit where they
// always did. With the header it was read from (in the caller's frame: checkImage() then needs
// none of its own).
struct Layout {
    uint8_t values, nameBytes;
    uint8_t header[kHeaderBytes];
};

// The image's header and CRC, and its layout.
StoreStatus checkImage(Board &hal, Layout &l)
{
    if (hal.storeSize() < kTotalBytes)
        return StoreStatus::BadHeader; // this board cannot hold layout v2 at all
    uint8_t *h = l.header;
    readBytes(hal, h, 0, kHeaderBytes);
    uint8_t all = 0xFF; // every header byte ANDed: 0xFF only if all are (a blank EEPROM)
    for (uint8_t i = 0; i < kHeaderBytes; ++i)
        all &= h[i];
    if (all == 0xFF)
        return StoreStatus::Blank;
    const uint8_t v = h[2];
    l.values = kNumericSettings;
    l.nameBytes = kFoodBytes;
    if (v < kLayoutVersion) {
        l.values = kValuesV2;
        if (v == 1)
            l.nameBytes = kFoodBytesV1;
    }
    const uint16_t length = static_cast<uint16_t>(kPoseBytes + 2 * l.values + kMaxBowls * l.nameBytes);
    if (h[0] != kMagic0 || h[1] != kMagic1 || v == 0 || v > kLayoutVersion ||
        static_cast<uint16_t>(h[3] | (h[4] << 8)) != length)
        return StoreStatus::BadHeader;
    uint16_t crc = 0xFFFF;
    for (uint16_t i = 0; i < length; ++i)
        crc = crcUpdate(crc, hal.storeRead(static_cast<uint16_t>(kHeaderBytes + i)));
    if (crc != static_cast<uint16_t>(h[5] | (h[6] << 8)))
        return StoreStatus::BadChecksum;
    return StoreStatus::Ok;
}

void readPayload(Board &hal, Settings &s, const Layout &l)
{
    loadDefaultValues(s.values); // for the values an older layout did not have
    memset(s.foods, 0, sizeof s.foods); // and the name bytes
    uint16_t n = static_cast<uint16_t>(kPoseBytes + 2 * l.values);
    readBytes(hal, &s, kHeaderBytes, n);
    for (uint8_t b = 0; b < kMaxBowls; ++b, n = static_cast<uint16_t>(n + l.nameBytes))
        readBytes(hal, s.foods[b], static_cast<uint16_t>(kHeaderBytes + n), l.nameBytes);
}

} // namespace

StoreStatus storeLoad(Board &hal, Settings &s)
{
    // The checksum is computed straight from the EEPROM, so s is only written once the image is
    // known to be whole; a checksum-good image is then parsed into s and checked field by field.
    Layout l;
    StoreStatus status = checkImage(hal, l);
    if (status == StoreStatus::Ok) {
        readPayload(hal, s, l);
        if (!validSettings(s) || !posesAboveTable(s))
            status = StoreStatus::BadContent;
    }
    if (status != StoreStatus::Ok)
        loadDefaults(s);
    return status;
}

bool storeSave(Board &hal, const Settings &s)
{
    // Settings that would load as BadContent are not worth a write: keep what is stored.
    if (hal.storeSize() < kTotalBytes || !validSettings(s) || !posesAboveTable(s))
        return false;
    uint16_t crc = payloadCrc(s);
    if (storeHolds(hal, s, crc))
        return true; // nothing to write: no cell is worn by a repeated $W

    // Mark the image invalid (one of an older layout too), so that no torn write below can
    // leave something that loads.
    if (hal.storeRead(kAddrVersion) <= kLayoutVersion)
        update(hal, kAddrVersion, kVersionWriting);
    // The payload, then the header with the version byte last: the image is valid again only
    // once every other byte is in place (docs/eeprom.md: why this order).
    for (uint16_t a = kHeaderBytes; a < kTotalBytes; ++a)
        update(hal, a, payloadByte(s, static_cast<uint16_t>(a - kHeaderBytes)));
    for (uint16_t a = 0; a < kHeaderBytes; ++a)
        if (a != kAddrVersion)
            update(hal, a, headerByte(a, crc));
    update(hal, kAddrVersion, kLayoutVersion);

    // Read everything back: a worn cell or a failing chip shows here, not at the next boot.
    return storeHolds(hal, s, crc);
}

StoreStatus storeCheck(Board &hal)
{
    Layout l;
    return checkImage(hal, l);
}

namespace {

// Over the defaults: an image of an older layout holds the first kValuesV2 only.
void readValues(Board &hal, int16_t values[kNumericSettings])
{
    const uint8_t n = hal.storeRead(kAddrVersion) == kLayoutVersion ? kNumericSettings : kValuesV2;
    readBytes(hal, values, kHeaderBytes + kPoseBytes, static_cast<uint16_t>(2 * n));
}

} // namespace

void storeReadValues(Board &hal, int16_t values[kNumericSettings])
{
    loadDefaultValues(values);
    readValues(hal, values);
}

uint16_t storeBytes() { return kTotalBytes; }

// A table plane above a taught pose would make the robot refuse every move, even the one to
// rest, and the very setting that would mend it.
bool posesAboveTable(const Settings &s, const int16_t *arm)
{
    if (arm && !aboveTable(s, arm))
        return false;
    for (uint8_t slot = 0; slot < kSlots; ++slot)
        if (!aboveTable(s, s.pose(slot)))
            return false;
    return true;
}

bool SettingsStore::save(Board &hal)
{
    if (!storeSave(hal, settings_))
        return false;
    unsaved_ = false;
    status_ = StoreStatus::Ok;
    return true;
}

StoreStatus SettingsStore::load(Board &hal)
{
    status_ = storeLoad(hal, settings_);
    unsaved_ = false;
    return status_;
}

// The new set's poses are above its plane (the store and the defaults see to that). Only the
// values decide it, so they alone are tried in place and put back.
bool SettingsStore::keepsAbove(Board &hal, bool fromStore, const int16_t *arm)
{
    int16_t *values = settings_.values;
    int16_t kept[kNumericSettings];
    memcpy(kept, values, sizeof kept);
    loadDefaultValues(values);
    if (fromStore)
        readValues(hal, values);
    bool above = aboveTable(settings_, arm);
    memcpy(values, kept, sizeof kept);
    return above;
}

} // namespace spoonful
