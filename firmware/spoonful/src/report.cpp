// report.cpp - see report.h.
#include "report.h"
#include "platform.h"
#include "settings.h"
#include "zx.h"

namespace spoonful {

namespace {
// A data line plus "error:13\n": what executing one line may write.
const uint16_t kReplyReserve = proto::kReplyMax + 10;
}

bool Report::canReply() const { return hal_->serialTxFree() >= kReplyReserve; }

void Report::ok()
{
    start('o');
    addChar('k');
    writeLine(0);
}

void Report::error(proto::Error e)
{
    start('e');
    add(SF_STR("rror:"));
    addInt(static_cast<uint8_t>(e));
    writeLine(0);
}

void Report::start(char first)
{
    len_ = 0;
    addChar(first);
}

void Report::add(const char *flashText)
{
    for (char c; (c = static_cast<char>(sf_flash_byte(flashText))) != 0; ++flashText)
        addChar(c);
}

void Report::addRam(const char *text, uint8_t length)
{
    for (uint8_t i = 0; i < length && text[i]; ++i)
        addChar(text[i]);
}

void Report::addChar(char c)
{
    if (len_ < proto::kReplyMax - 1) // the newline always fits
        buf_[len_++] = c;
}

void Report::addInt(int16_t v)
{
    char digits[6];
    uint8_t n = 0;
    uint16_t u = v < 0 ? static_cast<uint16_t>(-v) : static_cast<uint16_t>(v);
    if (v < 0)
        addChar('-');
    do {
        digits[n++] = static_cast<char>('0' + u % 10);
        u /= 10;
    } while (u > 0);
    while (n > 0)
        addChar(digits[--n]);
}

void Report::addDeci(int16_t tenths)
{
    // As proto::formatDeci writes it ("-12.5", "90.0"), on top of addInt: one number printer
    // in the Uno's flash instead of two.
    uint16_t u = static_cast<uint16_t>(tenths);
    if (tenths < 0) {
        addChar('-');
        u = static_cast<uint16_t>(-tenths);
    }
    addInt(static_cast<int16_t>(u / 10));
    addChar('.');
    addChar(static_cast<char>('0' + u % 10));
}

void Report::send() { writeLine(0); }

bool Report::writeLine(uint16_t reserve)
{
    buf_[len_++] = '\n';
    bool fits = hal_->serialTxFree() >= len_ + reserve;
    if (fits)
        hal_->serialWrite(reinterpret_cast<const uint8_t *>(buf_), len_);
    len_ = 0;
    return fits;
}

void Report::event(Event e, uint8_t a, uint8_t b)
{
    if (count_ == kQueue) {
        ++lost_; // only a client that never reads gets here; telemetry still tells the state
        return;
    }
    Queued &q = queue_[(head_ + count_) % kQueue];
    q.e = e;
    q.a = a;
    q.b = b;
    ++count_;
}

void Report::flushEvents(const Settings &s)
{
    while (count_ > 0) {
        const Queued &q = queue_[head_];
        formatEvent(s, q.e, q.a, q.b);
        if (!writeLine(kReplyReserve))
            return; // try again on the next pass
        head_ = static_cast<uint8_t>((head_ + 1) % kQueue);
        --count_;
    }
}

bool Report::telemetry(const proto::Telemetry &t)
{
    if (count_ > 0 || hal_->serialTxFree() < proto::kTelemetryLength + kReplyReserve)
        return false;
    uint8_t line[proto::kTelemetryLength];
    proto::encodeTelemetry(t, line);
    hal_->serialWrite(line, proto::kTelemetryLength);
    return true;
}

void Report::formatEvent(const Settings &s, Event e, uint8_t a, uint8_t b)
{
    start('[');
    switch (e) {
    case Event::Boot:
        add(SF_STR("boot "));
        add(a == 1 ? SF_STR("watchdog") : a == 2 ? SF_STR("reset") : a == 3 ? SF_STR("software")
                                                                           : SF_STR("power"));
        break;
    case Event::Ready: add(SF_STR("ready")); break;
    case Event::Store: {
        add(SF_STR("store "));
        static const char kNames[][9] SF_FLASH = {"ok", "blank", "header", "checksum", "content"};
        add(kNames[a < 5 ? a : 0]);
        break;
    }
    case Event::Zx: {
        using F = ZxSensor::Fault;
        F f = static_cast<F>(a);
        add(f == F::None ? SF_STR("zx ok") : f == F::WrongModel ? SF_STR("zx fault model")
            : f == F::BadData ? SF_STR("zx fault data") : SF_STR("zx fault none"));
        break;
    }
    case Event::VoiceFood:
        add(SF_STR("voice food "));
        addInt(a + 1);
        addChar(' ');
        addRam(s.foods[a < proto::kMaxBowls ? a : 0], proto::kFoodNameMax);
        break;
    case Event::VoiceStop: add(SF_STR("voice stop")); break;
    case Event::VoiceResume: add(SF_STR("voice resume")); break;
    case Event::VoiceNone: add(SF_STR("voice none")); break;
    case Event::VoiceAmbiguous:
        add(SF_STR("voice ambiguous "));
        addInt(a + 1);
        addChar(' ');
        addInt(b + 1);
        break;
    case Event::VoiceEmpty: add(SF_STR("voice empty")); break;
    case Event::Cycle: {
        static const char kNames[][8] SF_FLASH = {"start", "mouth", "eating", "close",
                                                  "timeout", "done", "abort"};
        add(SF_STR("cycle "));
        addInt(a + 1);
        addChar(' ');
        add(kNames[b < 7 ? b : 0]);
        break;
    }
    case Event::MoveDone: add(SF_STR("move done")); break;
    case Event::Stop: add(SF_STR("stop")); break;
    case Event::Resume: add(SF_STR("resume")); break;
    case Event::Reset: add(SF_STR("reset")); break;
    case Event::JogTimeout: add(SF_STR("jog timeout")); break;
    case Event::FaultTable: add(SF_STR("fault table")); break;
    case Event::Close: add(SF_STR("close")); break;
    case Event::Gesture: {
        static const char kNames[][6] SF_FLASH = {"none", "right", "left", "up", "hover"};
        add(SF_STR("gesture "));
        add(kNames[a < 5 ? a : 0]);
        break;
    }
    }
    addChar(']');
}

} // namespace spoonful
