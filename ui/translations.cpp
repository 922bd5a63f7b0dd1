#include "ui/translations.hpp"

#include <QApplication>
#include <QLibraryInfo>
#include <QLocale>
#include <QTranslator>

namespace dynalabel::ui {
namespace {

/// The translators installed now: dynalabel's own and Qt's (its dialogs' buttons).
std::vector<QTranslator*>& installed() {
  static std::vector<QTranslator*> translators;
  return translators;
}

bool install(QApplication& app, const QString& file, const QString& directory = {}) {
  auto* translator = new QTranslator(&app);
  if (!translator->load(file, directory)) {
    delete translator;
    return false;
  }
  app.installTranslator(translator);
  installed().push_back(translator);
  return true;
}

}  // namespace

QString installTranslation(QApplication& app, const QString& language) {
  for (QTranslator* t : installed()) {
    app.removeTranslator(t);
    delete t;
  }
  installed().clear();
  const QString code = language.isEmpty() ? QLocale::system().name().left(2) : language;
  if (code == "de" && install(app, ":/i18n/dynalabel_de.qm")) {
    // Qt's own strings (Close, Cancel, the file dialog) from the system's Qt translations.
    install(app, "qtbase_de", QLibraryInfo::path(QLibraryInfo::TranslationsPath));
    return "de";
  }
  return "en";
}

bool qtTranslationInstalled() {
  return installed().size() > 1;
}

}  // namespace dynalabel::ui
