// taughtcycle.cpp - see taughtcycle.h.
#include "taughtcycle.h"

#include <QCoreApplication>

#include <algorithm>

#include "profile.h"

namespace spoonful {

using proto::Setting;

int bowlsInUse(const Settings &s)
{
    return qBound(1, int(s.value(Setting::Bowls)), int(proto::kMaxBowls));
}

double tableInchesOf(const Settings &s) { return s.value(Setting::Table) / 10.0; }

PathRules pathRulesOf(const Settings &s)
{
    PathRules r;
    r.tableInches = tableInchesOf(s);
    return r;
}

ServoPose poseOf(const Settings &s, uint8_t slot)
{
    ServoPose p{};
    if (slot < proto::kSlots)
        std::copy(s.poses[slot], s.poses[slot] + proto::kJoints, p.begin());
    return p;
}

ServoPose poseOf(const proto::Telemetry &t)
{
    ServoPose p{};
    std::copy(t.joints, t.joints + proto::kJoints, p.begin());
    return p;
}

QVector<PathPoint> taughtCycle(const Settings &s, uint8_t bowl0, int replaceSlot,
                               const ServoPose &replacement)
{
    QVector<PathPoint> points;
    if (bowl0 >= proto::kMaxBowls)
        return points;
    auto add = [&](uint8_t slot, bool carrying) {
        PathPoint p;
        const bool replaced = slot == replaceSlot;
        p.pose = replaced ? replacement : poseOf(s, slot);
        p.name = replaced ? QCoreApplication::translate("spoonful::TaughtCycle", "%1 (new)")
                                 .arg(slotName(slot))
                           : slotName(slot);
        p.carrying = carrying;
        points << p;
    };
    add(proto::kSlotRest, false);
    for (uint8_t phase = 0; phase < proto::kPhases; ++phase)
        add(proto::bowlSlot(bowl0, phase), phase == proto::Lift); // lift -> mouth carries food
    add(proto::kSlotMouth, false);
    add(proto::kSlotRest, false);
    return points;
}

QVector<uint8_t> bowlsUsing(const Settings &s, uint8_t slot)
{
    QVector<uint8_t> bowls;
    if (slot == proto::kSlotRest || slot == proto::kSlotMouth) {
        for (int b = 0; b < bowlsInUse(s); ++b)
            bowls << uint8_t(b);
    } else if (slot < proto::kSlots) {
        bowls << uint8_t((slot - 2) / proto::kPhases);
    }
    return bowls;
}

PathCheck checkTaughtPose(const Settings &s, uint8_t slot, const ServoPose &pose, double pitchTolerance)
{
    PathRules rules = pathRulesOf(s);
    rules.pitchTolerance = pitchTolerance;
    PathCheck none;
    if (slot >= proto::kSlots) {
        none.ok = false;
        none.reason = QCoreApplication::translate("spoonful::TaughtCycle", "there is no such pose slot");
        return none;
    }
    for (uint8_t bowl0 : bowlsUsing(s, slot)) {
        PathCheck c = checkPath(taughtCycle(s, bowl0, slot, pose), rules, calibrationOf(s));
        if (!c.ok) {
            c.reason = QCoreApplication::translate("spoonful::TaughtCycle", "bowl %1: %2").arg(bowl0 + 1).arg(c.reason);
            return c;
        }
    }
    return none;
}

} // namespace spoonful
