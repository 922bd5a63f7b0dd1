#include "ui/command_line.hpp"

#include <QApplication>
#include <QCommandLineParser>

namespace dynalabel::ui {

GuiOptions parseCommandLine(QApplication& app) {
  auto tr = [](const char* text) { return QCoreApplication::translate("CommandLine", text); };
  QCommandLineParser parser;
  parser.setApplicationDescription(
      tr("Review and correct labels of moving objects in LiDAR sequences"));
  parser.addHelpOption();
  parser.addVersionOption();
  const QCommandLineOption demo("demo", tr("Start the built-in demo"));
  const QCommandLineOption folder("demo-folder", tr("Where to put the demo"), "folder");
  parser.addOption(demo);
  parser.addOption(folder);
  parser.addPositionalArgument("project", tr("Project file to open"));
  parser.process(app);
  GuiOptions o;
  o.demo = parser.isSet(demo);
  o.demo_folder = parser.value(folder);
  if (!parser.positionalArguments().isEmpty()) o.project = parser.positionalArguments().first();
  return o;
}

}  // namespace dynalabel::ui
