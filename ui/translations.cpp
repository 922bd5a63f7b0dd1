#include "ui/translations.hpp"

#include <QApplication>
#include <QLocale>
#include <QTranslator>

namespace dynalabel::ui {

QString installTranslation(QApplication& app, const QString& language) {
  static QTranslator* current = nullptr;
  if (current) {
    app.removeTranslator(current);
    delete current;
    current = nullptr;
  }
  const QString code = language.isEmpty() ? QLocale::system().name().left(2) : language;
  if (code == "de") {
    auto* translator = new QTranslator(&app);
    if (translator->load(":/i18n/dynalabel_de.qm")) {
      app.installTranslator(translator);
      current = translator;
      return "de";
    }
    delete translator;
  }
  return "en";
}

}  // namespace dynalabel::ui
