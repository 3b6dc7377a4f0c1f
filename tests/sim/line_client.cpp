// line_client.cpp - see line_client.h.
#include "line_client.h"

#include <QCoreApplication>
#include <QElapsedTimer>
#include <QThread>

namespace simtest {

namespace {

// Sorts one line; false if it is none of the kinds the protocol allows.
bool classify(const QByteArray &line, Item &item, QString &why)
{
    item = Item();
    item.line = line;
    if (line.isEmpty()) {
        why = "empty line";
        return false;
    }
    switch (line.at(0)) {
    case '<':
        item.kind = Item::Telemetry;
        if (!spoonful::proto::decodeTelemetry(line.constData(), static_cast<size_t>(line.size()), item.t)) {
            why = "malformed telemetry: " + QString::fromLatin1(line.toHex(' '));
            return false;
        }
        return true;
    case '[':
        item.kind = Item::Event;
        if (!line.endsWith(']')) {
            why = "malformed event: " + QString::fromLatin1(line);
            return false;
        }
        return true;
    case '$':
        item.kind = Item::Data;
        return true;
    default:
        break;
    }
    if (line == "ok") {
        item.kind = Item::Ok;
        return true;
    }
    if (line.startsWith("error:")) {
        bool ok = false;
        const int n = line.mid(6).toInt(&ok);
        if (ok && n >= 1 && n <= 13 && QByteArray::number(n) == line.mid(6)) {
            item.kind = Item::Error;
            item.error = n;
            return true;
        }
    }
    why = "unrecognised line: " + QString::fromLatin1(line.toHex(' '));
    return false;
}

} // namespace

LineClient::LineClient(QObject *parent) : QObject(parent)
{
    connect(&port_, &QSerialPort::readyRead, this, &LineClient::onReadyRead);
}

bool LineClient::open(const QString &path, qint32 baud, QString *why)
{
    close();
    port_.setPortName(path);
    if (!port_.open(QIODevice::ReadWrite)) {
        if (why)
            *why = port_.errorString();
        return false;
    }
    // 8N1 at the HC-06's rate, as the console opens it. A pty ignores the rate but accepts it.
    const bool configured = port_.setBaudRate(baud) && port_.setDataBits(QSerialPort::Data8) &&
                            port_.setParity(QSerialPort::NoParity) &&
                            port_.setStopBits(QSerialPort::OneStop) &&
                            port_.setFlowControl(QSerialPort::NoFlowControl);
    if (!configured) {
        if (why)
            *why = port_.errorString();
        port_.close();
        return false;
    }
    port_.setDataTerminalReady(true); // fails on a pty ("Inappropriate ioctl"): harmless
    port_.clearError();
    partial_.clear();
    synced_ = false;
    return true;
}

void LineClient::close()
{
    if (port_.isOpen()) {
        port_.waitForBytesWritten(200);
        port_.close();
    }
}

void LineClient::send(const QByteArray &bytes)
{
    port_.write(bytes);
    port_.waitForBytesWritten(1000);
}

Reply LineClient::request(const QByteArray &bytes, int timeoutMs)
{
    const int before = finalAt_.size();
    send(bytes);
    waitFor([&] { return finalAt_.size() > before; }, timeoutMs);
    return finalAt_.size() > before ? reply(before) : Reply();
}

void LineClient::pump(int ms)
{
    if (port_.isOpen())
        port_.waitForReadyRead(ms);
    else
        QThread::msleep(static_cast<unsigned long>(ms));
    QCoreApplication::processEvents();
}

bool LineClient::waitFor(const std::function<bool()> &pred, int timeoutMs)
{
    QElapsedTimer timer;
    timer.start();
    while (!pred()) {
        if (timer.elapsed() >= timeoutMs)
            return pred();
        pump(5);
    }
    return true;
}

void LineClient::onReadyRead()
{
    const QByteArray bytes = port_.readAll();
    bytes_ += static_cast<uint64_t>(bytes.size());
    partial_ += bytes;
    int nl;
    while ((nl = partial_.indexOf('\n')) >= 0) {
        QByteArray line = partial_.left(nl);
        partial_.remove(0, nl + 1);
        handleLine(line);
    }
}

void LineClient::handleLine(QByteArray line)
{
    if (line.endsWith('\r'))
        line.chop(1);
    Item item;
    QString why;
    const bool valid = classify(line, item, why);
    if (!synced_) {
        synced_ = true;
        if (!valid)
            return; // the tail of a line that was on its way when we opened the port
    }
    if (!valid) {
        const int boot = line.indexOf("[boot ");
        if (boot >= 0) {
            // A line cut short by a reset, with the boot event right behind it.
            ++cut_;
            handleLine(line.mid(boot));
            return;
        }
        if (!suspect_.isEmpty())
            violation(suspect_);
        suspect_ = why;
        return;
    }
    if (!suspect_.isEmpty()) {
        if (item.kind == Item::Event && line.startsWith("[boot "))
            ++cut_;
        else
            violation(suspect_);
        suspect_.clear();
    }
    const bool afterData = !items_.isEmpty() && items_.last().kind == Item::Data;
    if (afterData && !item.isFinal())
        violation("data line not followed by its reply: " + QString::fromLatin1(items_.last().line) +
                  " then " + QString::fromLatin1(line));
    if (item.isFinal() && afterData)
        item.data = items_.last().line;
    items_.append(item);
    if (item.isFinal())
        finalAt_.append(items_.size() - 1);
}

QStringList LineClient::violations() const
{
    QStringList v = violations_;
    if (!suspect_.isEmpty())
        v << suspect_;
    return v;
}

int LineClient::finals(int from) const
{
    int n = 0;
    for (int i : finalAt_)
        n += i >= from;
    return n;
}

Reply LineClient::reply(int finalNumber) const
{
    Reply r;
    if (finalNumber < 0 || finalNumber >= finalAt_.size())
        return r;
    const Item &item = items_.at(finalAt_.at(finalNumber));
    r.received = true;
    r.ok = item.kind == Item::Ok;
    r.error = item.error;
    r.data = item.data;
    r.index = finalAt_.at(finalNumber);
    return r;
}

int LineClient::indexOfEvent(const QByteArray &event, int from) const
{
    for (int i = std::max(0, from); i < items_.size(); ++i)
        if (items_.at(i).kind == Item::Event && items_.at(i).line == event)
            return i;
    return -1;
}

bool LineClient::waitForEvent(const QByteArray &event, int from, int timeoutMs)
{
    return waitFor([&] { return indexOfEvent(event, from) >= 0; }, timeoutMs);
}

QVector<const Item *> LineClient::telemetry(int from, int to) const
{
    QVector<const Item *> out;
    const int end = to < 0 ? items_.size() : std::min<int>(to, items_.size());
    for (int i = std::max(0, from); i < end; ++i)
        if (items_.at(i).kind == Item::Telemetry)
            out.append(&items_.at(i));
    return out;
}

const Item *LineClient::lastTelemetry() const
{
    for (int i = items_.size() - 1; i >= 0; --i)
        if (items_.at(i).kind == Item::Telemetry)
            return &items_.at(i);
    return nullptr;
}

bool LineClient::waitForTelemetry(int from, int n, int timeoutMs)
{
    return waitFor([&] { return telemetry(from).size() >= n; }, timeoutMs);
}

bool LineClient::waitForState(const char *states, int from, int timeoutMs)
{
    const QByteArray wanted(states);
    return waitFor(
        [&] {
            for (const Item *t : telemetry(from))
                if (wanted.contains(t->state()))
                    return true;
            return false;
        },
        timeoutMs);
}

QList<QByteArray> LineClient::events(int from, int to) const
{
    QList<QByteArray> out;
    const int end = to < 0 ? items_.size() : std::min<int>(to, items_.size());
    for (int i = std::max(0, from); i < end; ++i)
        if (items_.at(i).kind == Item::Event)
            out.append(items_.at(i).line);
    return out;
}

} // namespace simtest
