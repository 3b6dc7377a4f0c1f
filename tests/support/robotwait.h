// robotwait.h - test helpers shared by the core and console tests: run one callback-style
// RobotClient request to its end, and a translator that marks strings so a test can see a
// language change reach every widget.
#ifndef SPOONFUL_TEST_ROBOTWAIT_H
#define SPOONFUL_TEST_ROBOTWAIT_H

#include <QCoreApplication>
#include <QElapsedTimer>
#include <QTranslator>
#include <functional>
#include <initializer_list>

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

// Marks every string of the contexts it is given, «source» unless told another mark, so a
// test sees a language change reach each text. A context ending in "::" stands for every
// context in that namespace (the default: the whole console); any other is matched exactly.
// Plurals' %n is filled in by QCoreApplication::translate, as for a real translation.
class MarkingTranslator : public QTranslator {
public:
    MarkingTranslator(std::initializer_list<QByteArray> contexts = {"spoonful::ui::"},
                      const QString &open = QStringLiteral("«"), const QString &close = QStringLiteral("»"))
        : contexts_(contexts), open_(open), close_(close)
    {
    }
    explicit MarkingTranslator(const QByteArray &context) : MarkingTranslator({context}) {}

    QString translate(const char *context, const char *source, const char *, int) const override
    {
        const QByteArray c(context);
        for (const QByteArray &marked : contexts_)
            if (marked.endsWith("::") ? c.startsWith(marked) : c == marked)
                return open_ + QString::fromUtf8(source) + close_;
        return QString();
    }
    bool isEmpty() const override { return false; }
    // The text as a marked translation gives it.
    QString marked(const QString &text) const { return open_ + text + close_; }

private:
    QByteArrayList contexts_;
    QString open_, close_;
};

} // namespace test
} // namespace spoonful

#endif
