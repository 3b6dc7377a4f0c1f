// slowtry.h - trying a pose or a whole cycle at a slow speed, then putting the speed back.
//
// The robot's speed is lowered to the try speed ($speed), the command runs ($G slot or $F bowl),
// and the speed goes back when the try is over: the cycle is done or abandoned, the move
// arrived, or the arm is idle again after being busy (a stop followed by anything else). A try
// that ends while the link is down is put right at the next connection. A speed someone else
// changed meanwhile is left as they set it.
#ifndef SPOONFUL_APP_SLOWTRY_H
#define SPOONFUL_APP_SLOWTRY_H

#include <QObject>
#include <QPointer>

#include <functional>

namespace spoonful {
class RobotClient;
namespace proto {
struct Telemetry;
}
} // namespace spoonful

namespace spoonful::ui {

class SlowTry : public QObject {
    Q_OBJECT
public:
    // Sends the try's command and reports the robot's answer.
    using Command = std::function<void(std::function<void(bool ok, const QString &message)>)>;

    explicit SlowTry(spoonful::RobotClient *client, QObject *parent = nullptr);

    bool running() const { return running_; }
    void start(int slowSpeed, const Command &command);

signals:
    void message(const QString &text); // what happened, for people

private:
    void onTelemetry(const spoonful::proto::Telemetry &t);
    void onEvent(const QString &text);
    void finish();
    void restoreSpeed();

    QPointer<spoonful::RobotClient> client_;
    bool running_ = false;
    bool sawBusy_ = false;
    int normalSpeed_ = 0;
    int loweredTo_ = 0; // 0: the speed is as the robot had it
};

} // namespace spoonful::ui

#endif
