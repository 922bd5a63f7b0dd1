#pragma once
// The GUI's command line: dynalabel [--demo [--demo-folder DIR]] [PROJECT.dlproj]
#include <QString>

class QApplication;

namespace dynalabel::ui {

struct GuiOptions {
  bool demo = false;
  QString demo_folder;
  QString project;
};

GuiOptions parseCommandLine(QApplication& app);

}  // namespace dynalabel::ui
