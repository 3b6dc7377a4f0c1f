// reconnector.h - keeps one Link open: retries after a loss or a failed open, with back-off.
//
// A robot that goes out of Bluetooth range, a USB cable pulled by accident, a robot reset: the
// console should come back by itself. After failed() (a Lost link or a failed open) the
// Reconnector calls open() again after 0.5 s, then 1, 2, 4, 8 and 10 s, and keeps trying every
// 10 s; it never gives up, since the person waiting for their food cannot fix a console. A
// successful open resets the delay. A close the user asked for ends it all: stop(), or the
// link's own close() (it emits closed(), never failed()).
//
// It is active from start() (or from any successful open of the link) until stop() or a
// user's close.
#ifndef SPOONFUL_CORE_RECONNECTOR_H
#define SPOONFUL_CORE_RECONNECTOR_H

#include <QPointer>
#include <QTimer>

#include "link.h"

namespace spoonful {

class Reconnector : public QObject {
    Q_OBJECT
public:
    static constexpr int kDefaultFirstDelayMs = 500;
    static constexpr int kDefaultMaxDelayMs = 10000;

    explicit Reconnector(Link *link, QObject *parent = nullptr);

    // The back-off: first delay, doubled after each failed attempt, never above maxMs. Tests
    // use short ones. Invalid values (first < 1, max < first) change nothing.
    bool setDelays(int firstMs, int maxMs);
    int firstDelayMs() const { return firstMs_; }
    int maxDelayMs() const { return maxMs_; }
    // The delay before retry number attempt (1, 2, ...).
    int delayForAttempt(int attempt) const;

    // Opens the link if it is closed and keeps it open from now on.
    void start();
    // The user's close: no retry is pending afterwards and none will come; the link is closed.
    void stop();

    bool active() const { return active_; }
    bool retryPending() const { return timer_.isActive(); }
    int attempts() const { return attempt_; } // failed attempts since the last good open
    Link *link() const { return link_; }

signals:
    // A retry is scheduled: open() follows after delayMs unless stop() comes first.
    void retrying(int attempt, int delayMs);
    // The link opened again after one or more failures.
    void reconnected();

private:
    void onOpened();
    void onClosed();
    void onFailed();
    void retry();

    QPointer<Link> link_;
    QTimer timer_;
    int firstMs_ = kDefaultFirstDelayMs;
    int maxMs_ = kDefaultMaxDelayMs;
    int attempt_ = 0;
    bool active_ = false;
};

} // namespace spoonful

#endif
