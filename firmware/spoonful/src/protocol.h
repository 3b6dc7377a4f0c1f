// protocol.h - Spoonful wire protocol v1: the one definition.
//
// The firmware speaks it and the console's core includes this same header (and protocol.cpp)
// from the sketch folder, so the two cannot drift apart. docs/protocol.md explains it in prose.
//
// Shape (GRBL-like):
// - A line starting with '$' is a command. Every other non-empty line is voice text.
// - Every non-empty line gets exactly one final reply, "ok" or "error:N". A command that
//   returns data sends one data line, starting with '$', just before its "ok".
// - Pushes never start with '$', 'o' or 'e': status lines start with '<', events with '['.
// - Real-time bytes act on arrival, are never part of a line and get no reply.
#ifndef SPOONFUL_PROTOCOL_H
#define SPOONFUL_PROTOCOL_H

#include <stdint.h>
#include <stddef.h>

namespace spoonful {
namespace proto {

constexpr uint8_t kVersion = 1;          // bumped on any incompatible change
constexpr uint32_t kDefaultBaud = 9600;  // the HC-06 default; 115200 works unchanged
constexpr uint8_t kLineMax = 63;         // longest accepted line, terminator excluded
constexpr uint8_t kReplyMax = 72;        // longest line the firmware sends, newline included
constexpr uint16_t kPhrasePauseMs = 200; // an unterminated line ends after this much silence
constexpr uint16_t kJogDeadmanMs = 500;  // jogging stops this long after the last jog line
constexpr uint8_t kMaxBowls = 4;
constexpr uint8_t kFoodNameMax = 16;     // characters as stored, folded: a-z, space and '-'
constexpr uint8_t kTelemetryMaxHz = 25;
constexpr uint8_t kTelemetryDefaultHz = 20; // what the console asks for with $T

// Real-time bytes: ASCII control codes that no voice app, terminal line or UTF-8 text carries.
// None of them starts or resumes motion: a stray byte on a noisy line may stop the arm, never
// set it going (resuming takes a whole line, "$R" or a resume word). Any other control byte in
// a line makes the line refused (error:5).
enum Realtime : uint8_t {
    kRtStatus = 0x05, // ENQ: one telemetry line now, even with telemetry off
    kRtStop = 0x18,   // CAN: stop every joint within one servo frame
    kRtReset = 0x19,  // EM: abandon cycle, jog and partial line; hold where the arm is
};
inline bool isRealtime(uint8_t b)
{
    return b == kRtStatus || b == kRtStop || b == kRtReset;
}

// Error codes in "error:N". Their meanings are in docs/protocol.md and errorName().
enum class Error : uint8_t {
    None = 0,
    UnknownCommand = 1, // no such '$' command or setting
    Malformed = 2,      // wrong number of arguments, or not a number where one is needed
    OutOfRange = 3,     // a value outside its range (joint limits included)
    LineTooLong = 4,    // more than kLineMax bytes before the terminator; the line is dropped
    BadByte = 5,        // NUL, a control byte, or a non-ASCII byte in a command
    NoMatch = 6,        // voice text that names no food and no command
    Ambiguous = 7,      // voice text that names two foods equally well
    Busy = 8,           // the arm is in a cycle or a move that this command would disturb
    SensorFault = 9,    // the ZX sensor is missing or failing: no approach to the mouth
    NotReady = 10,      // still in the power-up soft start
    BelowTable = 11,    // the spoon would go below the table plane
    StoreFailed = 12,   // the EEPROM did not read back what was written
    NothingToResume = 13,
    Overrun = 14,       // bytes of the line were lost on reception: it is dropped unread
    AtSpoon = 15,       // the person is at the spoon (or drew back too recently): nothing moves
    BadName = 16,       // a food name that is empty, has no letter, is a command word or another bowl's
    // The setup lock (lock.h): a caregiver code guards what moves the arm by hand or is kept.
    Locked = 17,        // the command needs the caregiver's code: unlock with "$U code" first
    WrongCode = 18,     // "$U code" or "$U old new" with a code that is not the robot's
    TryLater = 19,      // a code sent before the retry delay of the last wrong one ran out
    kLast = TryLater,
};
#if !defined(__AVR__)
const char *errorName(Error e); // a short English name, for logs and the console
#endif

// Cycle and arm state, one letter in telemetry.
enum class State : uint8_t {
    Starting = 'B',   // power-up soft start towards rest
    Idle = 'I',       // holding, ready
    Jogging = 'J',    // moving under jog commands (dead-man)
    Moving = 'M',     // a commanded move to a pose ($G, $H)
    Scooping = 'S',   // bowl: approach, dip, scoop, lift
    Carrying = 'C',   // from the bowl towards the mouth, spoon level
    Approaching = 'A',// the slow last part before the mouth
    AtMouth = 'W',    // waiting for the person to come to the spoon
    Eating = 'E',     // the person is at the spoon; waiting for them to draw back
    Returning = 'R',  // back to rest
    Held = 'H',       // stopped; resume continues, any move command starts afresh
};
bool isState(uint8_t letter);
#if !defined(__AVR__)
const char *stateText(State s); // "Idle", "AtMouth", ... as above, for logs and the console
#endif

// Status flags, 6 bits in telemetry.
enum StatusFlag : uint8_t {
    kFlagPresent = 1 << 0,  // the ZX sensor sees a person within the presence threshold
    kFlagZxOk = 1 << 1,     // the ZX sensor answers and its data are fresh
    kFlagStoreFault = 1 << 2, // the EEPROM was bad at start-up: defaults in use
    kFlagUnsaved = 1 << 3,  // settings changed since the last $W or start-up
    kFlagBowlShift = 4,     // bits 4-5: bowl of the current or last cycle, 0-based
};

// Poses: servo degrees in tenths, one per joint, in the Braccio's order.
constexpr uint8_t kJoints = 6;
enum Joint : uint8_t { Base = 0, Shoulder, Elbow, WristPitch, WristRoll, Gripper };

// Replies and commands. Every line gets one final reply: kReplyOk, or kReplyError then the code.
// A command is kCommandStart, its letter(s), then arguments separated by spaces; a setting is
// read as "$name" and written as "$name=value". Letters are not case-sensitive on the wire;
// these are what clients send.
constexpr char kCommandStart = '$';
// A phone's phrase: "*phrase#" or "*phrase." (a '*' line also ends at either).
constexpr char kPhraseStart = '*';
constexpr char kPhraseEnd = '#';
constexpr char kPhraseEndDot = '.';
constexpr char kAssign = '=';
constexpr char kCmdVersion = 'V';   // handshake; data line "$V spoonful proto=.. fw=.. bowls=.. slots=.."
constexpr char kCmdStatus = 'S';    // data line "$S state=.. j=..,.. z=.. flags=.."
constexpr char kCmdTelemetry = 'T'; // "$T hz"
constexpr char kCmdJog = 'J';       // "$J joint delta"; with kCmdJogPoseSecond, "$JP a1..a6"
constexpr char kCmdJogPoseSecond = 'P';
constexpr char kCmdPose = 'P';      // "$P slot", "$P slot a1..a6", "$P slot here"
constexpr char kCmdGo = 'G';        // "$G slot"
constexpr char kCmdHome = 'H';
constexpr char kCmdFeed = 'F';      // "$F bowl"
constexpr char kCmdStop = 'X';
constexpr char kCmdResume = 'R';
constexpr char kCmdSave = 'W';
constexpr char kCmdLoad = 'L';
constexpr char kCmdDefaults = 'D';
// The setup lock (lock.h, docs/protocol.md "The setup lock"): "$U" locks the session ("ok" if
// no code is set), "$U code" unlocks it, "$U old new" sets, changes or (new "-") removes the
// code, old being "-" while none is set. kCodeCommands are the letters that need an unlocked
// session (all but the read "$P slot"); every "$name=value" needs one too.
constexpr char kCmdUnlock = 'U';
constexpr char kNoCode = '-';
extern const char kCodeCommands[]; // "JPGHWLD", NUL-terminated, in flash on the AVR
constexpr uint8_t kCodeMin = 4, kCodeMax = 8;   // code length: printable ASCII, no spaces, not
                                               // starting with kNoCode
// The lock's clocks count in the millisecond clock's upper bits. An open session locks after
// kLockIdleSteps steps of 65.5 s unused (9.8 to 10.9 min). Each wrong code in a row makes the
// next try wait 2w + 1 steps of 1.024 s where the last one waited w (1, 3, 7 ... 511: about
// 1 s, 3 s, 7 s ... 8.7 min), less the part of a step already gone.
constexpr uint8_t kLockIdleShift = 16, kLockIdleSteps = 10;
constexpr uint8_t kLockRetryShift = 10;
constexpr uint16_t kLockRetryMaxSteps = 511;
// Words of replies and data lines, NUL-terminated, in flash on the AVR (sf_flash_byte).
extern const char kReplyOk[];     // "ok"
extern const char kReplyError[];  // "error:" followed by the code
extern const char kWordHere[];    // "$P slot here": the arm's present pose
extern const char kWordProduct[]; // "spoonful", the second word of the $V data line
// The fields of the $V and $S data lines ("key=value" after the command letter), in order,
// one NUL-separated list each (kVersionFields: "proto", "fw", "bowls", "slots", "state").
// state= is stateChecksum() over the settings, names and poses in RAM, as a signed 16-bit
// number: a console that holds a copy read with the same state= need not read them again.
enum class VersionField : uint8_t { Proto, Firmware, Bowls, Slots, State, kCount };
enum class StatusField : uint8_t { State, Joints, Z, Flags, kCount };
extern const char kVersionFields[];
extern const char kStatusFields[];
// The i-th entry of a NUL-separated list in flash (no bounds: i is from an enum above).
const char *listEntry(const char *list, uint8_t i);
// CRC-16/CCITT-FALSE (polynomial 0x1021, initial 0xFFFF) of n bytes in RAM: $V's state=.
uint16_t stateChecksum(const void *bytes, uint16_t n);

// Pose slots: rest, mouth, then four per bowl in cycle order.
enum BowlPhase : uint8_t { Approach = 0, Dip, Scoop, Lift, kPhases };
constexpr uint8_t kSlotRest = 0;
constexpr uint8_t kSlotMouth = 1;
constexpr uint8_t kFirstBowlSlot = 2; // b1.approach
constexpr uint8_t kSlots = kFirstBowlSlot + kMaxBowls * kPhases;
inline uint8_t bowlSlot(uint8_t bowl0, uint8_t phase)
{
    return static_cast<uint8_t>(kFirstBowlSlot + bowl0 * kPhases + phase);
}
// The bowl's digit in a bowl slot's name: '2' for "b2.dip".
constexpr char slotBowlDigit(uint8_t slot)
{
    return static_cast<char>('1' + (slot - kFirstBowlSlot) / kPhases);
}
// "rest", "mouth", "b1.approach" ... "b4.lift". Returns the slot or -1.
int8_t parseSlot(const char *text, uint8_t length);
// The longest slot name, "b1.approach", with its NUL.
constexpr uint8_t kSlotNameSize = 12;
// Writes the slot's name (NUL-terminated) into out (kSlotNameSize bytes); returns its length.
uint8_t slotName(uint8_t slot, char *out);
// The word of a slot's name in flash: "rest", "mouth", or the phase after "bN." ("approach").
const char *slotWord(uint8_t slot);

// Telemetry, pushed kTelemetryDefaultHz times a second after "$T 20":
//   '<' state flags j1 j2 j3 j4 j5 j6 z '\n'   (18 bytes)
// Each value is 12 bits written as two characters 0x30 + 6 bits, high half first: joint angles
// in tenths of a degree, z the ZX distance 0-240 or 4095 when there is no reading; flags is one
// character 0x30 + 6 bits. At 20 Hz that is 360 bytes/s, 37.5% of a 9600-baud link.
constexpr uint8_t kTelemetryLength = 18;
constexpr uint16_t kNoDistance = 4095;
struct Telemetry {
    State state;
    uint8_t flags;
    int16_t joints[kJoints];
    uint16_t z;
};
void encodeTelemetry(const Telemetry &t, uint8_t *out); // writes kTelemetryLength bytes
// Decodes one line without its newline; false if it is not a well-formed status line.
bool decodeTelemetry(const char *line, size_t length, Telemetry &t);

// Settings, read with "$name" and written with "$name=value" (RAM; "$W" saves to EEPROM).
// All are integers; food names are text. Ranges and defaults live in protocol.cpp.
enum class Setting : uint8_t {
    Speed = 0,  // deg/s, fastest joint of a move (the Braccio library spans 33-100)
    Approach,   // deg/s for the slow last part of the way to the mouth
    Near,       // percent of the way to the mouth taken at the approach speed
    Presence,   // ZX z at or below which a person is at the spoon
    Drawback,   // ms the person must stay away before the arm leaves the mouth
    MouthZ,     // ZX z taught with the mouth pose: closer than this on the way in stops the arm
    Wait,       // s to wait at the mouth for a person before returning; 0 waits for ever
    Bowls,      // bowls in use, 1-4
    Table,      // table plane, tenths of an inch in the base frame; the spoon stays above it
    Off1, Off2, Off3, Off4, // calibration: servo tenths at which DH theta_i is zero
    Dir1, Dir2, Dir3, Dir4, // calibration: +1 or -1, servo direction against DH theta_i
    // Choosing without speech (docs/inputs.md), in InputSettings' order but for $bowls.
    Switches,   // accessibility switches: 0 none, 1 one that scans the bowls, 2 step and serve
    Gestures,   // 1: ZX swipes choose a bowl and a held hover serves it
    Debounce,   // ms a switch contact must hold one level to count
    Hold,       // ms a switch press must be held to stop the arm
    Scan,       // ms the scan offers each bowl
    Dwell,      // ms a hover on the chosen bowl must be held to serve it
    Nod,        // degrees of the spoon's nod toward a bowl it understood, 0: none
    kNumeric,   // the food names follow
    Food1 = kNumeric, Food2, Food3, Food4,
    kCount
};
constexpr uint8_t kNumericSettings = static_cast<uint8_t>(Setting::kNumeric);
constexpr uint8_t kSettings = static_cast<uint8_t>(Setting::kCount);
struct SettingRange {
    int16_t min, max, def;
};
SettingRange settingRange(Setting s);                  // numeric settings only
int16_t settingDefault(Setting s);                     // its def alone (one read of the Uno's flash)
bool settingAccepts(Setting s, int16_t v);             // min <= v <= max, without reading def
int8_t parseSettingName(const char *text, uint8_t length); // -1 if unknown
constexpr uint8_t kSettingNameSize = 9; // the longest setting name ("presence") with its NUL
uint8_t settingName(Setting s, char *out);             // NUL-terminated, kSettingNameSize bytes
const char *settingWord(Setting s);                    // the same name, in flash on the AVR

// Events: pushed lines "[word args]", one per Event, in this order. What follows the word is
// the event's EventArgs; a and b are the arguments Report::event() was given.
enum class Event : uint8_t {
    Boot,        // a = ResetCause: "boot power"
    Ready,
    Store,       // a = StoreStatus: "store blank"
    Zx,          // a = ZxSensor::Fault: "zx ok", "zx fault model"
    VoiceFood,   // a = bowl index: "voice food 2 soup"
    VoiceStop,
    VoiceResume,
    VoiceNone,
    VoiceAmbiguous, // a, b = bowl indices: "voice ambiguous 1 3"
    VoiceEmpty,
    VoiceNegated,   // a phrase with a negation ("no rice", "sin arroz"): nothing moves
    VoiceDamaged,   // a phrase whose bytes are not valid UTF-8: nothing moves
    Cycle,       // a = bowl index, b = CycleEvent: "cycle 2 start"
    MoveDone,
    Stop,
    Resume,
    Reset,
    JogTimeout,
    FaultTable,
    Gesture,     // a = ZxSensor::Gesture: "gesture left"
    Close,       // a move or jog to the mouth held short: the face is closer than the mouth
    // Switches and gestures (docs/inputs.md), in InputKind's order from Press.
    Switch,      // a = switch 0-1, b = 0 press, 1 hold: "switch 1 press"
    Bounce,      // a = switch, b = contact changes filtered: "bounce 1 3"
    Offer,       // a = bowl: the scan offers it, "offer 2 soup"
    ScanEnd,
    Select,      // a = bowl: a switch or a swipe selected it
    Serve,       // a = bowl: a switch, the scan or a hover serves it
    Ignored,     // a = InputIgnored: "ignored mouth", "ignored busy"
    InputError,  // a = bowl, b = proto::Error: a serve refused, "input error 2 15"
    kCount
};
constexpr uint8_t kEvents = static_cast<uint8_t>(Event::kCount);
enum class CycleEvent : uint8_t { Start, Mouth, Eating, Close, Timeout, Done, Abort, kCount };
enum class EventArgs : uint8_t {
    None,     // nothing: "[ready]"
    Word,     // word a of the event's list: "[boot watchdog]"
    BowlName, // bowl a + 1 and its food name: "[voice food 2 soup]"
    TwoBowls, // bowls a + 1 and b + 1: "[voice ambiguous 1 3]"
    BowlWord, // bowl a + 1, then word b of the event's list: "[cycle 2 start]"
    Count,    // a + 1 (a bowl or a switch), then the number b: "[bounce 1 3]"
};
// The event's word ("voice food", "jog timeout"), in flash on the AVR.
const char *eventWord(Event e);
EventArgs eventArgs(Event e);
// Word i of the event's list (the boot causes, store states, ZX faults, cycle steps, gestures),
// in flash on the AVR; entry 0 for an i beyond the list. An entry may be empty: a value that
// is never sent (the gesture None).
const char *eventArgWord(Event e, uint8_t i);
#if !defined(__AVR__)
uint8_t eventArgWordCount(Event e); // 0 for events without a list
// The command words a client may send after kCommandStart ("V", "JP", ...), for the console's
// checks and the document test; count in *n.
const char *const *commandWords(uint8_t *n);
#endif

// Numbers: angles are written with at most one decimal ("90", "90.5", "-12.5").
// Parses into tenths; false on anything else or beyond +/-3276.7.
bool parseDeci(const char *text, uint8_t length, int16_t &out);
// Whether text (not NUL-terminated, any case) is the NUL-terminated lower-case word in flash.
bool equalsFlash(const char *text, uint8_t length, const char *flashWord);
// Plain integers; false on anything else or beyond the int32 range.
bool parseInt(const char *text, uint8_t length, int32_t &out);
// The same text read in 16 bits, for the firmware: false exactly where parseInt() is, and a
// value beyond +-32759 read as +-32767. No setting or argument reaches that far, so a clamped
// value is out of range where the true one is, and the Uno needs no 32-bit arithmetic.
bool parseClamped(const char *text, uint8_t length, int16_t &out);
// Formats tenths as above into out (at least 8 bytes); returns the length.
uint8_t formatDeci(int16_t tenths, char *out);

} // namespace proto
} // namespace spoonful

#endif
