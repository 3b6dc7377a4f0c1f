// reconnector.cpp - the reconnect policy: capped exponential back-off, silenced by a user's close.
#include "reconnector.h"

#include <limits>

namespace spoonful {

Reconnector::Reconnector(Link *link, QObject *parent) : QObject(parent), link_(link)
{
    timer_.setSingleShot(true);
    connect(&timer_, &QTimer::timeout, this, &Reconnector::retry);
    if (!link)
        return;
    connect(link, &Link::opened, this, &Reconnector::onOpened);
    connect(link, &Link::closed, this, &Reconnector::onClosed);
    connect(link, &Link::failed, this, &Reconnector::onFailed);
}

bool Reconnector::setDelays(int firstMs, int maxMs)
{
    if (firstMs < 1 || maxMs < firstMs)
        return false;
    firstMs_ = firstMs;
    maxMs_ = maxMs;
    return true;
}

int Reconnector::delayForAttempt(int attempt) const
{
    if (attempt < 1)
        attempt = 1;
    qint64 delay = firstMs_;
    for (int i = 1; i < attempt && delay < maxMs_; ++i)
        delay *= 2;
    return int(qMin<qint64>(delay, maxMs_));
}

void Reconnector::start()
{
    if (!link_)
        return;
    active_ = true;
    if (link_->state() == Link::State::Closed && !timer_.isActive())
        link_->open();
}

void Reconnector::stop()
{
    active_ = false;
    timer_.stop();
    attempt_ = 0;
    if (link_)
        link_->close();
}

void Reconnector::onOpened()
{
    // Whoever opened it wants it open.
    active_ = true;
    timer_.stop();
    const bool after = attempt_ > 0;
    attempt_ = 0;
    if (after)
        emit reconnected();
}

void Reconnector::onClosed()
{
    // Links emit closed() only for a close somebody asked for.
    active_ = false;
    timer_.stop();
    attempt_ = 0;
}

void Reconnector::onFailed()
{
    if (!active_ || timer_.isActive())
        return;
    if (attempt_ < std::numeric_limits<int>::max())
        ++attempt_;
    const int delay = delayForAttempt(attempt_);
    timer_.start(delay);
    emit retrying(attempt_, delay);
}

void Reconnector::retry()
{
    if (!active_ || !link_)
        return;
    // Someone may have opened it meanwhile.
    if (link_->state() == Link::State::Closed)
        link_->open();
}

} // namespace spoonful
