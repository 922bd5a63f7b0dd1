// dynalabel: the review and correction GUI. Without arguments it opens the last project, or
// the built-in demo on first start; `dynalabel PROJECT.dlproj` opens a project;
// `dynalabel --demo` starts the demo.
#include <QApplication>
#include <QIcon>

#include "ui/app_settings.hpp"
#include "ui/command_line.hpp"
#include "ui/main_window.hpp"
#include "ui/translations.hpp"

int main(int argc, char** argv) {
  QApplication app(argc, argv);
  QApplication::setOrganizationName("dynalabel");
  QApplication::setApplicationName("dynalabel");
  QApplication::setApplicationVersion(DYNALABEL_VERSION);
  QApplication::setWindowIcon(QIcon(":/icons/dynalabel.svg"));
  dynalabel::ui::installTranslation(app, dynalabel::ui::AppSettings::language());
  const auto options = dynalabel::ui::parseCommandLine(app);

  dynalabel::ui::MainWindow window;
  window.show();
  if (options.demo)
    window.startDemo(options.demo_folder);
  else if (!options.project.isEmpty())
    window.openProject(options.project);
  else if (!dynalabel::ui::AppSettings::demoShown())
    window.startDemo();
  else if (!dynalabel::ui::AppSettings::recentProjects().isEmpty())
    window.openProject(dynalabel::ui::AppSettings::recentProjects().first());
  return app.exec();
}
