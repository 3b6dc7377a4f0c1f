// settingspanel.h - the console's profile: its settings, the pose library, and the robot.
//
// The values shown are the open profile's (ConsoleModel), edited here and saved to its file at
// once. A banner appears whenever the profile and the robot's state differ, listing the fields;
// the robot is the source of truth, so nothing goes to it until "Upload to robot" (every changed
// value and pose, then $W) and "Take the robot's values" copies the robot into the profile.
// Profiles are created, switched, renamed (their display name), imported and exported here.
// The panel is the robot line, the message line and the upload; each part is its own widget:
// the banner (DifferenceBanner), the profile (ProfileBox) and the four groups of settings
// (SettingGroupBox). The parts speak in this panel's translation context (SettingsPanel::tr),
// so the panel's translations stay whole.
#ifndef SPOONFUL_APP_SETTINGSPANEL_H
#define SPOONFUL_APP_SETTINGSPANEL_H

#include <QPointer>
#include <QWidget>

#include <array>

class QLabel;
class QPushButton;
class QTabWidget;

#include "words.h"

namespace spoonful {
class Connection;
class ConsoleModel;
} // namespace spoonful

namespace spoonful::ui {

class MessageLabel;

class DifferenceBanner;
class ProfileBox;
class UnlockBox;
class SettingGroupBox;

class SettingsPanel : public QWidget {

    Q_OBJECT
public:
    explicit SettingsPanel(spoonful::Connection *connection, QWidget *parent = nullptr);
    ~SettingsPanel() override;

public slots:
    // What the Import and Export buttons do once their file dialog has a file.
    void importFrom(const QString &path);
    void exportTo(const QString &path);
    // Shows the page (feeding; choosing and calibration; profile, lock and firmware) that holds w.
    void showPageOf(const QWidget *w);

protected:
    void changeEvent(QEvent *event) override;

private:
    void build();
    void retranslate();
    void refreshProfiles();
    void refreshValues();
    void refreshDifferences();
    void refreshRobotLine();
    void upload();
    void showMessage(const Words &words);

    QPointer<spoonful::Connection> connection_;
    spoonful::ConsoleModel *model_ = nullptr;
    int lastFlags_ = -1;

    QLabel *robotLine_ = nullptr;
    QTabWidget *pages_ = nullptr;
    QMetaObject::Connection focusWatch_;
    DifferenceBanner *banner_ = nullptr;
    ProfileBox *profile_ = nullptr;
    UnlockBox *unlock_ = nullptr; // the setup lock: its code goes with the profile when asked
    std::array<SettingGroupBox *, 5> groups_{}; // SettingGroupBox::kGroups
    MessageLabel *message_ = nullptr; // says its message again in a new language
    QPushButton *upload_ = nullptr;
};

} // namespace spoonful::ui

#endif
