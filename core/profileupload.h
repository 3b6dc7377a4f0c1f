// profileupload.h - sends a profile to the robot: every value, food and pose the robot does not
// hold, one at a time, then saves the robot's EEPROM ($W).
//
// Each step goes after the previous reply, so that a refusal stops what follows. The table
// plane and the calibration go after the poses (the robot refuses a plane that would leave a
// pose below it, and a pose below its present plane); a step refused as below the table is
// tried again once the others have gone, and the upload fails only when a round moves nothing.
// Bowls that trade names go by a stand-in name (foodRenames), not counted as a change.
// ConsoleModel::upload checks the profile first and runs one of these; messages are translated
// (spoonful::ProfileUpload).
#ifndef SPOONFUL_CORE_PROFILEUPLOAD_H
#define SPOONFUL_CORE_PROFILEUPLOAD_H

#include <QObject>
#include <QPointer>
#include <QString>
#include <QVector>

#include <functional>

#include "profile.h"

namespace spoonful {

class RobotClient;

class ProfileUpload : public QObject {
    Q_OBJECT
public:
    using Done = std::function<void(bool ok, const QString &message)>;

    struct Step {
        enum class Kind { Value, Food, Pose } kind;
        int index;              // setting, bowl or slot
        QByteArray name = {};   // Food: the name to send
        bool temporary = false; // Food: a stand-in while bowls trade names (not a change)
        QString what() const;   // "setting table", "food 2", "pose b1.dip", for people
    };
    // Everything target holds that robot does not, in the order they are sent.
    static QVector<Step> changes(const Profile &target, const Profile &robot);

    // target must be valid (Profile::toSettings); the robot's side is client's state now.
    ProfileUpload(RobotClient *client, const Profile &target, QObject *parent = nullptr);

    // The changes counted for progress (stand-in names are not).
    int total() const { return total_; }
    // Sends the changes and saves; done once, with what was sent or where it stopped.
    void start(Done done);

signals:
    void progress(int sent, int total);

private:
    void next();
    void finish(bool ok, const QString &message);
    void send(const Step &step);

    QPointer<RobotClient> client_;
    Settings target_{};
    QVector<Step> pending_, deferred_;
    QString deferredWhy_;
    bool progressed_ = false;
    int sent_ = 0, total_ = 0;
    Done done_;
};

} // namespace spoonful

#endif
