// settings.cpp - the factory settings and the checks every stored or received field passes.
//
// The default poses come from tools/default_poses.py (inverse kinematics on the paper's Table II
// geometry with arm.h's default calibration); the numeric defaults and ranges come from
// proto::settingRange(), so the wire and the store share one definition. Constant tables sit in
// flash on the AVR (SF_FLASH): the Uno has 2 KB of SRAM and the Settings struct takes 318 bytes.
#include "codegen.h" // first: see codegen.h
#include "settings.h"

#include "arm.h"
#include "platform.h"
#include "voice.h"

namespace spoonful {

namespace {

using proto::kJoints;
using proto::kMaxBowls;
using proto::kPhases;
using proto::Setting;

// Spoon targets below are in inches in the arm's vertical plane (r from the base axis, z above
// the table) and spoon pitch in degrees (0 = level, negative = tip down). Every pose holds the
// spoon with the wrist roll at 90 and the gripper closed on the handle.
constexpr int16_t kRoll = 900;
constexpr int16_t kGripClosed = 730;

// Rest and mouth, facing the person (base 90): base, shoulder, elbow, wrist pitch.
const int16_t kFixedPoses[2][4] SF_FLASH = {
    // rest: r 7.5, z 11.0, pitch +5. Shoulder leant back and forearm upright keep the 12 in
    // spoon over the base, about 7.5 in short of the mouth and 10 in above the table.
    {900, 1570, 210, 70},
    // mouth: r 15.0, z 12.0, pitch 0 (shoulder upright, elbow-up).
    {900, 900, 530, 370},
};

// One bowl's cycle; every bowl sits at the same radius (about 18.5 in), only the base turns.
// The elbow's 0-180 range keeps the wrist at least 7.07 in from the shoulder, so a nearly level
// spoon near the table reaches no closer than r = 19 in: the bowls cannot be nearer.
// Shoulder, elbow, wrist pitch (elbow-up solutions: the arm stays above the table).
const int16_t kBowlPhases[kPhases][3] SF_FLASH = {
    {740, 310, 550},  // approach: r 17.5, z 5.0, pitch -20, above the bowl centre
    {550, 500, 400},  // dip:      r 17.5, z 1.5, pitch -35, into the food
    {390, 90, 1270},  // scoop:    r 19.5, z 1.75, pitch -5, dragged outward, levelling
    {580, 180, 1040}, // lift:     r 19.5, z 6.0, pitch 0 exactly, level for the carry
};

// Base servo of bowls 1-4: two on the left, one on the right, the fourth (not in use by default,
// bowls = 3) on the far right.
const int16_t kBowlBase[kMaxBowls] SF_FLASH = {1500, 1800, 300, 0};

const char kDefaultFoods[kMaxBowls][7] SF_FLASH = {"rice", "soup", "yogurt", "bread"};

int16_t flashWord(const int16_t *p) { return static_cast<int16_t>(sf_flash_word(p)); }

__attribute__((noinline)) void setPose(int16_t *pose, int16_t base, const int16_t *arm3Flash)
{
    pose[proto::Base] = base;
    pose[proto::Shoulder] = flashWord(arm3Flash);
    pose[proto::Elbow] = flashWord(arm3Flash + 1);
    pose[proto::WristPitch] = flashWord(arm3Flash + 2);
    pose[proto::WristRoll] = kRoll;
    pose[proto::Gripper] = kGripClosed;
}

bool isDirection(Setting s)
{
    return s == Setting::Dir1 || s == Setting::Dir2 || s == Setting::Dir3 || s == Setting::Dir4;
}

bool isNameChar(char c) { return (c >= 'a' && c <= 'z') || c == ' ' || c == '-'; }

} // namespace

void loadDefaults(Settings &s)
{
    for (uint8_t i = 0; i < 2; ++i)
        setPose(s.poses[i], flashWord(&kFixedPoses[i][0]), &kFixedPoses[i][1]);
    for (uint8_t b = 0; b < kMaxBowls; ++b)
        for (uint8_t p = 0; p < kPhases; ++p)
            setPose(s.poses[proto::bowlSlot(b, p)], flashWord(&kBowlBase[b]), kBowlPhases[p]);

    loadDefaultValues(s.values);

    // Whole arrays, so the bytes after the NUL are zero and the stored image is canonical.
    char *name = s.foods[0];
    const char *food = kDefaultFoods[0];
    for (uint8_t b = 0; b < kMaxBowls; ++b, food += sizeof kDefaultFoods[0])
        for (uint8_t c = 0; c <= proto::kFoodNameMax; ++c)
            *name++ = c < sizeof kDefaultFoods[0] ? static_cast<char>(sf_flash_byte(food + c)) : 0;
}

void loadDefaultValues(int16_t values[proto::kNumericSettings])
{
    for (uint8_t i = 0; i < proto::kNumericSettings; ++i)
        values[i] = proto::settingDefault(static_cast<Setting>(i));
}

bool validPose(const int16_t pose[proto::kJoints])
{
    for (uint8_t j = 0; j < kJoints; ++j)
        if (!arm::withinLimits(j, pose[j]))
            return false;
    return true;
}

bool validValue(Setting s, int16_t value)
{
    if (static_cast<uint8_t>(s) >= proto::kNumericSettings)
        return false; // food names are text, and anything past them is no setting
    if (isDirection(s))
        return value == -1 || value == 1; // 0 would flatten a joint to one angle
    return proto::settingAccepts(s, value);
}

bool validValue(Setting s, int32_t value)
{
    return value >= -32768 && value <= 32767 && validValue(s, static_cast<int16_t>(value));
}

bool validFoodName(const char *text, uint8_t length)
{
    if (length > proto::kFoodNameMax)
        return false;
    if (length > 0 && (text[0] == ' ' || text[length - 1] == ' '))
        return false;
    for (uint8_t i = 0; i < length; ++i)
        if (!isNameChar(text[i]))
            return false;
    return true;
}

NameProblem foodNameProblem(const Settings &s, uint8_t bowl0, const char *name, uint8_t length)
{
    if (length == 0)
        return NameProblem::Empty;
    if (length > proto::kFoodNameMax)
        return NameProblem::TooLong;
    if (!validFoodName(name, length))
        return NameProblem::BadChar;
    // Read the name as the matcher reads a phrase: if it hears "stop" or "resume" in it, so
    // would it in every order of that food; if it hears no word at all (only spaces and
    // hyphens), nobody can order it.
    voice::Kind heard = voice::match(name, length, nullptr, 0).kind;
    if (heard == voice::Kind::Empty)
        return NameProblem::NoLetter;
    if (heard == voice::Kind::Stop || heard == voice::Kind::Resume)
        return NameProblem::CommandWord;
    if (heard == voice::Kind::Negated)
        return NameProblem::Negation;
    const char *other = s.foods[0];
    for (uint8_t b = 0; b < kMaxBowls; ++b, other += sizeof s.foods[0]) {
        if (b == bowl0)
            continue;
        uint8_t i = 0;
        while (i < length && other[i] == name[i])
            ++i;
        if (i == length && other[i] == 0)
            return NameProblem::Duplicate;
    }
    return NameProblem::None;
}

bool validSettings(const Settings &s)
{
    for (uint8_t slot = 0; slot < proto::kSlots; ++slot)
        if (!validPose(s.poses[slot]))
            return false;
    for (uint8_t i = 0; i < proto::kNumericSettings; ++i)
        if (!validValue(static_cast<Setting>(i), s.values[i]))
            return false;
    const char *name = s.foods[0];
    for (uint8_t b = 0; b < kMaxBowls; ++b, name += sizeof s.foods[0]) {
        uint8_t length = 0;
        while (length <= proto::kFoodNameMax && name[length] != 0)
            ++length;
        if (length > proto::kFoodNameMax || foodNameProblem(s, b, name, length) != NameProblem::None)
            return false; // no NUL inside the array, or a name that voice could not order
    }
    return true;
}

} // namespace spoonful
