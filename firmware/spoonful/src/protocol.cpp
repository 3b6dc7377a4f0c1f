// protocol.cpp - the tables of wire protocol v1 and their look-ups: setting names and ranges,
// slot names, event words, reply words and data-line fields. The numbers and the telemetry line
// are coded in protocol_codec.cpp. Compiled into the firmware and into the console's core alike.
#include "codegen.h" // first: see codegen.h
#include "protocol.h"
#include "platform.h"

#if !defined(__AVR__)
#include <string.h>
#endif

namespace spoonful {
namespace proto {

namespace {

// Setting names in proto::Setting order, NUL-separated; the ranges of the numeric ones in the
// same order. Kept in flash on the AVR (a list rather than fixed 9-byte names: 63 bytes less).
const char kSettingNames[] SF_FLASH = "speed\0approach\0near\0presence\0drawback\0mouthz\0wait\0bowls\0"
                                      "table\0off1\0off2\0off3\0off4\0dir1\0dir2\0dir3\0dir4\0"
                                      "switches\0gestures\0debounce\0hold\0scan\0dwell\0nod\0"
                                      "food1\0food2\0food3\0food4";
const SettingRange kSettingRows[] SF_FLASH = {
    {10, 180, 120},    // speed
    {5, 90, 45},       // approach
    {0, 90, 30},       // near
    {1, 240, 80},      // presence
    {200, 10000, 1500}, // drawback
    {0, 240, 30},      // mouthz
    {0, 600, 0},       // wait
    {1, 4, 3},         // bowls
    {-100, 200, 0},    // table
    {-1800, 1800, 900}, // off1
    {-1800, 1800, 0},  // off2
    {-1800, 1800, 900}, // off3
    {-1800, 1800, 900}, // off4
    {-1, 1, 1},        // dir1
    {-1, 1, 1},        // dir2
    {-1, 1, 1},        // dir3
    {-1, 1, 1},        // dir4
    {0, 2, 0},         // switches
    {0, 1, 0},         // gestures
    {5, 100, 20},      // debounce
    {500, 5000, 1500}, // hold
    {500, 10000, 2500}, // scan
    {300, 5000, 1000}, // dwell
    {0, 10, 3},        // nod (nod.h kNodMaxDegrees)
};
static_assert(sizeof(kSettingRows) / sizeof(kSettingRows[0]) == kNumericSettings, "one row per numeric setting");

// The slots' words: rest and mouth, then the phases that follow "bN." in BowlPhase order.
const char kSlotWords[] SF_FLASH = "rest\0mouth\0approach\0dip\0scoop\0lift";
constexpr uint8_t kFirstPhaseWord = 2;

// The events' words in Event order, NUL-separated.
const char kEventWords[] SF_FLASH = "boot\0ready\0store\0zx\0voice food\0voice stop\0voice resume\0"
                                    "voice none\0voice ambiguous\0voice empty\0voice negated\0voice damaged\0cycle\0move done\0"
                                    "stop\0resume\0reset\0jog timeout\0fault table\0gesture\0close\0"
                                    "switch\0bounce\0offer\0scan end\0select\0serve\0ignored\0input error";
// The events' word lists, one after another, each ended by kListEnd; entry i is what argument i
// prints. Boot: ResetCause (Software is never sent); Store: StoreStatus; Zx: ZxSensor::Fault;
// Cycle: CycleEvent; Gesture: ZxSensor::Gesture (None is never sent); Switch: press, hold;
// Ignored: InputIgnored (0 is never sent).
const char kListEnd = '\1';
enum : uint8_t { kBootList, kStoreList, kZxList, kCycleList, kGestureList, kSwitchList, kIgnoredList };
const char kEventLists[] SF_FLASH = "power\0watchdog\0reset\0" "\1"
                                    "ok\0blank\0header\0checksum\0content\0" "\1"
                                    "fault none\0ok\0fault model\0fault data\0" "\1"
                                    "start\0mouth\0eating\0close\0timeout\0done\0abort\0" "\1"
                                    "\0right\0left\0up\0hover\0" "\1"
                                    "press\0hold\0" "\1"
                                    "\0mouth\0busy\0" "\1";
// Each event's EventArgs (low 3 bits) and word list (the bits above).
constexpr uint8_t row(EventArgs a, uint8_t list = 0) { return static_cast<uint8_t>(static_cast<uint8_t>(a) | list << 3); }
const uint8_t kEventRows[kEvents] SF_FLASH = {
    row(EventArgs::Word, kBootList), row(EventArgs::None), row(EventArgs::Word, kStoreList),
    row(EventArgs::Word, kZxList), row(EventArgs::BowlName), row(EventArgs::None), row(EventArgs::None),
    row(EventArgs::None), row(EventArgs::TwoBowls), row(EventArgs::None),
    row(EventArgs::None), row(EventArgs::None), // voice negated, voice damaged
    row(EventArgs::BowlWord, kCycleList), row(EventArgs::None), row(EventArgs::None), row(EventArgs::None),
    row(EventArgs::None), row(EventArgs::None), row(EventArgs::None), row(EventArgs::Word, kGestureList),
    row(EventArgs::None),
    row(EventArgs::BowlWord, kSwitchList), row(EventArgs::Count), row(EventArgs::BowlName), // switch, bounce, offer
    row(EventArgs::None), row(EventArgs::BowlName), row(EventArgs::BowlName),               // scan end, select, serve
    row(EventArgs::Word, kIgnoredList), row(EventArgs::Count),                            // ignored, input error
};

uint8_t eventRow(Event e) { return sf_flash_byte(&kEventRows[static_cast<uint8_t>(e)]); }

// The start of the event's word list.
const char *eventList(Event e)
{
    const char *p = kEventLists;
    for (uint8_t list = eventRow(e) >> 3; list > 0;)
        if (sf_flash_byte(p++) == kListEnd)
            --list;
    return p;
}

char lower(char c) { return (c >= 'A' && c <= 'Z') ? static_cast<char>(c - 'A' + 'a') : c; }

} // namespace

bool equalsFlash(const char *text, uint8_t length, const char *flashName)
{
    for (uint8_t i = 0; i < length; ++i) {
        char n = static_cast<char>(sf_flash_byte(flashName + i));
        if (n == 0 || lower(text[i]) != n)
            return false;
    }
    return sf_flash_byte(flashName + length) == 0;
}

namespace {

uint8_t copyFlash(const char *flashName, char *out)
{
    uint8_t n = 0;
    while ((out[n] = static_cast<char>(sf_flash_byte(flashName + n))) != 0)
        ++n;
    return n;
}

} // namespace

const char kReplyOk[] SF_FLASH = "ok";
const char kReplyError[] SF_FLASH = "error:";
const char kWordHere[] SF_FLASH = "here";
const char kWordProduct[] SF_FLASH = "spoonful";
const char kVersionFields[] SF_FLASH = "proto\0fw\0bowls\0slots\0state";
const char kStatusFields[] SF_FLASH = "state\0j\0z\0flags";
const char kCodeCommands[] SF_FLASH = {kCmdJog, kCmdPose, kCmdGo, kCmdHome, kCmdSave, kCmdLoad, kCmdDefaults, 0};

const char *listEntry(const char *list, uint8_t i)
{
    while (i-- > 0)
        while (sf_flash_byte(list++) != 0) {
        }
    return list;
}

namespace {

// The index of text among the first count entries of a NUL-separated list in flash, or -1.
int8_t findEntry(const char *list, uint8_t count, const char *text, uint8_t length)
{
    for (uint8_t i = 0; i < count; ++i, list = listEntry(list, 1))
        if (equalsFlash(text, length, list))
            return static_cast<int8_t>(i);
    return -1;
}

} // namespace

const char *eventWord(Event e) { return listEntry(kEventWords, static_cast<uint8_t>(e)); }

EventArgs eventArgs(Event e) { return static_cast<EventArgs>(eventRow(e) & 7); }

const char *eventArgWord(Event e, uint8_t i)
{
    const char *first = eventList(e);
    const char *p = first;
    while (i-- > 0) {
        while (sf_flash_byte(p++) != 0) {
        }
        if (sf_flash_byte(p) == kListEnd)
            return first;
    }
    return p;
}

#if !defined(__AVR__)
uint8_t eventArgWordCount(Event e)
{
    const EventArgs a = eventArgs(e);
    if (a != EventArgs::Word && a != EventArgs::BowlWord)
        return 0;
    uint8_t n = 0;
    for (const char *p = eventList(e); *p != kListEnd; p += strlen(p) + 1)
        ++n;
    return n;
}

const char *const *commandWords(uint8_t *n)
{
    static const char kVersionWord[] = {kCmdVersion, 0}, kStatusWord[] = {kCmdStatus, 0},
                      kTelemetryWord[] = {kCmdTelemetry, 0}, kJogWord[] = {kCmdJog, 0},
                      kJogPoseWord[] = {kCmdJog, kCmdJogPoseSecond, 0}, kPoseWord[] = {kCmdPose, 0},
                      kGoWord[] = {kCmdGo, 0}, kHomeWord[] = {kCmdHome, 0}, kFeedWord[] = {kCmdFeed, 0},
                      kStopWord[] = {kCmdStop, 0}, kResumeWord[] = {kCmdResume, 0},
                      kSaveWord[] = {kCmdSave, 0}, kLoadWord[] = {kCmdLoad, 0},
                      kDefaultsWord[] = {kCmdDefaults, 0}, kUnlockWord[] = {kCmdUnlock, 0};
    static const char *const kWords[] = {kVersionWord, kStatusWord, kTelemetryWord, kJogWord,
                                         kJogPoseWord, kPoseWord, kGoWord, kHomeWord, kFeedWord,
                                         kStopWord, kResumeWord, kSaveWord, kLoadWord, kDefaultsWord,
                                         kUnlockWord};
    *n = static_cast<uint8_t>(sizeof kWords / sizeof kWords[0]);
    return kWords;
}

// Error names in Error order, from None.
const char kErrorNames[] = "none\0unknown command\0malformed\0out of range\0line too long\0bad byte\0"
                           "no match\0ambiguous\0busy\0sensor fault\0not ready\0below table\0"
                           "store failed\0nothing to resume\0overrun\0person at the spoon\0bad food name\0"
                           "locked\0wrong code\0try later";

const char *errorName(Error e)
{
    if (static_cast<uint8_t>(e) > static_cast<uint8_t>(Error::kLast))
        return "unknown error";
    return listEntry(kErrorNames, static_cast<uint8_t>(e));
}
#endif

#if !defined(__AVR__)
const char *stateText(State s)
{
    switch (s) {
    case State::Starting: return "Starting";
    case State::Idle: return "Idle";
    case State::Jogging: return "Jogging";
    case State::Moving: return "Moving";
    case State::Scooping: return "Scooping";
    case State::Carrying: return "Carrying";
    case State::Approaching: return "Approaching";
    case State::AtMouth: return "AtMouth";
    case State::Eating: return "Eating";
    case State::Returning: return "Returning";
    case State::Held: return "Held";
    }
    return "Unknown";
}
#endif

bool isState(uint8_t c)
{
    switch (c) {
    case 'B': case 'I': case 'J': case 'M': case 'S': case 'C':
    case 'A': case 'W': case 'E': case 'R': case 'H':
        return true;
    default:
        return false;
    }
}

int8_t parseSlot(const char *text, uint8_t length)
{
    // bN.phase
    if (length >= 4 && lower(text[0]) == 'b' && text[2] == '.' && text[1] >= '1' && text[1] <= '0' + kMaxBowls) {
        const int8_t p = findEntry(listEntry(kSlotWords, kFirstPhaseWord), kPhases, text + 3,
                                   static_cast<uint8_t>(length - 3));
        return p < 0 ? p : static_cast<int8_t>(bowlSlot(static_cast<uint8_t>(text[1] - '1'), static_cast<uint8_t>(p)));
    }
    return findEntry(kSlotWords, kFirstPhaseWord, text, length); // rest, mouth
}

const char *slotWord(uint8_t slot)
{
    if (slot >= kFirstBowlSlot)
        slot = static_cast<uint8_t>(kFirstPhaseWord + (slot - kFirstBowlSlot) % kPhases);
    return listEntry(kSlotWords, slot);
}

uint8_t slotName(uint8_t slot, char *out)
{
    if (slot >= kSlots) {
        out[0] = 0;
        return 0;
    }
    uint8_t n = 0;
    if (slot >= kFirstBowlSlot) {
        out[n++] = 'b';
        out[n++] = slotBowlDigit(slot);
        out[n++] = '.';
    }
    return static_cast<uint8_t>(n + copyFlash(slotWord(slot), out + n));
}

SettingRange settingRange(Setting s)
{
    SettingRange r = {0, 0, 0}; // the food names: text, no range
    if (static_cast<uint8_t>(s) < kNumericSettings) {
        const SettingRange *row = &kSettingRows[static_cast<uint8_t>(s)];
        r.min = static_cast<int16_t>(sf_flash_word(&row->min));
        r.max = static_cast<int16_t>(sf_flash_word(&row->max));
        r.def = static_cast<int16_t>(sf_flash_word(&row->def));
    }
    return r;
}

int16_t settingDefault(Setting s) { return static_cast<int16_t>(sf_flash_word(&kSettingRows[static_cast<uint8_t>(s)].def)); }

bool settingAccepts(Setting s, int16_t v)
{
    const SettingRange *row = &kSettingRows[static_cast<uint8_t>(s)];
    return v >= static_cast<int16_t>(sf_flash_word(&row->min)) && v <= static_cast<int16_t>(sf_flash_word(&row->max));
}

int8_t parseSettingName(const char *text, uint8_t length) { return findEntry(kSettingNames, kSettings, text, length); }

const char *settingWord(Setting s) { return listEntry(kSettingNames, static_cast<uint8_t>(s)); }

uint8_t settingName(Setting s, char *out) { return copyFlash(settingWord(s), out); }

} // namespace proto
} // namespace spoonful
