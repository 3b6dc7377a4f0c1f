// commands_settings.cpp - the commands that read and change what the robot keeps: "$name",
// "$name=value" (settings and food names) and "$P" (poses). Each value is checked in full, then
// against the table plane, before the settings' owner (SettingsStore) is told of the edit.
#include "codegen.h" // first: see codegen.h
#include "command_run.h"

#include "kinematics.h"
#include "settings.h"
#include "store.h"

#include <string.h>

namespace spoonful {

using proto::Error;
using proto::Setting;

Error CommandRun::setting(const Parsed &p)
{
    int8_t id = proto::parseSettingName(p.name.p, p.name.n);
    if (id < 0)
        return Error::UnknownCommand;
    SettingsStore &store = r_.store();
    Settings &s = store.edit();
    Setting which = static_cast<Setting>(id);
    bool food = id >= proto::kNumericSettings;
    uint8_t bowl = static_cast<uint8_t>(id - proto::kNumericSettings);
    Report &out = r_.report();
    if (!p.assign) {
        if (p.count != 0)
            return Error::Malformed;
        out.start(proto::kCommandStart);
        out.add(proto::settingWord(which));
        out.addChar(proto::kAssign);
        if (food)
            out.addRam(s.foods[bowl], proto::kFoodNameMax);
        else
            out.addInt(s.value(which));
        out.send();
        return Error::None;
    }
    if (food) {
        char name[proto::kFoodNameMax + 1];
        if (p.value.n > proto::kFoodNameMax)
            return Error::OutOfRange;
        for (uint8_t i = 0; i <= proto::kFoodNameMax; ++i) // NUL-padded, as stored
            name[i] = i < p.value.n ? lower(p.value.p[i]) : 0;
        NameProblem why = foodNameProblem(s, bowl, name, p.value.n);
        if (why == NameProblem::BadChar)
            return Error::OutOfRange;
        if (why != NameProblem::None)
            return Error::BadName;
        if (!editable())
            return notEditable();
        memcpy(s.foods[bowl], name, sizeof name);
        store.edited();
        return Error::None;
    }
    int16_t v;
    if (!proto::parseClamped(p.value.p, p.value.n, v))
        return Error::Malformed;
    if (!validValue(which, v))
        return Error::OutOfRange;
    if (!editable())
        return notEditable();
    int16_t old = s.values[id];
    s.values[id] = static_cast<int16_t>(v);
    // The table plane and the calibration decide where "above the table" is: refuse a value
    // that would leave the arm, or any taught pose, below it.
    if (which >= Setting::Table && which <= Setting::Dir4 && !posesAboveTable(s, r_.motion().output())) {
        s.values[id] = old;
        return Error::BelowTable;
    }
    if (old != s.values[id])
        store.edited();
    return Error::None;
}

Error CommandRun::pose(const Parsed &p)
{
    if (p.count == 0)
        return Error::Malformed;
    int8_t slot = proto::parseSlot(p.args[0].p, p.args[0].n);
    if (slot < 0)
        return Error::OutOfRange;
    SettingsStore &store = r_.store();
    Settings &s = store.edit();
    if (p.count == 1) {
        Report &out = r_.report();
        out.start(proto::kCommandStart);
        out.addChar(proto::kCmdPose);
        out.addChar(' ');
        if (slot >= proto::kFirstBowlSlot) { // "bN." and the phase, as proto::slotName() has it
            out.addChar('b');
            out.addChar(proto::slotBowlDigit(static_cast<uint8_t>(slot)));
            out.addChar('.');
        }
        out.add(proto::slotWord(static_cast<uint8_t>(slot)));
        for (uint8_t j = 0; j < proto::kJoints; ++j) {
            out.addChar(' ');
            out.addDeci(s.pose(static_cast<uint8_t>(slot))[j]);
        }
        out.send();
        return Error::None;
    }
    int16_t pose[proto::kJoints];
    bool here = p.count == 2 && is(p.args[1], proto::kWordHere);
    if (here) {
        memcpy(pose, r_.motion().output(), sizeof pose);
    } else if (p.count != 1 + proto::kJoints || !parsePose(p.args + 1, pose)) {
        return Error::Malformed;
    }
    if (!validPose(pose))
        return Error::OutOfRange;
    if (!aboveTable(s, pose))
        return Error::BelowTable;
    if (!editable() || (here && r_.motion().moving()))
        return notEditable();
    memcpy(s.poses[slot], pose, sizeof pose);
    if (here && slot == proto::kSlotMouth) {
        // Teaching the mouth also teaches how close the face is there; a little margin below it
        // keeps sensor noise from stopping every approach.
        uint16_t z = r_.zx().z(now_);
        if (z != proto::kNoDistance)
            s.values[static_cast<uint8_t>(Setting::MouthZ)] = static_cast<int16_t>(z > 5 ? z - 5 : 1);
    }
    store.edited();
    return Error::None;
}

} // namespace spoonful
