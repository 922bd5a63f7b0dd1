#pragma once
// User settings kept with QSettings: author name, language, recent projects, labeler
// parameters, view defaults.
#include <QString>
#include <QStringList>

#include "core/occupancy/labeler_config.hpp"

namespace dynalabel::ui {

class AppSettings {
 public:
  static QString author();
  static void setAuthor(const QString& name);
  /// "" (follow the system locale), "en" or "de".
  static QString language();
  static void setLanguage(const QString& code);
  static QStringList recentProjects();
  static void addRecentProject(const QString& path);
  static occupancy::LabelerConfig labelerConfig();
  static void setLabelerConfig(const occupancy::LabelerConfig& config);
  static int pointSize();
  static void setPointSize(int size);
  static bool demoShown();
  static void setDemoShown(bool shown);
};

}  // namespace dynalabel::ui
