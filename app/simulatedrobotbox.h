// simulatedrobotbox.h - the Connect view's first way to a robot, and the default: the robot's
// own firmware running on this computer, so the console is useful with no hardware.
#ifndef SPOONFUL_APP_SIMULATEDROBOTBOX_H
#define SPOONFUL_APP_SIMULATEDROBOTBOX_H

#include <QGroupBox>

class QLabel;
class QPushButton;

namespace spoonful::ui {

class SimulatedRobotBox : public QGroupBox {
    Q_OBJECT
public:
    explicit SimulatedRobotBox(QWidget *parent = nullptr);

    QWidget *connectButton() const; // for the panel's tab order

signals:
    void connectClicked();

protected:
    void changeEvent(QEvent *event) override;

private:
    void retranslate();

    QLabel *text_ = nullptr;
    QPushButton *connect_ = nullptr;
};

} // namespace spoonful::ui

#endif
