#include "ui/app_settings.hpp"

#include <QSettings>
#include <nlohmann/json.hpp>

namespace dynalabel::ui {

QString AppSettings::author() {
  const QString name = QSettings().value("author").toString();
  return name.isEmpty() ? qEnvironmentVariable("USER", "annotator") : name;
}
void AppSettings::setAuthor(const QString& name) {
  QSettings().setValue("author", name);
}

QString AppSettings::language() {
  return QSettings().value("language").toString();
}
void AppSettings::setLanguage(const QString& code) {
  QSettings().setValue("language", code);
}

QStringList AppSettings::recentProjects() {
  return QSettings().value("recentProjects").toStringList();
}
void AppSettings::addRecentProject(const QString& path) {
  QStringList list = recentProjects();
  list.removeAll(path);
  list.prepend(path);
  while (list.size() > 8) list.removeLast();
  QSettings().setValue("recentProjects", list);
}

occupancy::LabelerConfig AppSettings::labelerConfig() {
  const QString stored = QSettings().value("labelerConfig").toString();
  if (stored.isEmpty()) return {};
  try {
    return occupancy::LabelerConfig::fromJson(nlohmann::json::parse(stored.toStdString()),
                                              "settings");
  } catch (const std::exception&) {
    return {};  // settings from an older version: fall back to the defaults
  }
}
void AppSettings::setLabelerConfig(const occupancy::LabelerConfig& config) {
  QSettings().setValue("labelerConfig", QString::fromStdString(config.toJson().dump()));
}

int AppSettings::pointSize() {
  return QSettings().value("pointSize", 2).toInt();
}
void AppSettings::setPointSize(int size) {
  QSettings().setValue("pointSize", size);
}

namespace {
QString viewKey(const QString& project_path) {
  // A path holds '/', which QSettings reads as groups: keep it as one key.
  return "projectViews/" + QString::fromLatin1(project_path.toUtf8().toBase64(
                               QByteArray::Base64UrlEncoding | QByteArray::OmitTrailingEquals));
}
}  // namespace

ProjectView AppSettings::projectView(const QString& project_path) {
  const QStringList v = QSettings().value(viewKey(project_path)).toStringList();
  ProjectView view;
  if (v.size() == 3) {
    view.sequence = v[0].toLongLong();
    view.scan = static_cast<std::size_t>(v[1].toULongLong());
    view.compare_set = v[2].toLongLong();
  }
  return view;
}
void AppSettings::setProjectView(const QString& project_path, const ProjectView& view) {
  QSettings().setValue(viewKey(project_path),
                       QStringList{QString::number(view.sequence), QString::number(view.scan),
                                   QString::number(view.compare_set)});
}

bool AppSettings::demoShown() {
  return QSettings().value("demoShown", false).toBool();
}
void AppSettings::setDemoShown(bool shown) {
  QSettings().setValue("demoShown", shown);
}

}  // namespace dynalabel::ui
