#pragma once
// Loads the German translation (or none) for the chosen language or the system locale.
#include <QString>

class QApplication;
class QTranslator;

namespace dynalabel::ui {

/// Installs the translator for `language` ("" = system locale, "en", "de"); returns the code
/// actually used. Replaces a translator installed earlier.
QString installTranslation(QApplication& app, const QString& language);

}  // namespace dynalabel::ui
