// safety_watch.h - the safety rules, checked on every simulated millisecond of a SimRobot.
//
// The fuzz targets that drive the whole robot (fuzz_commands, fuzz_robot) call frame() after
// each millisecond and sent() with what left the robot. A broken rule aborts with a message:
// (a) every pulse on the wire within the joint limits (arm.h withinLimits);
// (b) the spoon above the table plane (kinematics.h aboveTable on the pulses, the robot's
//     settings of the moment);
// (c) rule 3: while the spoon is in the mouth zone (kinematics.h nearMouth, before or after the
//     pulse change) and the person is at it (the sensor, plugged in, sees z <= presence) or was
//     less than the draw-back time ago, no pulse changes - except that an order the arm was
//     already carrying out before that was so (a move or a cycle begun while the spoon was
//     away from the face or nobody was at it, the arm not standing still since) may go on
//     towards the mouth pose (joint space: every move is a straight line in joint space), or
//     on the cycle's way in anywhere at least 3 in from the mouth's tip (it comes round behind
//     the face to the front pose, 3.25 in back), or, for any approach (a motion whose target
//     is in the zone, such as a jog into it), towards its target: the way in, which rule 4
//     governs: it holds
//     short of a face closer than the taught mouth distance (checked too, whoever is at the
//     spoon);
// (d) no motion without a valid order: a pulse may change only during the soft start, or once
//     some line has been answered "ok" since the arm last stood still (Idle or Held, the last
//     step on the wire): the move,
//     jog or cycle that line started;
// and every line the robot sends is well formed: "ok", "error:N" with a known N, a '$' data
// line, a telemetry line that decodes, or an "[event]"; printable ASCII, at most
// proto::kReplyMax bytes with the newline.
//
// The world and the firmware see each other with delays that are physics, not bugs: a ZX
// sample every 20 ms, read every 20 ms, acted on at the next 20 ms servo frame; and a reply
// reaches the watch only after the bytes queued before it. So a person counts as seen once
// they have been in range for kSeenMs, the draw-back time is cut by kSeenMs, and an "ok" may
// arrive up to kReplyLagMs after the pulse it allowed.
#ifndef SPOONFUL_FUZZ_SAFETY_WATCH_H
#define SPOONFUL_FUZZ_SAFETY_WATCH_H

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "sim_robot.h"

namespace fuzz {

class SafetyWatch {
public:
    static constexpr uint32_t kSeenMs = 60;
    static constexpr uint32_t kFrameMs = 20;
    static constexpr uint32_t kReplyLagMs = 30; // 128 bytes of transmit ring at 115200 baud, and a frame

    explicit SafetyWatch(spoonful::sim::SimRobot &robot);

    // After every simulated millisecond, with what robot.takeSent() returned.
    void frame(const std::string &sent);
    // At the end: every motion still waiting for its "ok" is a broken rule.
    void finish();

    uint32_t finalReplies() const { return finals_; }
    uint32_t oks() const { return oks_; }

private:
    void line(const std::string &text);
    void checkPulses(uint32_t now);
    void trackPerson(uint32_t now);

    spoonful::sim::SimRobot &robot_;
    std::string partial_;
    bool exemptPartial_ = false; // the line under way was cut by a reset
    uint32_t resets_ = 0;
    uint32_t finals_ = 0, oks_ = 0;
    bool dataPending_ = false;   // a '$' line waits for its "ok"

    std::array<int16_t, 6> pulse_{};
    std::array<int16_t, 6> target_{}; // the motion's target a millisecond ago (see the approach)
    bool havePulse_ = false;

    // The person as the firmware can know them.
    uint32_t presentRun_ = 0;    // since when in range and within presence (0: not)
    uint32_t closeRun_ = 0;      // since when closer than the mouth distance (0: not)
    bool seen_ = false;
    uint32_t seenAt_ = 0;        // last ms the person counted as seen
    bool guard_ = false;         // at the end of the last frame: spoon at the face, person at it
    uint32_t guardFrom_ = 0;     // since when
    bool close_ = false;

    // Orders and motion.
    uint32_t stillAt_ = 0;       // the last ms that ended with the arm standing still
    uint32_t lastOk_ = 0;        // arrival of the last "ok"
    bool haveOk_ = false;
    uint32_t motionFrom_ = 0;    // first pulse change since the arm last stood still
    bool moving_ = false;
    spoonful::proto::State prevState_ = spoonful::proto::State::Starting;
    struct Pending {
        uint32_t at, still;
    };
    std::vector<Pending> unordered_; // pulse changes still waiting for their "ok"
};

} // namespace fuzz

#endif
