#pragma once
// User settings kept with QSettings: author name, language, recent projects, labeler
// parameters, view defaults, where each project was left.
#include <QString>
#include <QStringList>

#include "core/occupancy/labeler_config.hpp"

namespace dynalabel::ui {

/// Where the user left a project: the sequence, its scan and the set compared with.
struct ProjectView {
  std::int64_t sequence = 0;
  std::size_t scan = 0;
  std::int64_t compare_set = 0;  ///< 0: none
};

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
  static ProjectView projectView(const QString& project_path);
  static void setProjectView(const QString& project_path, const ProjectView& view);
  static bool demoShown();
  static void setDemoShown(bool shown);
};

}  // namespace dynalabel::ui
