// connection.cpp - see connection.h.
#include "connection.h"

#include <QTimer>

namespace spoonful {

Connection::Connection(QObject *parent) : QObject(parent)
{
    connect(&client_, &RobotClient::lost, this, [this](const QString &why) {
        problem_ = why;
        emit problem(why);
        // The link itself may still be open (a hung robot): close it and let the reconnector
        // bring it back. close() counts as the user's, so restart the reconnector after it.
        if (link_ && link_->state() != Link::State::Closed) {
            link_->close();
            QTimer::singleShot(500, this, [this] {
                if (reconnector_)
                    reconnector_->start();
            });
        }
    });
    connect(&client_, &RobotClient::incompatible, this, [this](const QString &why) {
        problem_ = why;
        emit problem(why);
    });
}

Connection::~Connection()
{
    client_.setLink(nullptr);
    if (reconnector_)
        reconnector_->stop();
}

void Connection::connectTo(std::unique_ptr<Link> link)
{
    disconnectFromRobot();
    link_ = std::move(link);
    if (!link_)
        return;
    connect(link_.get(), &Link::failed, this, [this](Link::Failure, const QString &message) {
        problem_ = message;
        emit problem(message);
    });
    reconnector_.reset(new Reconnector(link_.get()));
    client_.setLink(link_.get());
    reconnector_->start();
}

void Connection::disconnectFromRobot()
{
    client_.setLink(nullptr);
    if (reconnector_)
        reconnector_->stop();
    reconnector_.reset();
    link_.reset();
}

} // namespace spoonful
