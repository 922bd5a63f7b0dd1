#include "ui/panels/set_names.hpp"

#include <QCoreApplication>
#include <nlohmann/json.hpp>

namespace dynalabel::ui {
namespace {

/// The parameters as "key: value" lines, nested objects flattened with dots: each level's own
/// values first, then its groups, the paper's before the others (the keys come sorted, and the
/// tooltip shows only the first lines: the added rules must not push the method's out of it).
void describe(const nlohmann::json& j, const std::string& prefix, QStringList& lines) {
  const auto keyOf = [&](const std::string& k) { return prefix.empty() ? k : prefix + "." + k; };
  for (auto it = j.begin(); it != j.end(); ++it)
    if (!it->is_object() && !it->is_array())
      lines << QString::fromStdString(keyOf(it.key()) + ": " + it->dump());
  if (j.contains("paper") && j["paper"].is_object()) describe(j["paper"], keyOf("paper"), lines);
  for (auto it = j.begin(); it != j.end(); ++it)
    if (it->is_object() && it.key() != "paper") describe(*it, keyOf(it.key()), lines);
}

}  // namespace

QString kindName(store::LabelSetKind kind) {
  switch (kind) {
    case store::LabelSetKind::GroundTruth:
      return QCoreApplication::translate("LabelSet", "ground truth");
    case store::LabelSetKind::Auto:
      return QCoreApplication::translate("LabelSet", "automatic");
    case store::LabelSetKind::Model:
      return QCoreApplication::translate("LabelSet", "3D-MiniNet");
    case store::LabelSetKind::Manual:
      return QCoreApplication::translate("LabelSet", "manual");
  }
  return {};
}

QString setDisplayName(const store::LabelSetRecord& set) {
  return QStringLiteral("%1: %2").arg(set.id).arg(QString::fromStdString(set.name));
}

QString labelSetToolTip(const store::LabelSetRecord& set) {
  QStringList lines;
  lines << QCoreApplication::translate("LabelSet", "%1, %2")
               .arg(setDisplayName(set), kindName(set.kind));
  if (!set.author.empty())
    lines
        << QCoreApplication::translate("LabelSet", "by %1").arg(QString::fromStdString(set.author));
  lines << QCoreApplication::translate("LabelSet", "created %1")
               .arg(QString::fromStdString(set.created_at));
  if (set.parent_id)
    lines << QCoreApplication::translate("LabelSet", "copy of set %1").arg(*set.parent_id);
  const auto params = nlohmann::json::parse(set.params, nullptr, false);
  if (params.is_object() && !params.empty()) {
    QStringList values;
    describe(params, "", values);
    constexpr int kMostShown = 30;  // a tooltip, not a report
    if (values.size() > kMostShown) {
      const auto more = values.size() - kMostShown;
      values = values.mid(0, kMostShown);
      values << QCoreApplication::translate("LabelSet", "... and %1 more").arg(more);
    }
    lines << QCoreApplication::translate("LabelSet", "parameters:") << values;
  }
  return lines.join('\n');
}

}  // namespace dynalabel::ui
