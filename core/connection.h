// connection.h - one robot connection as the console and spoonful-cli hold it.
//
// Owns the Link, keeps it up with a Reconnector (capped back-off, never after the user's own
// disconnect) and runs the RobotClient on it. A robot that goes silent while the link stays
// open (it hung, or a watchdog reset is under way) is closed and reopened the same way.
#ifndef SPOONFUL_CORE_CONNECTION_H
#define SPOONFUL_CORE_CONNECTION_H

#include <QObject>
#include <QPointer>
#include <memory>

#include "link.h"
#include "reconnector.h"
#include "robotclient.h"

namespace spoonful {

class Connection : public QObject {
    Q_OBJECT
public:
    explicit Connection(QObject *parent = nullptr);
    ~Connection() override;

    // Takes the link, opens it and keeps it open until disconnectFromRobot().
    void connectTo(std::unique_ptr<Link> link);
    void disconnectFromRobot();

    Link *link() const { return link_.get(); }
    RobotClient *client() { return &client_; }
    Reconnector *reconnector() const { return reconnector_.get(); }
    QString lastProblem() const { return problem_; }

signals:
    // A failure of the link or the robot, in words that say what to do.
    void problem(const QString &message);

private:
    std::unique_ptr<Link> link_;
    std::unique_ptr<Reconnector> reconnector_;
    RobotClient client_;
    QString problem_;
};

} // namespace spoonful

#endif
