// robotwait.h - test helpers shared by the core and console tests: run one callback-style
// RobotClient request to its end, and a translator that marks strings so a test can see a
// language change reach every widget.
#ifndef SPOONFUL_TEST_ROBOTWAIT_H
#define SPOONFUL_TEST_ROBOTWAIT_H

#include <QCoreApplication>
#include <QElapsedTimer>
#include <QTranslator>
#include <functional>

#include "robotclient.h"

namespace spoonful {
namespace test {

// Starts a request with call(callback) and runs the event loop until it is answered; a request
// still open after ms comes back as timedOut.
inline RobotResult wait(const std::function<void(RobotClient::Callback)> &call, int ms = 10000)
{
    RobotResult result;
    bool done = false;
    call([&](const RobotResult &r) {
        result = r;
        done = true;
    });
    QElapsedTimer t;
    t.start();
    while (!done && t.elapsed() < ms)
        QCoreApplication::processEvents(QEventLoop::AllEvents, 10);
    if (!done)
        result.timedOut = true;
    return result;
}

// Returns every string of the contexts starting with prefix as «source».
class MarkingTranslator : public QTranslator {
public:
    explicit MarkingTranslator(const QByteArray &prefix = "spoonful::ui::") : prefix_(prefix) {}
    QString translate(const char *context, const char *source, const char *, int) const override
    {
        if (!QByteArray(context).startsWith(prefix_))
            return QString();
        return QStringLiteral("«%1»").arg(QString::fromUtf8(source));
    }
    bool isEmpty() const override { return false; }

private:
    QByteArray prefix_;
};

} // namespace test
} // namespace spoonful

#endif
