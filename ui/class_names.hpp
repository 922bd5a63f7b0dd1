#pragma once
// Class names as the user reads them: the label table's names, translated.
#include <cstdint>

#include <QString>

namespace dynalabel::ui {

/// Name of a class id for display ("moving", "person", ...), in the interface's language.
QString className(std::uint16_t id);

}  // namespace dynalabel::ui
