// commands.cpp - a line's dispatch, its voice and motion commands and the data lines of $V and
// $S: see commands.h and docs/protocol.md. What the robot keeps is read and written in
// commands_settings.cpp.
#include "codegen.h" // first: see codegen.h
#include "commands.h"

#include "command_run.h"
#include "platform.h"
#include "settings.h"
#include "voice.h"

#include <string.h>

namespace spoonful {

using proto::Error;
using proto::Setting;

namespace {

const char kFirmwareVersion[] SF_FLASH = "0.1.0";

// By voice::Kind: Food, Stop, Resume, None, Ambiguous, Empty, Negated, Damaged.
const uint8_t kVoiceEvents[] SF_FLASH = {
    uint8_t(Event::VoiceFood), uint8_t(Event::VoiceStop), uint8_t(Event::VoiceResume),
    uint8_t(Event::VoiceNone), uint8_t(Event::VoiceAmbiguous), uint8_t(Event::VoiceEmpty),
    uint8_t(Event::VoiceNegated), uint8_t(Event::VoiceDamaged)};
const uint8_t kVoiceErrors[] SF_FLASH = {
    uint8_t(Error::None), uint8_t(Error::None), uint8_t(Error::None), uint8_t(Error::NoMatch),
    uint8_t(Error::Ambiguous), uint8_t(Error::NoMatch), uint8_t(Error::NoMatch), uint8_t(Error::BadByte)};
static_assert(sizeof kVoiceEvents == uint8_t(voice::Kind::Damaged) + 1, "one event per kind");
} // namespace

void Commands::execute(Robot &robot, const LineInput::Line &line, uint32_t now)
{
    CommandRun run(robot, now);
    if (line.error != Error::None) {
        // A damaged line is never executed, but a stop word in it still stops (rule 9).
        if (line.stopWord) {
            robot.report().event(Event::VoiceStop);
            robot.stop(now);
        }
        robot.report().reply(line.error);
    }
    else if (line.kind == LineInput::Kind::Voice)
        run.voice(line);
    else
        run.command(line);
}

void CommandRun::voice(const LineInput::Line &line)
{
    const char *foods[proto::kMaxBowls];
    const Settings &s = r_.settings();
    uint8_t bowls = static_cast<uint8_t>(s.value(Setting::Bowls));
    for (uint8_t i = 0; i < proto::kMaxBowls; ++i)
        foods[i] = i < bowls ? s.foods[i] : nullptr; // no bowl: no score (voice::match)
    voice::Match m = voice::match(line.text, line.length, foods, proto::kMaxBowls);
    // What each voice::Kind reports, and its reply unless it starts something.
    const uint8_t k = static_cast<uint8_t>(m.kind);
    r_.report().event(static_cast<Event>(sf_flash_byte(&kVoiceEvents[k])), m.food, m.other);
    Error e = static_cast<Error>(sf_flash_byte(&kVoiceErrors[k]));
    if (m.kind == voice::Kind::Stop)
        r_.stop(now_);
    else if (m.kind == voice::Kind::Resume)
        e = resume(r_, now_);
    else if (m.kind == voice::Kind::Food)
        e = r_.feeding().feed(m.food, now_);
    r_.report().reply(e);
}

void CommandRun::command(const LineInput::Line &line)
{
    Parsed p = parse(line.text, line.length);
    Error e = p.tooMany ? Error::Malformed : run(p);
    r_.report().reply(e);
}

namespace {
// The command letters are protocol.h's; the dispatch compares them folded to lower case.
constexpr char cmd(char letter) { return static_cast<char>(letter | 0x20); }
} // namespace

Error CommandRun::run(const Parsed &p)
{
    const Token &n = p.name;
    FeedingCycle &f = r_.feeding();
    const char c = n.n > 0 ? lower(n.p[0]) : 0;
    // The setup lock's gate, before anything else is looked at (lock.h).
    if (needsCode(p, c) && !r_.lock().allows(r_.hal(), now_))
        return Error::Locked;
    if (n.n > 2 || p.assign)
        return setting(p);
    if (n.n == 2 && !(c == cmd(proto::kCmdJog) && lower(n.p[1]) == cmd(proto::kCmdJogPoseSecond)))
        return Error::UnknownCommand; // "$JP" is the only two-letter command: the switch's jog
    // One switch on the letter, and one check for the commands that take no arguments: the
    // cheapest dispatch in the Uno's flash.
    switch (c) {
    case cmd(proto::kCmdVersion): case cmd(proto::kCmdStatus): case cmd(proto::kCmdStop):
    case cmd(proto::kCmdResume): case cmd(proto::kCmdHome): case cmd(proto::kCmdSave):
    case cmd(proto::kCmdLoad): case cmd(proto::kCmdDefaults):
        if (p.count != 0)
            return Error::Malformed;
        break;
    default:
        break;
    }
    switch (c) {
    case cmd(proto::kCmdVersion): return version();
    case cmd(proto::kCmdStatus): return status();
    case cmd(proto::kCmdPose): return pose(p);
    case cmd(proto::kCmdJog): return jog(r_, now_, p);
    case cmd(proto::kCmdStop):
        r_.stop(now_);
        return Error::None;
    case cmd(proto::kCmdResume): return resume(r_, now_);
    case cmd(proto::kCmdHome): return f.home(now_);
    case cmd(proto::kCmdUnlock): return unlock(p);
    case cmd(proto::kCmdTelemetry): {
        int16_t hz;
        if (p.count != 1 || !proto::parseClamped(p.args[0].p, p.args[0].n, hz))
            return Error::Malformed;
        if (hz < 0 || hz > proto::kTelemetryMaxHz)
            return Error::OutOfRange;
        r_.setTelemetryRate(static_cast<uint8_t>(hz));
        return Error::None;
    }
    case cmd(proto::kCmdFeed): {
        int16_t bowl;
        if (p.count != 1 || !proto::parseClamped(p.args[0].p, p.args[0].n, bowl))
            return Error::Malformed;
        if (bowl < 1 || bowl > proto::kMaxBowls)
            return Error::OutOfRange;
        return f.feed(static_cast<uint8_t>(bowl - 1), now_);
    }
    case cmd(proto::kCmdGo): {
        if (p.count != 1)
            return Error::Malformed;
        int8_t slot = proto::parseSlot(p.args[0].p, p.args[0].n);
        return slot < 0 ? Error::OutOfRange : f.goTo(static_cast<uint8_t>(slot), now_);
    }
    case cmd(proto::kCmdSave):
        // EEPROM writes take 3.4 ms a byte and block: only while the arm stands still.
        if (r_.motion().moving())
            return Error::Busy;
        return r_.store().save(r_.hal()) ? Error::None : Error::StoreFailed;
    case cmd(proto::kCmdLoad):
        if (!editable() || r_.motion().moving())
            return notEditable();
        // Check before touching the settings in RAM: a bad store must not cost the edits.
        if (storeCheck(r_.hal()) != StoreStatus::Ok)
            return Error::StoreFailed;
        if (!r_.store().keepsAbove(r_.hal(), true, r_.motion().output()))
            return Error::BelowTable;
        return r_.store().load(r_.hal()) == StoreStatus::Ok ? Error::None : Error::StoreFailed;
    case cmd(proto::kCmdDefaults):
        if (!editable())
            return notEditable();
        if (!r_.store().keepsAbove(r_.hal(), false, r_.motion().output()))
            return Error::BelowTable;
        r_.store().defaults();
        return Error::None;
    default:
        return Error::UnknownCommand;
    }
}

// During the soft start what the robot keeps may not change for the reason every other command
// gives then, "not ready", rather than "busy, stop first", which no stop would mend. Otherwise a
// cycle or a move is under way.
Error CommandRun::notEditable() const
{
    return r_.feeding().state() == proto::State::Starting ? Error::NotReady : Error::Busy;
}

// "$R" and a resume word alike.
Error CommandRun::resume(Robot &r, uint32_t now)
{
    Error e = r.feeding().resume(now);
    if (e == Error::None)
        r.report().event(Event::Resume);
    return e;
}

// Every write, and the commands of kCodeCommands but a pose read ("$P slot"), need the code.
bool CommandRun::needsCode(const Parsed &p, char c) const
{
    if (p.assign)
        return true;
    if (p.name.n > 2 || (c == cmd(proto::kCmdPose) && p.count == 1))
        return false;
    for (const char *l = proto::kCodeCommands; sf_flash_byte(l) != 0; ++l)
        if (cmd(static_cast<char>(sf_flash_byte(l))) == c)
            return true;
    return false;
}

// "$U": lock now; "$U code": unlock; "$U old new": set, change or remove the code. During the
// soft start (state B, the first 4.5 s after power-up or a reset, which take hands on the robot)
// the old code is not asked for: the way back in from a forgotten one. Nothing sends the code.
Error CommandRun::unlock(const Parsed &p)
{
    return r_.lock().command(r_.hal(), p, !r_.motion().moving(), r_.feeding().state() == proto::State::Starting, now_);
}

// The data lines' words and field names are protocol.h's (kWordProduct, kVersionFields,
// kStatusFields), so the console reads them from the same definition.
Error CommandRun::version()
{
    using proto::VersionField;
    Report &out = r_.report();
    out.start(proto::kCommandStart);
    out.addChar(proto::kCmdVersion);
    out.addChar(' ');
    out.add(proto::kWordProduct);
    out.addField(proto::kVersionFields, uint8_t(VersionField::Proto));
    out.addInt(proto::kVersion);
    out.addField(proto::kVersionFields, uint8_t(VersionField::Firmware));
    out.add(kFirmwareVersion);
    out.addField(proto::kVersionFields, uint8_t(VersionField::Bowls));
    out.addInt(proto::kMaxBowls);
    out.addField(proto::kVersionFields, uint8_t(VersionField::Slots));
    out.addInt(proto::kSlots);
    out.addField(proto::kVersionFields, uint8_t(VersionField::State));
    out.addInt(static_cast<int16_t>(proto::stateChecksum(&r_.settings(), sizeof(Settings))));
    out.send();
    return Error::None;
}

Error CommandRun::status()
{
    using proto::StatusField;
    proto::Telemetry t;
    r_.telemetry(t, now_);
    Report &out = r_.report();
    out.start(proto::kCommandStart);
    out.addChar(proto::kCmdStatus);
    out.addField(proto::kStatusFields, uint8_t(StatusField::State));
    out.addChar(static_cast<char>(t.state));
    out.addField(proto::kStatusFields, uint8_t(StatusField::Joints));
    for (uint8_t j = 0; j < proto::kJoints; ++j) {
        if (j)
            out.addChar(',');
        out.addDeci(t.joints[j]);
    }
    out.addField(proto::kStatusFields, uint8_t(StatusField::Z));
    out.addInt(t.z);
    out.addField(proto::kStatusFields, uint8_t(StatusField::Flags));
    out.addInt(t.flags);
    out.send();
    return Error::None;
}

Error CommandRun::jog(Robot &r, uint32_t now, const Parsed &p)
{
    int16_t target[proto::kJoints];
    FeedingCycle &f = r.feeding();
    const int16_t *base = f.state() == proto::State::Jogging ? f.jogTarget() : r.motion().output();
    memcpy(target, base, sizeof target);
    if (p.name.n == 2) { // $JP a1..a6
        if (p.count != proto::kJoints || !parsePose(p.args, target))
            return Error::Malformed;
    } else { // $J joint delta
        int16_t joint;
        int16_t delta;
        if (p.count != 2 || !proto::parseClamped(p.args[0].p, p.args[0].n, joint) ||
            !proto::parseDeci(p.args[1].p, p.args[1].n, delta))
            return Error::Malformed;
        if (joint < 1 || joint > proto::kJoints || delta < -1800 || delta > 1800)
            return Error::OutOfRange;
        target[joint - 1] = static_cast<int16_t>(target[joint - 1] + delta);
    }
    if (!validPose(target))
        return Error::OutOfRange;
    return f.jog(target, now);
}

} // namespace spoonful
