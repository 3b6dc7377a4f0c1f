// voicepanel.h - forwarding phrases to the robot as a phone's voice app would, Enter to send.
//
// While the caregiver types, the panel shows what the robot will make of the phrase, using the
// firmware's own matcher on the robot's food names and bowls in use (previewVoice in core), so
// "I want soup" reads "bowl 2: soup" before it is sent. A phrase that the preview reads as stop
// also sends the real-time stop byte at once. The history lists each phrase with the robot's
// reply and the [voice ...] and [cycle ...] events that followed it.
#ifndef SPOONFUL_APP_VOICEPANEL_H
#define SPOONFUL_APP_VOICEPANEL_H

#include <QPointer>
#include <QWidget>

class QLabel;
class QLineEdit;
class QPushButton;
class QTreeWidget;
class QTreeWidgetItem;

namespace spoonful {
class Connection;
class ConsoleModel;
struct VoicePreview;
} // namespace spoonful

namespace spoonful::ui {

class VoicePanel : public QWidget {
    Q_OBJECT
public:
    explicit VoicePanel(spoonful::Connection *connection, QWidget *parent = nullptr);

    static constexpr int kHistoryMax = 200; // phrases kept in the list

    enum Column { PhraseColumn, UnderstoodColumn, ReplyColumn, FollowedColumn };

protected:
    void changeEvent(QEvent *event) override;

private:
    void build();
    void retranslate();
    void refreshStatus();
    void refreshPreview();
    void send();
    void onEvent(const QString &text);
    QString describe(const spoonful::VoicePreview &p) const;
    bool ready() const;

    QPointer<spoonful::Connection> connection_;
    spoonful::ConsoleModel *model_ = nullptr;

    QLabel *status_ = nullptr;
    QLabel *inputLabel_ = nullptr;
    QLineEdit *input_ = nullptr;
    QPushButton *send_ = nullptr;
    QLabel *previewLabel_ = nullptr;
    QLabel *preview_ = nullptr;
    QLabel *historyLabel_ = nullptr;
    QTreeWidget *history_ = nullptr;
    QPushButton *clear_ = nullptr;
    QTreeWidgetItem *latest_ = nullptr; // the phrase the next events belong to
};

} // namespace spoonful::ui

#endif
