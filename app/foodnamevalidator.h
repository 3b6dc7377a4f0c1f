// foodnamevalidator.h - a food-name field as the robot takes names (core/foodnames.h).
//
// Upper case and accents are folded while typing and a character no name may hold is not
// taken. Whether the name can be a food beside the other bowls' names (no command word, no
// other bowl's name, not empty) is for the view to say beside the fields as they are typed,
// and for ConsoleModel to check again before anything is sent or saved: a swap of two names
// passes through a clash while it is typed.
#ifndef SPOONFUL_APP_FOODNAMEVALIDATOR_H
#define SPOONFUL_APP_FOODNAMEVALIDATOR_H

#include <QValidator>

#include "foodnames.h"

namespace spoonful::ui {

class FoodNameValidator : public QValidator {
public:
    using QValidator::QValidator;
    State validate(QString &input, int &) const override
    {
        const FoodNameCheck c = checkFoodName(input);
        if (c.verdict == FoodNameCheck::Verdict::Invalid)
            return Invalid;
        input = c.name;
        // A space at the end waits for the next word; anything else is the model's to judge.
        return c.name.endsWith(QLatin1Char(' ')) ? Intermediate : Acceptable;
    }
};

} // namespace spoonful::ui

#endif
