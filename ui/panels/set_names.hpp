#pragma once
// How a label set is named wherever the user picks one: its id and name, and a tooltip with
// its kind, origin and parameters (the labeller's settings, the model it came from).
#include <QString>

#include "core/store/project.hpp"

namespace dynalabel::ui {

QString kindName(store::LabelSetKind kind);
/// "2: auto 2".
QString setDisplayName(const store::LabelSetRecord& set);
/// Kind, author, creation time, parent and the stored parameters, one per line.
QString labelSetToolTip(const store::LabelSetRecord& set);

}  // namespace dynalabel::ui
