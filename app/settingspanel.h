// settingspanel.h - the console's profile: its settings, the pose library, and the robot.
//
// The values shown are the open profile's (ConsoleModel), edited here and saved to its file at
// once. A banner appears whenever the profile and the robot's state differ, listing the fields;
// the robot is the source of truth, so nothing goes to it until "Upload to robot" (every changed
// value and pose, then $W) and "Take the robot's values" copies the robot into the profile.
// Profiles are created, switched, renamed (their display name), imported and exported here.
#ifndef SPOONFUL_APP_SETTINGSPANEL_H
#define SPOONFUL_APP_SETTINGSPANEL_H

#include <QPointer>
#include <QWidget>

#include <array>

#include "foodnames.h"
#include "protocol.h"

class QComboBox;
class QFileDialog;
class QFormLayout;
class QFrame;
class QGroupBox;
class QLabel;
class QLineEdit;
class QPushButton;
class QTreeWidget;

namespace spoonful {
class Connection;
class ConsoleModel;
} // namespace spoonful

namespace spoonful::ui {

class SettingsPanel : public QWidget {
    Q_OBJECT
public:
    explicit SettingsPanel(spoonful::Connection *connection, QWidget *parent = nullptr);

public slots:
    // What the Import and Export buttons do once their file dialog has a file.
    void importFrom(const QString &path);
    void exportTo(const QString &path);

protected:
    void changeEvent(QEvent *event) override;

private:
    struct Editor {
        proto::Setting setting;
        QLabel *label = nullptr;
        QWidget *widget = nullptr; // QSpinBox, QDoubleSpinBox (tenths) or QComboBox (+1/-1)
        int scale = 1;             // shown value = stored / scale
    };

    void build();
    void retranslate();
    void refreshProfiles();
    void refreshValues();
    void refreshDifferences();
    void refreshRobotLine();
    void editorChanged(const Editor &e);
    void describeChanged();
    void foodsChanged();
    void refreshFoodHint();
    spoonful::FoodNames typedFoods() const; // the fields' names, folded as the robot stores them
    void createProfile();
    void switchProfile(int index);
    void openImportDialog();
    void openExportDialog();
    void upload();
    void takeRobotValues();
    void showMessage(const QString &text);
    QString settingLabel(proto::Setting s) const;
    QString settingSuffix(proto::Setting s) const;
    void setEditorValue(const Editor &e, int value);
    int editorValue(const Editor &e) const;

    QPointer<spoonful::Connection> connection_;
    spoonful::ConsoleModel *model_ = nullptr;
    bool refreshing_ = false;
    int lastFlags_ = -1;

    QLabel *robotLine_ = nullptr;
    QFrame *banner_ = nullptr;
    QLabel *bannerText_ = nullptr;
    QPushButton *details_ = nullptr;
    QPushButton *takeRobot_ = nullptr;
    QTreeWidget *differences_ = nullptr;
    QLabel *message_ = nullptr;

    QGroupBox *profileBox_ = nullptr;
    QLabel *profileLabel_ = nullptr;
    QComboBox *profile_ = nullptr;
    QLabel *nameLabel_ = nullptr, *personLabel_ = nullptr, *placeLabel_ = nullptr, *notesLabel_ = nullptr;
    QLineEdit *name_ = nullptr, *person_ = nullptr, *place_ = nullptr, *notes_ = nullptr;
    QLabel *newNameLabel_ = nullptr, *newFromLabel_ = nullptr;
    QLineEdit *newName_ = nullptr;
    QComboBox *newFrom_ = nullptr;
    QPushButton *create_ = nullptr, *import_ = nullptr, *export_ = nullptr;
    QLabel *library_ = nullptr; // damaged files, with the store's messages
    QPointer<QFileDialog> dialog_;

    std::array<QGroupBox *, 4> groups_{};
    std::array<QLabel *, proto::kMaxBowls> foodLabel_{};
    std::array<QLineEdit *, proto::kMaxBowls> food_{};
    QLabel *foodHint_ = nullptr; // why the typed names cannot be saved yet, or hidden
    QList<Editor> editors_;
    QPushButton *upload_ = nullptr;
};

} // namespace spoonful::ui

#endif
