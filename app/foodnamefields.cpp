// foodnamefields.cpp - see foodnamefields.h. The rules themselves are core's (foodnames.h).
#include "foodnamefields.h"

#include <QEvent>
#include <QLabel>
#include <QLineEdit>

#include "foodnamevalidator.h"

namespace spoonful::ui {

FoodNameFields::FoodNameFields(const QString &prefix, Wording wording, QWidget *owner)
    : QObject(owner), wording_(wording)
{
    for (int b = 0; b < proto::kMaxBowls; ++b) {
        labels_[b] = new QLabel(owner);
        fields_[b] = new QLineEdit(owner);
        fields_[b]->setObjectName(prefix + QStringLiteral(".food.%1").arg(b + 1));
        fields_[b]->setMaxLength(proto::kFoodNameMax);
        fields_[b]->setValidator(new FoodNameValidator(fields_[b]));
        labels_[b]->setBuddy(fields_[b]);
        connect(fields_[b], &QLineEdit::textEdited, this, [this] {
            refreshHint();
            emit edited();
        });
        connect(fields_[b], &QLineEdit::returnPressed, this, &FoodNameFields::submitted);
        connect(fields_[b], &QLineEdit::editingFinished, this, &FoodNameFields::finished);
    }
    hint_ = new QLabel(owner);
    hint_->setObjectName(prefix + QStringLiteral(".foodHint"));
    hint_->setWordWrap(true);
    hint_->setTextFormat(Qt::PlainText);
    hint_->setVisible(false);
    retranslate();
}

FoodNames FoodNameFields::typed() const
{
    FoodNames names;
    for (int b = 0; b < proto::kMaxBowls; ++b)
        names[b] = checkFoodName(fields_[b]->text()).name;
    return names;
}

void FoodNameFields::setNames(const FoodNames &names)
{
    for (int b = 0; b < proto::kMaxBowls; ++b)
        fields_[b]->setText(names[b]); // clears the modified flag
    refreshHint();
}

void FoodNameFields::setEnabled(bool on)
{
    for (QLineEdit *f : fields_)
        f->setEnabled(on);
}

void FoodNameFields::refreshHint()
{
    const FoodNames names = typed();
    QString text;
    for (int b = 0; b < proto::kMaxBowls && text.isEmpty(); ++b) {
        const FoodNameCheck c = checkFoodName(fields_[b]->text(), uint8_t(b), names);
        if (c.verdict != FoodNameCheck::Verdict::Acceptable)
            text = tr("Bowl %1: %2.").arg(b + 1).arg(c.reason);
    }
    hint_->setText(text);
    hint_->setVisible(!text.isEmpty());
}

bool FoodNameFields::event(QEvent *event)
{
    if (event->type() == QEvent::LanguageChange)
        retranslate();
    return QObject::event(event);
}

void FoodNameFields::retranslate()
{
    for (int b = 0; b < proto::kMaxBowls; ++b) {
        fields_[b]->setAccessibleName(tr("Food in bowl %1").arg(b + 1));
        if (wording_ == Wording::Robot) {
            labels_[b]->setText(tr("Bowl %1:").arg(b + 1));
            fields_[b]->setToolTip(tr("Up to %1 letters a-z, spaces and hyphens; not a command word such as "
                                      "\"stop\", and not another bowl's name. Enter sends the changed names")
                                       .arg(proto::kFoodNameMax));
        } else {
            labels_[b]->setText(tr("Food in bowl %1:").arg(b + 1));
            fields_[b]->setToolTip(tr("How the person orders this bowl: up to %1 letters a-z, spaces and "
                                      "hyphens, no command word such as \"stop\", not another bowl's name")
                                       .arg(proto::kFoodNameMax));
        }
    }
    refreshHint();
}

} // namespace spoonful::ui
