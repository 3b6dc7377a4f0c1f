// teachpanel.h - teaching the robot: jog joints and the spoon, save poses, name foods, try.
//
// Jogging is the firmware's dead-man control (docs/protocol.md): each jog line keeps the arm
// going for 500 ms, so a held button, key or slider repeats its jog (JogRepeater: every 150 ms,
// a tap is exactly one step) and letting go stops the arm.
// Every save goes through the core's path check of the cycles that use the slot
// (ConsoleModel::teach); a refusal says why and teaches nothing. "Try" runs a pose or a whole
// cycle at a slow speed and puts the robot's speed back afterwards (SlowTry).
#ifndef SPOONFUL_APP_TEACHPANEL_H
#define SPOONFUL_APP_TEACHPANEL_H

#include <QPointer>
#include <QWidget>

#include <array>
#include <optional>

#include "foodnames.h"
#include "kinematics.h"
#include "protocol.h"

class QButtonGroup;
class QComboBox;
class QGroupBox;
class QLabel;
class QLineEdit;
class QPushButton;
class QRadioButton;
class QSlider;
class QSpinBox;

namespace spoonful {
class Connection;
class ConsoleModel;
namespace proto {
struct Telemetry;
}
} // namespace spoonful

namespace spoonful::ui {

class JogRepeater;
class SlowTry;

class TeachPanel : public QWidget {
    Q_OBJECT
public:
    explicit TeachPanel(spoonful::Connection *connection, QWidget *parent = nullptr);
    ~TeachPanel() override;

    int selectedJoint() const { return selected_; } // 1-6
    bool coarse() const;
    // A jog held by a button or key: joint 1-6, direction -1/+1 (JogRepeater repeats it).
    void startJog(int joint, int direction, bool coarse);
    void stopJog();
    // A clicked spoon step (Up, Toward, ...) is still being followed to its target.
    bool stepping() const;

protected:
    void changeEvent(QEvent *event) override;
    bool eventFilter(QObject *watched, QEvent *event) override;
    void keyPressEvent(QKeyEvent *event) override;
    void keyReleaseEvent(QKeyEvent *event) override;

private:
    enum class Cartesian { Up, Down, Toward, Away, Left, Right, Level };

    void build();
    void retranslate();
    void refreshEnabled();
    void refreshStatus();
    void refreshFoods(bool force);
    void refreshSlotPose();
    void refreshTryBowls();
    void onTelemetry(const spoonful::proto::Telemetry &t);
    void onEvent(const QString &text);
    bool handleKey(QKeyEvent *event, bool press);
    void selectJoint(int joint);
    void onSlider(int joint, int value);
    void moveSpoon(Cartesian how);
    void saveSlot();
    void sendFoods();
    void refreshFoodHint();
    spoonful::FoodNames typedFoods() const; // the fields' names, folded as the robot stores them
    void tryPose();
    void tryCycle();
    void keepOnRobot();
    void showMessage(const QString &text);
    double cartesianStepInches() const;
    bool ready() const;

    QPointer<spoonful::Connection> connection_;
    spoonful::ConsoleModel *model_ = nullptr;

    // Jogging
    int selected_ = 1;
    JogRepeater *jog_ = nullptr;
    int keyDirection_ = 0; // a jog key held: -1/+1; it ends on release or when the focus moves
    QMetaObject::Connection focusWatch_;
    bool updatingSliders_ = false;
    std::optional<spoonful::ServoPose> cartesianTarget_; // last Cartesian jog while still moving
    spoonful::proto::State lastState_ = spoonful::proto::State::Starting;
    SlowTry *try_ = nullptr;

    // Widgets
    QLabel *status_ = nullptr;
    QLabel *message_ = nullptr;
    QGroupBox *jointsBox_ = nullptr, *cartBox_ = nullptr, *saveBox_ = nullptr, *foodBox_ = nullptr,
              *tryBox_ = nullptr;
    std::array<QLabel *, spoonful::proto::kJoints> jointName_{};
    std::array<QLabel *, spoonful::proto::kJoints> jointValue_{};
    std::array<QSlider *, spoonful::proto::kJoints> slider_{};
    std::array<QPushButton *, spoonful::proto::kJoints> minus_{}, plus_{};
    QLabel *stepLabel_ = nullptr;
    QRadioButton *fine_ = nullptr, *coarse_ = nullptr;
    QLabel *keysHint_ = nullptr;
    QLabel *cartStepLabel_ = nullptr;
    QComboBox *cartStep_ = nullptr;
    QPushButton *up_ = nullptr, *down_ = nullptr, *toward_ = nullptr, *away_ = nullptr,
                *left_ = nullptr, *right_ = nullptr, *level_ = nullptr;
    QLabel *tip_ = nullptr;
    QLabel *slotLabel_ = nullptr;
    QComboBox *slot_ = nullptr;
    QPushButton *save_ = nullptr;
    QLabel *slotPose_ = nullptr;
    QLabel *saveHint_ = nullptr;
    std::array<QLabel *, spoonful::proto::kMaxBowls> foodLabel_{};
    std::array<QLineEdit *, spoonful::proto::kMaxBowls> food_{};
    QLabel *foodHint_ = nullptr; // why a typed name cannot be a food, or hidden
    QPushButton *sendFoods_ = nullptr;
    QLabel *trySpeedLabel_ = nullptr;
    QSpinBox *trySpeed_ = nullptr;
    QPushButton *tryPose_ = nullptr;
    QLabel *tryBowlLabel_ = nullptr;
    QComboBox *tryBowl_ = nullptr;
    QPushButton *tryCycle_ = nullptr;
    QPushButton *store_ = nullptr;
    QLabel *tryHint_ = nullptr;
};

} // namespace spoonful::ui

#endif
