// report.cpp - see report.h.
#include "codegen.h" // first: see codegen.h
#include "report.h"
#include "platform.h"
#include "settings.h"

namespace spoonful {

namespace {
// A data line plus "error:13\n": what executing one line may write.
const uint16_t kReplyReserve = proto::kReplyMax + 10;
}

bool Report::canReply() const { return hal_->serialTxFree() >= kReplyReserve; }

// A line's reply: "ok", or "error:N". One body for both (each was copied into its callers).
void Report::reply(proto::Error e)
{
    len_ = 0;
    if (e == proto::Error::None) {
        add(proto::kReplyOk);
    } else {
        add(proto::kReplyError);
        addInt(static_cast<uint8_t>(e));
    }
    writeLine(0);
}

// Out of line: LTO would copy it into each of its many callers.
__attribute__((noinline)) void Report::start(char first)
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

// Out of line: LTO copies it into the number printers and the event line (4 B more flash).
__attribute__((noinline)) void Report::addChar(char c)
{
    if (len_ < proto::kReplyMax - 1) // the newline always fits
        buf_[len_++] = c;
}

// Most significant digit first, without a buffer: at most five calls deep (65535).
void Report::addDigits(uint16_t u)
{
    if (u >= 10)
        addDigits(u / 10);
    addChar(static_cast<char>('0' + u % 10));
}

// A negative number's '-'; returns the magnitude. Out of line: one body for addInt and addDeci
// (12 B less of the Uno's flash than LTO's two copies).
__attribute__((noinline)) uint16_t Report::addSign(int16_t v)
{
    uint16_t u = static_cast<uint16_t>(v);
    if (v < 0) {
        addChar('-');
        u = static_cast<uint16_t>(-u);
    }
    return u;
}

void Report::addInt(int16_t v) { addDigits(addSign(v)); }

void Report::addDeci(int16_t tenths)
{
    // As proto::formatDeci writes it ("-12.5", "90.0"), on top of addDigits: one number
    // printer in the Uno's flash instead of two.
    const uint16_t u = addSign(tenths);
    addDigits(u / 10);
    addChar('.');
    addChar(static_cast<char>('0' + u % 10));
}

void Report::addField(const char *fieldList, uint8_t i)
{
    addChar(' ');
    add(proto::listEntry(fieldList, i));
    addChar(proto::kAssign);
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

// Out of line: the zero arguments are loaded here once rather than at each caller.
__attribute__((noinline)) void Report::event(Event e) { event(e, 0, 0); }
__attribute__((noinline)) void Report::event(Event e, uint8_t a) { event(e, a, 0); }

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

// One walk of the protocol's event table: the word, then the arguments its row names.
void Report::formatEvent(const Settings &s, Event e, uint8_t a, uint8_t b)
{
    using proto::EventArgs;
    start('[');
    add(proto::eventWord(e));
    const EventArgs k = proto::eventArgs(e);
    if (k != EventArgs::None)
        addChar(' ');
    if (k == EventArgs::Word) {
        add(proto::eventArgWord(e, a));
    } else if (k != EventArgs::None) {
        addInt(a + 1);
        addChar(' ');
        if (k == EventArgs::BowlName)
            addRam(s.foods[a < proto::kMaxBowls ? a : 0], proto::kFoodNameMax);
        else if (k == EventArgs::BowlWord)
            add(proto::eventArgWord(e, b));
        else
            addInt(k == EventArgs::TwoBowls ? b + 1 : b); // TwoBowls, Count
    }
    addChar(']');
}

} // namespace spoonful
