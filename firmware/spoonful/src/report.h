// report.h - everything the robot sends: replies, data lines, events and telemetry.
//
// The loop must never wait for the serial line (a stop byte could sit unread behind it), so
// output goes to the HAL's transmit ring only when it fits, with room always kept for one
// reply: a line is executed only when canReply(), events wait in a small queue until there is
// space beyond that reserve, and a telemetry line is skipped rather than delayed.
#ifndef SPOONFUL_REPORT_H
#define SPOONFUL_REPORT_H

#include <stdint.h>
#include "board.h"
#include "protocol.h"

namespace spoonful {

struct Settings;

// The events and their words are the protocol's (protocol.h); the logic names them so.
using Event = proto::Event;
using CycleEvent = proto::CycleEvent;

class Report {
public:
    void begin(Board &hal) { hal_ = &hal; }

    // Room for a data line and the final reply?
    bool canReply() const;
    void reply(proto::Error e); // "ok" for Error::None, else "error:N"

    // Builds a data line ('$' ...); send() writes it with a newline.
    void start(char first);
    void add(const char *flashText);              // from flash (SF_STR)
    void addRam(const char *text, uint8_t length); // from RAM
    void addChar(char c);
    void addInt(int16_t v); // every number the robot prints fits in 16 bits (cheaper on the Uno)
    void addDeci(int16_t tenths);
    // " key=" of a data line: entry i of one of the protocol's field lists (proto::kVersionFields,
    // proto::kStatusFields), so that "$V" and "$S" are printed from the protocol's tables.
    void addField(const char *fieldList, uint8_t i);
    void send();

    void event(Event e, uint8_t a, uint8_t b); // queued
    void event(Event e, uint8_t a);            // one with one argument
    void event(Event e);                           // one with no arguments
    void flushEvents(const Settings &s);               // writes queued events that fit
    bool eventsPending() const { return count_ > 0; }
    uint8_t eventsLost() const { return lost_; }

    // Writes a telemetry line if it fits beyond the reply reserve; false if skipped.
    bool telemetry(const proto::Telemetry &t);

private:
    bool writeLine(uint16_t reserve);
    void addDigits(uint16_t u);
    uint16_t addSign(int16_t v);
    void formatEvent(const Settings &s, Event e, uint8_t a, uint8_t b);

    // The counters ahead of the buffers, where the AVR reaches them from the object's address
    // in one instruction.
    Board *hal_ = nullptr;
    uint8_t len_ = 0;
    uint8_t head_ = 0, count_ = 0, lost_ = 0;
    char buf_[proto::kReplyMax] = {};
    struct Queued { Event e; uint8_t a, b; };
    static constexpr uint8_t kQueue = 8;
    Queued queue_[kQueue] = {};
};

} // namespace spoonful

#endif
