#pragma once
// Loads the German translation (or none) for the chosen language or the system locale, with
// Qt's own translation for its dialogs and buttons.
#include <QString>

class QApplication;
class QTranslator;

namespace dynalabel::ui {

/// Installs the translator for `language` ("" = system locale, "en", "de"); returns the code
/// actually used. Replaces a translator installed earlier.
QString installTranslation(QApplication& app, const QString& language);
/// True when Qt's own German strings were found too (package qt6-translations-l10n).
bool qtTranslationInstalled();

}  // namespace dynalabel::ui
