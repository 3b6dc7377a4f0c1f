// tst_zx.cpp - the ZX sensor driver (zx.cpp) against the register-level simulated sensor
// (sim_zx.cpp), joined by a test bus that stands in for the Hal's I2C and clock.
//
// Both sides are the real code. The bus double adds only what a bus can do to them: nothing at
// the address, NACKs on the next few transactions, and corrupted ZPOS or REGVER bytes.
#include <QtTest>

#include <cstring>

#include "protocol.h"
#include "ram_hal.h"
#include "sim_zx.h"
#include "zx.h"

using spoonful::ZxSensor;
using spoonful::sim::SimZxSensor;
using Fault = ZxSensor::Fault;
using Gesture = ZxSensor::Gesture;

namespace spoonful {
// Readable QCOMPARE failures (found by argument-dependent lookup).
char *toString(const ZxSensor::Fault &f)
{
    static const char *const names[] = {"None", "NoAnswer", "WrongModel", "BadData"};
    const unsigned i = static_cast<unsigned>(f);
    return qstrdup(i < 4 ? names[i] : "?");
}
char *toString(const ZxSensor::Gesture &g)
{
    static const char *const names[] = {"None", "Right", "Left", "Up", "Hover"};
    const unsigned i = static_cast<unsigned>(g);
    return qstrdup(i < 5 ? names[i] : "?");
}
} // namespace spoonful

namespace {

constexpr uint8_t kStatus = 0x00, kDre = 0x01, kDrcfg = 0x02, kGesture = 0x04, kXpos = 0x08,
                  kZpos = 0x0A, kRegver = 0xFE, kModel = 0xFF;
constexpr uint8_t kDav = 0x01, kOvf = 0x02, kSwp = 0x04, kHover = 0x08, kHvg = 0x10;

// The Hal as far as the driver uses it: a settable clock and an I2C bus with the simulated
// sensor at 0x10 and nothing anywhere else; the rest is the RAM-backed seam's.
class TestBus final : public spoonful::sim::RamHal {
public:
    explicit TestBus(SimZxSensor *sensor) : RamHal(64), device(sensor) {}

    uint32_t now = 0;
    SimZxSensor *device;      // at 0x10; nullptr: nothing there
    int failNext = 0;         // NACK this many transactions to 0x10
    int zOverride = -1;       // >= 0: a glitching part, every ZPOS read returns this
    int regverOverride = -1;  // >= 0: a part with another register map version
    uint32_t reads[256] = {}; // read attempts at 0x10, per register
    uint32_t writes = 0;      // write attempts at 0x10
    uint32_t wireBytes = 0;   // bytes clocked on the bus for 0x10 (address bytes included)

    uint32_t millis() override { return now; }
    uint16_t servoFrame() override { return static_cast<uint16_t>(now / 20); }

    bool i2cRead(uint8_t address, uint8_t reg, uint8_t *data, uint8_t length) override
    {
        if (address != ZxSensor::kAddress)
            return false;
        ++reads[reg];
        if (!device || failNext > 0) {
            failNext = failNext > 0 ? failNext - 1 : 0;
            wireBytes += 1; // the address byte, NACKed
            return false;
        }
        if (!device->read(reg, data, length)) {
            wireBytes += 1;
            return false;
        }
        wireBytes += 3u + length; // address+W, register, address+R, data
        if (reg == kZpos && length > 0 && zOverride >= 0)
            data[0] = static_cast<uint8_t>(zOverride);
        if (reg == kRegver && length > 0 && regverOverride >= 0)
            data[0] = static_cast<uint8_t>(regverOverride);
        return true;
    }
    bool i2cWrite(uint8_t address, uint8_t reg, uint8_t value) override
    {
        if (address != ZxSensor::kAddress)
            return false;
        ++writes;
        if (!device || failNext > 0) {
            failNext = failNext > 0 ? failNext - 1 : 0;
            wireBytes += 1;
            return false;
        }
        const bool ok = device->write(reg, value);
        wireBytes += ok ? 3u : 1u;
        return ok;
    }
};

// Sensor, bus and driver on one virtual clock. run() is the firmware's loop: each millisecond
// the sensor ticks and the driver polls.
struct Rig {
    explicit Rig(uint32_t start = 0) { bus.now = start; }

    SimZxSensor sensor;
    TestBus bus{&sensor};
    ZxSensor zx;

    uint32_t now() const { return bus.now; }
    void begin() { zx.begin(bus, bus.now); }
    void idle(uint32_t ms) // the world goes on, the driver does not look
    {
        for (uint32_t i = 0; i < ms; ++i)
            sensor.tick(++bus.now);
    }
    void run(uint32_t ms)
    {
        for (uint32_t i = 0; i < ms; ++i) {
            sensor.tick(++bus.now);
            zx.poll(bus, bus.now);
        }
    }
    // Runs until pred() holds; returns the milliseconds it took, or maxMs + 1 if it never did.
    template <typename Pred> uint32_t runUntil(Pred pred, uint32_t maxMs)
    {
        for (uint32_t ms = 0; ms <= maxMs; ++ms) {
            if (pred())
                return ms;
            run(1);
        }
        return maxMs + 1;
    }
    // Runs until the driver has tried to read ZPOS n more times.
    void runZReads(uint32_t n)
    {
        const uint32_t target = bus.reads[kZpos] + n;
        QVERIFY(runUntil([&] { return bus.reads[kZpos] >= target; }, n * 40 + 40) <= n * 40 + 40);
    }
    uint8_t peek(uint8_t reg) // a register as a second bus master would read it
    {
        uint8_t v = 0xEE;
        sensor.read(reg, &v, 1);
        return v;
    }
    uint16_t z() const { return zx.z(bus.now); }
};

uint16_t noDistance() { return spoonful::proto::kNoDistance; }

} // namespace

class TestZx : public QObject {
    Q_OBJECT

private slots:
    // The simulated part.
    void simStatusClearsOnRead();
    void simRegistersAndWrites();
    void simUnplugged();
    // The driver.
    void goodProbe();
    void missingSensor();
    void wrongModel();
    void pollWithoutBeginFindsSensor();
    void unplugFaultsWithinThreePolls();
    void replugRecoversWithinRetry();
    void transientFailuresTolerated();
    void modelRecheckedWhileHealthy();
    void presenceAgainstThreshold();
    void freshness();
    void zAbove240Rejected();
    void repeatedBadDataFaultsAndRecovers();
    void swipesAndHover();
    void latestGestureKept();
    void unknownGestureIgnored();
    void statusConsumedOnce();
    void pollRateAndBusCost();
    void clockWrap();
};

void TestZx::simStatusClearsOnRead()
{
    SimZxSensor s;
    uint8_t v = 0;
    s.setDistance(77);
    s.tick(20);
    QVERIFY(s.read(kStatus, &v, 1));
    QCOMPARE(v & kDav, kDav);
    QVERIFY(s.read(kStatus, &v, 1));
    QCOMPARE(v, uint8_t(0)); // data bits cleared by the first read
    QVERIFY(s.read(kZpos, &v, 1));
    QCOMPARE(v, uint8_t(77));
    QVERIFY(s.read(kXpos, &v, 1));
    QCOMPARE(v, uint8_t(120));

    s.tick(30); // between samples: nothing new
    QVERIFY(s.read(kStatus, &v, 1));
    QCOMPARE(v, uint8_t(0));
    s.tick(40);
    s.tick(60); // two samples, the first never read
    QVERIFY(s.read(kStatus, &v, 1));
    QCOMPARE(v, uint8_t(kDav | kOvf));
    QVERIFY(s.read(kStatus, &v, 1));
    QCOMPARE(v, uint8_t(0));

    s.swipe(0x02);
    QVERIFY(s.read(kStatus, &v, 1));
    QCOMPARE(v, kSwp);
    QVERIFY(s.read(kGesture, &v, 1));
    QCOMPARE(v, uint8_t(0x02));
    s.hover();
    QVERIFY(s.read(kStatus, &v, 1));
    QCOMPARE(v, kHover);
    QVERIFY(s.read(kStatus, &v, 1));
    QCOMPARE(v, uint8_t(0));

    s.setDistance(241); // out of range: no samples at all
    QCOMPARE(s.distance(), -1);
    s.tick(80);
    QVERIFY(s.read(kStatus, &v, 1));
    QCOMPARE(v, uint8_t(0));
}

void TestZx::simRegistersAndWrites()
{
    SimZxSensor s;
    uint8_t id[2] = {0, 0};
    QVERIFY(s.read(kRegver, id, 2)); // consecutive registers: REGVER, MODEL
    QCOMPARE(id[0], uint8_t(0x01));
    QCOMPARE(id[1], uint8_t(0x01));
    s.setModel(0x42);
    QVERIFY(s.read(kRegver, id, 2));
    QCOMPARE(id[0], uint8_t(0x01)); // REGVER does not follow the model
    QCOMPARE(id[1], uint8_t(0x42));

    uint8_t v = 0;
    QVERIFY(s.read(kDre, &v, 1));
    QCOMPARE(v, uint8_t(0x3F)); // power-on values
    QVERIFY(s.read(kDrcfg, &v, 1));
    QCOMPARE(v, uint8_t(0x81));
    QVERIFY(s.write(kDre, 0x05));
    QVERIFY(s.write(kDrcfg, 0x80));
    QVERIFY(s.read(kDre, &v, 1));
    QCOMPARE(v, uint8_t(0x05));
    QVERIFY(s.read(kDrcfg, &v, 1));
    QCOMPARE(v, uint8_t(0x80));

    s.setDistance(33);
    s.tick(20);
    // Read-only registers acknowledge a write and keep their value.
    QVERIFY(s.write(kZpos, 0x99));
    QVERIFY(s.write(kModel, 0x01));
    QVERIFY(s.write(kStatus, 0x00));
    uint8_t block[11];
    std::memset(block, 0xEE, sizeof block);
    QVERIFY(s.read(kStatus, block, sizeof block)); // STATUS .. ZPOS in one read
    QCOMPARE(block[kStatus], kDav);
    QCOMPARE(block[kDre], uint8_t(0x05));
    QCOMPARE(block[kDrcfg], uint8_t(0x80));
    QCOMPARE(block[kXpos], uint8_t(120));
    QCOMPARE(block[kZpos], uint8_t(33));
    QVERIFY(s.read(kModel, &v, 1));
    QCOMPARE(v, uint8_t(0x42));
    QVERIFY(s.read(kStatus, &v, 1));
    QCOMPARE(v, uint8_t(0)); // the block read counted as reading STATUS

    QVERIFY(!s.read(kStatus, nullptr, 1)); // bad input: refused, no crash
    QVERIFY(s.read(kStatus, nullptr, 0));  // a bare register-pointer write is fine
}

void TestZx::simUnplugged()
{
    SimZxSensor s;
    s.setDistance(50);
    QVERIFY(s.write(kDre, 0x01));
    const uint32_t before = s.transactions();
    s.setConnected(false);
    QVERIFY(!s.connected());
    uint8_t v = 0x5A;
    QVERIFY(!s.read(kModel, &v, 1));
    QCOMPARE(v, uint8_t(0x5A)); // nothing written on a NACK
    QVERIFY(!s.read(kStatus, &v, 1));
    QVERIFY(!s.write(kDre, 0x1F));
    QCOMPARE(s.transactions(), before + 3); // NACKed attempts count too
    for (uint32_t t = 1; t <= 100; ++t)
        s.tick(t);
    s.swipe(0x01); // nobody powered to see it
    s.setConnected(true);
    s.tick(101);
    QVERIFY(s.read(kStatus, &v, 1));
    QCOMPARE(v, uint8_t(0)); // no sample, no swipe taken while unpowered
    QVERIFY(s.read(kDre, &v, 1));
    QCOMPARE(v, uint8_t(0x3F)); // back with its power-on configuration
    s.tick(121);
    QVERIFY(s.read(kStatus, &v, 1));
    QCOMPARE(v, kDav);
}

void TestZx::goodProbe()
{
    Rig r;
    r.sensor.setDistance(100);
    r.idle(50);
    r.sensor.swipe(0x01); // collected before the driver listened
    QVERIFY(r.sensor.write(kDre, 0x00)); // left unconfigured by someone else
    r.begin();
    QVERIFY(r.zx.ok());
    QCOMPARE(r.zx.fault(), Fault::None);
    QCOMPARE(r.bus.reads[kModel], 1u);
    QCOMPARE(r.bus.reads[kRegver], 1u);
    QVERIFY(r.zx.takeFaultChange()); // NoAnswer -> ok at start is a change
    QVERIFY(!r.zx.takeFaultChange());
    // DRE enables position (RNG), swipe, hover and hover-gesture events.
    QCOMPARE(r.bus.writes, 1u);
    QCOMPARE(r.peek(kDre) & 0x1D, 0x1D);
    QCOMPARE(r.peek(kStatus), uint8_t(0)); // begin read STATUS, so stale events are gone
    QCOMPARE(r.zx.takeGesture(), Gesture::None);
    QCOMPARE(r.z(), noDistance());
    r.run(25);
    QCOMPARE(r.z(), uint16_t(100));
    QCOMPARE(r.zx.takeGesture(), Gesture::None);
    r.begin(); // again, while healthy: no change to report
    QVERIFY(r.zx.ok());
    QVERIFY(!r.zx.takeFaultChange());
}

void TestZx::missingSensor()
{
    Rig r;
    r.bus.device = nullptr;
    r.sensor.setDistance(100);
    r.begin();
    QVERIFY(!r.zx.ok());
    QCOMPARE(r.zx.fault(), Fault::NoAnswer);
    QVERIFY(!r.zx.takeFaultChange()); // it never was ok
    r.run(5000);
    QCOMPARE(r.zx.fault(), Fault::NoAnswer);
    QCOMPARE(r.z(), noDistance());
    QVERIFY(!r.zx.present(r.now(), 240));
    // One probe at begin and one each kRetryMs, nothing else on the bus.
    QCOMPARE(r.bus.reads[kModel], 1u + 5000u / ZxSensor::kRetryMs);
    QCOMPARE(r.bus.reads[kStatus], 0u);
    QCOMPARE(r.bus.writes, 0u);

    Rig unpowered; // a sensor on the bus that NACKs everything behaves the same
    unpowered.sensor.setConnected(false);
    unpowered.begin();
    QCOMPARE(unpowered.zx.fault(), Fault::NoAnswer);
}

void TestZx::wrongModel()
{
    Rig r;
    r.sensor.setModel(0x02);
    r.sensor.setDistance(90);
    r.begin();
    QCOMPARE(r.zx.fault(), Fault::WrongModel);
    QVERIFY(!r.zx.takeFaultChange());
    r.run(500);
    QCOMPARE(r.z(), noDistance()); // an unknown part's data are not used
    QCOMPARE(r.bus.reads[kStatus], 0u);
    QCOMPARE(r.bus.writes, 0u); // nor configured

    r.sensor.setModel(0x01); // the right part is fitted
    QVERIFY(r.runUntil([&] { return r.zx.ok(); }, ZxSensor::kRetryMs) <= ZxSensor::kRetryMs);
    QVERIFY(r.zx.takeFaultChange());
    r.run(25);
    QCOMPARE(r.z(), uint16_t(90));

    Rig other; // right MODEL, other register map version: not ours either
    other.bus.regverOverride = 0x02;
    other.begin();
    QCOMPARE(other.zx.fault(), Fault::WrongModel);
    QCOMPARE(other.bus.writes, 0u);
}

void TestZx::pollWithoutBeginFindsSensor()
{
    Rig r; // a driver that was never begun starts faulty and probes on its own
    r.sensor.setDistance(10);
    QVERIFY(!r.zx.ok());
    QVERIFY(r.runUntil([&] { return r.zx.ok(); }, ZxSensor::kRetryMs) <= ZxSensor::kRetryMs);
    r.run(25);
    QCOMPARE(r.z(), uint16_t(10));
}

void TestZx::unplugFaultsWithinThreePolls()
{
    Rig r;
    r.sensor.setDistance(80);
    r.begin();
    r.zx.takeFaultChange();
    r.run(100);
    QCOMPARE(r.z(), uint16_t(80));
    r.sensor.setConnected(false);
    const uint32_t pollsBefore = r.bus.reads[kStatus] + r.bus.reads[kModel];
    const uint32_t ms = r.runUntil([&] { return !r.zx.ok(); }, 1000);
    QVERIFY2(ms <= 3u * ZxSensor::kPollMs, qPrintable(QString::number(ms)));
    QCOMPARE(r.bus.reads[kStatus] + r.bus.reads[kModel] - pollsBefore, 3u);
    QCOMPARE(r.zx.fault(), Fault::NoAnswer);
    QCOMPARE(r.z(), noDistance()); // the last reading is not trusted once faulty
    QVERIFY(!r.zx.present(r.now(), 240));
    QVERIFY(r.zx.takeFaultChange());
    QVERIFY(!r.zx.takeFaultChange());
    r.run(3500); // retries keep failing: still one change only
    QVERIFY(!r.zx.takeFaultChange());
    QCOMPARE(r.zx.fault(), Fault::NoAnswer);
}

void TestZx::replugRecoversWithinRetry()
{
    Rig r;
    r.sensor.setDistance(80);
    r.begin();
    const uint8_t configured = r.peek(kDre);
    r.zx.takeFaultChange();
    r.run(100);
    r.sensor.setConnected(false);
    r.runUntil([&] { return !r.zx.ok(); }, 100);
    QVERIFY(r.zx.takeFaultChange());
    const uint32_t faultAt = r.now();
    r.run(300);
    r.sensor.setConnected(true); // comes back with power-on registers
    const uint32_t ms = r.runUntil([&] { return r.zx.ok(); }, 3000);
    QVERIFY2(r.now() - faultAt <= ZxSensor::kRetryMs + ZxSensor::kPollMs,
             qPrintable(QString::number(ms)));
    QVERIFY(r.zx.takeFaultChange());
    QVERIFY(!r.zx.takeFaultChange());
    QCOMPARE(r.peek(kDre), configured); // set up again by the probe
    r.run(25);
    QCOMPARE(r.z(), uint16_t(80));
}

void TestZx::transientFailuresTolerated()
{
    Rig r;
    r.sensor.setDistance(70);
    r.begin();
    r.zx.takeFaultChange();
    r.run(100);
    // Two polls in a row fail, the third succeeds, twice over: the count starts again after
    // every success, so four failures in five polls are not a fault.
    r.bus.failNext = 2;
    r.run(3 * ZxSensor::kPollMs);
    r.bus.failNext = 2;
    r.run(100);
    QVERIFY(r.zx.ok());
    QVERIFY(!r.zx.takeFaultChange());
    QCOMPARE(r.z(), uint16_t(70));
    r.bus.failNext = 3;
    r.run(60);
    QCOMPARE(r.zx.fault(), Fault::NoAnswer);
    QVERIFY(r.zx.takeFaultChange());
}

void TestZx::modelRecheckedWhileHealthy()
{
    Rig r;
    r.sensor.setDistance(60);
    r.begin();
    r.zx.takeFaultChange();
    r.run(10000);
    QVERIFY(r.zx.ok());
    const uint32_t checks = r.bus.reads[kModel] - 1; // minus the probe
    QVERIFY2(checks >= 4 && checks <= 5, qPrintable(QString::number(checks))); // about every 2 s
    r.sensor.setModel(0x07); // another part answers STATUS reads happily
    const uint32_t ms = r.runUntil([&] { return !r.zx.ok(); }, 3000);
    QVERIFY2(ms <= 2000 + ZxSensor::kPollMs, qPrintable(QString::number(ms)));
    QCOMPARE(r.zx.fault(), Fault::WrongModel);
    QVERIFY(r.zx.takeFaultChange());
    QCOMPARE(r.z(), noDistance());
}

void TestZx::presenceAgainstThreshold()
{
    Rig r;
    r.sensor.setDistance(50);
    r.begin();
    r.run(60);
    QCOMPARE(r.z(), uint16_t(50));
    QVERIFY(r.zx.present(r.now(), 60));
    QVERIFY(r.zx.present(r.now(), 50)); // at the threshold counts
    QVERIFY(!r.zx.present(r.now(), 49));
    QVERIFY(!r.zx.present(r.now(), 0));
    QVERIFY(!r.zx.present(r.now(), -1));
    QVERIFY(!r.zx.present(r.now(), INT16_MIN));
    QVERIFY(r.zx.present(r.now(), INT16_MAX));

    r.sensor.setDistance(0);
    r.run(60);
    QVERIFY(r.zx.present(r.now(), 0));
    r.sensor.setDistance(240);
    r.run(60);
    QCOMPARE(r.z(), uint16_t(240));
    QVERIFY(!r.zx.present(r.now(), 239));
    QVERIFY(r.zx.present(r.now(), 240));
}

void TestZx::freshness()
{
    Rig r;
    r.sensor.setDistance(120);
    r.begin();
    QVERIFY(r.zx.takeFaultChange()); // the start-up change
    r.run(100);
    r.sensor.setDistance(-1); // the person leaves the field
    r.run(150);
    QCOMPARE(r.z(), uint16_t(120)); // the last reading is at most 170 ms old
    QVERIFY(r.zx.present(r.now(), 200));
    r.run(100);
    QCOMPARE(r.z(), noDistance());
    QVERIFY(!r.zx.present(r.now(), 240));
    QVERIFY(r.zx.ok()); // nobody in range is not a fault
    QVERIFY(!r.zx.takeFaultChange());
    // The rule holds between polls too: z() looks at the time it is given.
    r.sensor.setDistance(30);
    r.run(25);
    QCOMPARE(r.z(), uint16_t(30));
    QCOMPARE(r.zx.z(r.now() + ZxSensor::kFreshMs + ZxSensor::kPollMs), noDistance());
}

void TestZx::zAbove240Rejected()
{
    Rig r;
    r.sensor.setDistance(100);
    r.begin();
    QVERIFY(r.zx.takeFaultChange());
    r.run(100);
    QCOMPARE(r.z(), uint16_t(100));
    r.bus.zOverride = 241;
    r.runZReads(4);
    QVERIFY(r.zx.ok()); // four in a row are tolerated ...
    QCOMPARE(r.z(), uint16_t(100)); // ... but none became a reading
    r.bus.zOverride = 240; // the top of the range is data
    r.runZReads(1);
    QCOMPARE(r.z(), uint16_t(240));
    r.bus.zOverride = 255;
    r.runZReads(4);
    r.bus.zOverride = -1; // one good reading ends the run of bad ones
    r.runZReads(1);
    QCOMPARE(r.z(), uint16_t(100));
    r.bus.zOverride = 250;
    r.runZReads(4);
    QVERIFY(r.zx.ok());
    QVERIFY(!r.zx.takeFaultChange());
    r.run(300); // still 250 every sample: now 5+ in a row
    QCOMPARE(r.zx.fault(), Fault::BadData);
    QCOMPARE(r.z(), noDistance());
}

void TestZx::repeatedBadDataFaultsAndRecovers()
{
    Rig r;
    r.sensor.setDistance(100);
    r.begin();
    r.zx.takeFaultChange();
    r.run(100);
    r.bus.zOverride = 255;
    r.runZReads(5);
    QCOMPARE(r.zx.fault(), Fault::BadData);
    QVERIFY(r.zx.takeFaultChange());
    QVERIFY(!r.zx.takeFaultChange());
    QCOMPARE(r.z(), noDistance());
    const uint32_t zReads = r.bus.reads[kZpos];
    r.run(ZxSensor::kRetryMs - 1 - ZxSensor::kPollMs);
    QCOMPARE(r.bus.reads[kZpos], zReads); // no data polling while faulty
    r.bus.zOverride = -1;
    QVERIFY(r.runUntil([&] { return r.zx.ok(); }, ZxSensor::kRetryMs) <= ZxSensor::kRetryMs);
    QVERIFY(r.zx.takeFaultChange());
    r.run(25);
    QCOMPARE(r.z(), uint16_t(100));
}

void TestZx::swipesAndHover()
{
    Rig r;
    r.begin();
    r.run(100);
    const struct {
        uint8_t code;
        Gesture gesture;
    } swipes[] = {{0x01, Gesture::Right}, {0x02, Gesture::Left}, {0x03, Gesture::Up}};
    for (const auto &s : swipes) {
        r.sensor.swipe(s.code);
        QCOMPARE(r.zx.takeGesture(), Gesture::None); // not polled yet
        r.run(ZxSensor::kPollMs);
        QCOMPARE(r.zx.takeGesture(), s.gesture);
        QCOMPARE(r.zx.takeGesture(), Gesture::None); // taken once
    }
    r.sensor.hover();
    r.run(ZxSensor::kPollMs);
    QCOMPARE(r.zx.takeGesture(), Gesture::Hover);
    QCOMPARE(r.zx.takeGesture(), Gesture::None);
    r.sensor.swipe(0x03); // swipe and hover in one STATUS: the swipe is reported
    r.sensor.hover();
    r.run(ZxSensor::kPollMs);
    QCOMPARE(r.zx.takeGesture(), Gesture::Up);
    QCOMPARE(r.zx.takeGesture(), Gesture::None);
    QVERIFY(r.zx.ok());
}

void TestZx::latestGestureKept()
{
    Rig r;
    r.begin();
    r.run(100);
    r.sensor.swipe(0x01);
    r.run(ZxSensor::kPollMs);
    r.sensor.swipe(0x02);
    r.run(ZxSensor::kPollMs);
    r.sensor.hover();
    r.run(ZxSensor::kPollMs);
    r.run(500); // nothing new: the pending one stays
    QCOMPARE(r.zx.takeGesture(), Gesture::Hover);
    QCOMPARE(r.zx.takeGesture(), Gesture::None);

    r.sensor.swipe(0x01);
    r.run(ZxSensor::kPollMs);
    r.sensor.setConnected(false); // a fault drops what the sensor said before it
    r.run(100);
    QVERIFY(!r.zx.ok());
    QCOMPARE(r.zx.takeGesture(), Gesture::None);
}

void TestZx::unknownGestureIgnored()
{
    Rig r;
    r.begin();
    r.run(100);
    for (uint8_t code : {uint8_t(0x00), uint8_t(0x04), uint8_t(0x07), uint8_t(0xFF)}) {
        r.sensor.swipe(code);
        r.run(ZxSensor::kPollMs);
        QCOMPARE(r.zx.takeGesture(), Gesture::None);
    }
    QVERIFY(r.zx.ok());
    QVERIFY(r.bus.reads[kGesture] >= 4u);
}

void TestZx::statusConsumedOnce()
{
    Rig r;
    r.sensor.setDistance(40);
    r.begin();
    r.run(ZxSensor::kPollMs); // a sample at 20 ms, read by the poll at 20 ms
    QCOMPARE(r.z(), uint16_t(40));
    const uint32_t zReads = r.bus.reads[kZpos];
    QCOMPARE(r.peek(kStatus), uint8_t(0)); // the driver's read cleared DAV
    r.sensor.setDistance(-1);
    r.run(10 * ZxSensor::kPollMs);
    QCOMPARE(r.bus.reads[kZpos], zReads); // STATUS polled, no DAV, no ZPOS read
    QVERIFY(r.bus.reads[kStatus] >= 10u);
    r.sensor.swipe(0x02);
    r.run(ZxSensor::kPollMs);
    QCOMPARE(r.zx.takeGesture(), Gesture::Left);
    r.run(5 * ZxSensor::kPollMs);
    QCOMPARE(r.zx.takeGesture(), Gesture::None); // SWP was cleared: not reported twice
    QCOMPARE(r.peek(kStatus) & (kSwp | kHover | kHvg | kDav), 0);
}

void TestZx::pollRateAndBusCost()
{
    Rig r;
    r.sensor.setDistance(100);
    r.begin();
    r.run(500);
    std::memset(r.bus.reads, 0, sizeof r.bus.reads);
    r.bus.wireBytes = 0;
    r.bus.writes = 0;
    const uint32_t before = r.sensor.transactions();
    r.run(1000);
    QCOMPARE(r.bus.reads[kStatus], 1000u / ZxSensor::kPollMs);
    QCOMPARE(r.bus.reads[kZpos], 1000u / ZxSensor::kPollMs);
    QCOMPARE(r.bus.writes, 0u);
    const uint32_t transactions = r.sensor.transactions() - before;
    QVERIFY2(transactions <= 2 * 50 + 1, qPrintable(QString::number(transactions)));
    // 8 bytes a poll with someone in range, plus a 4-byte MODEL check at most.
    QVERIFY2(r.bus.wireBytes <= 50 * 8 + 4, qPrintable(QString::number(r.bus.wireBytes)));
    qInfo("bus: %u transactions, %u bytes in 1 s with someone in range", transactions,
          r.bus.wireBytes);
}

void TestZx::clockWrap()
{
    Rig r(0xFFFFFF00u); // millis() wraps 256 ms from here
    r.sensor.setDistance(90);
    r.begin();
    r.run(600);
    QVERIFY(r.zx.ok());
    QCOMPARE(r.z(), uint16_t(90));
    QCOMPARE(r.bus.reads[kStatus], 1u + 600u / ZxSensor::kPollMs); // the probe, then every poll
    r.sensor.setDistance(-1);
    const uint32_t lastReading = r.now();
    r.run(300);
    QCOMPARE(r.z(), noDistance());
    // Nobody in range for 2^32 ms: millis() comes round to just after the last reading
    // (the same uint32 value), and that reading must not look fresh again.
    QCOMPARE(r.zx.z(lastReading + 50u), noDistance());
    r.sensor.setConnected(false);
    r.run(100);
    QVERIFY(!r.zx.ok());
    r.sensor.setConnected(true);
    QVERIFY(r.runUntil([&] { return r.zx.ok(); }, ZxSensor::kRetryMs) <= ZxSensor::kRetryMs);
}

QTEST_APPLESS_MAIN(TestZx)
#include "tst_zx.moc"
