// robot.h - the whole feeding robot behind the hardware seam.
//
// The sketch and the simulator do the same two things: construct a Robot on their Hal, call
// begin() once after reset, then poll() as often as they can. poll() never blocks: it reads
// the serial input, steps the motion once per servo frame, reads the ZX sensor and the
// accessibility switches (docs/inputs.md) and runs the feeding cycle.
#ifndef SPOONFUL_ROBOT_H
#define SPOONFUL_ROBOT_H

#include <stdint.h>
#include "board.h"
#include "protocol.h"
#include "settings.h"
#include "store.h"
#include "zx.h"
#include "motion.h"
#include "lineinput.h"
#include "report.h"
#include "feeding.h"
#include "lock.h"
#include "inputs.h"
#include "nod.h"

namespace spoonful {

// Every member starts as zero bytes, with constant initializers only: the sketch's static Robot is
// then constant-initialized into .bss and costs the Uno no start-up code (it cost 460 bytes of
// flash as a constructor of zero stores). begin() gives everything its real first value.
class Robot {
public:
    void begin(Board &hal);
    void poll();

    // Observers for the host build (simulator, tests). The wire protocol is the interface.
    proto::State state() const { return feeding_.state(); }
    const Settings &settings() const { return store_.settings(); }
    const int16_t *commanded() const { return motion_.output(); }
    const ZxSensor &zx() const { return zx_; }
    StoreStatus storeStatus() const { return store_.status(); }

    void telemetry(proto::Telemetry &t, uint32_t now) const;

    // What a command line may reach (commands.cpp): each part keeps its own rules.
    Board &hal() { return *hal_; }
    Report &report() { return report_; }
    FeedingCycle &feeding() { return feeding_; }
    SettingsStore &store() { return store_; }
    const Motion &motion() const { return motion_; }
    Lock &lock() { return lock_; } // zero bytes, locked: every start locks the session
    void stop(uint32_t now);
    void setTelemetryRate(uint8_t hz) { telemetryHz_ = hz; }

private:
    void realtime(uint8_t b, uint32_t now);
    void catchUpFrame(uint32_t now);
    void rewriteServos();
    void onFrame(uint32_t now);
    void sendTelemetry(uint32_t now);
    // Switches and gestures: what they saw this pass, and the intents they hand over.
    void pollInputs(ZxSensor::Gesture g, uint32_t now);
    void serve(uint8_t bowl0, uint32_t now);
    void feedServed(uint32_t now);
    // The nod (nod.h): started where the arm is still and away from the face, stepped each frame
    // as a track of the motion, so that whatever comes next starts from where the spoon is.
    // Only while no nod is under way (nodKind_ 0: each caller checks), as it sets the nod's
    // fields before its checks.
    bool nod(NodKind kind, uint8_t bowl0, uint32_t now);
    void nodFrame(uint32_t now);
    void endNod() { nodKind_ = serve_ = 0; }
    uint8_t statusFlags(uint32_t now) const;
    struct Retained {
        bool cycle;
        uint8_t bowl;
        int16_t pose[proto::kJoints];
    };
    bool retainedRead(Retained &out);
    void retainedWrite();

    Board *hal_ = nullptr;
    SettingsStore store_;
    ZxSensor zx_;
    Motion motion_;
    LineInput input_;
    Report report_;
    FeedingCycle feeding_;
    Lock lock_;
    Inputs inputs_;
    uint8_t nodKind_ = 0;      // NodKind + 1 of the nod under way, 0: none
    uint8_t nodSize_ = 0;      // its size, degrees (as checked when it began)
    uint8_t serve_ = 0;        // bowl + 1 of a serve waiting for its nod, 0: none
    int8_t nodBase_ = 0, nodWrist_ = 0; // its directions
    uint16_t nodAt_ = 0;       // when it began, ms (low 16 bits)
    int16_t nodFrom_[2] = {};  // base and wrist pitch where it began
    uint16_t lastFrame_ = 0;
    uint8_t telemetryHz_ = 0;
    uint32_t lastTelemetry_ = 0;
    uint32_t startedAt_ = 0;
    bool statusRequested_ = false;
};

} // namespace spoonful

#endif
