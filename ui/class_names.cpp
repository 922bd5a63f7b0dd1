#include "ui/class_names.hpp"

#include <QCoreApplication>

#include "core/scan/label_table.hpp"

namespace dynalabel::ui {
namespace {

// The built-in table's names (resources/label_classes.yaml), listed here so that lupdate finds
// them; a name not listed (a user's own table) is shown as it is.
[[maybe_unused]] constexpr const char* kBuiltinNames[] = {
    QT_TRANSLATE_NOOP("LabelClass", "unlabeled"),
    QT_TRANSLATE_NOOP("LabelClass", "outlier"),
    QT_TRANSLATE_NOOP("LabelClass", "static"),
    QT_TRANSLATE_NOOP("LabelClass", "car"),
    QT_TRANSLATE_NOOP("LabelClass", "bicycle"),
    QT_TRANSLATE_NOOP("LabelClass", "bus"),
    QT_TRANSLATE_NOOP("LabelClass", "motorcycle"),
    QT_TRANSLATE_NOOP("LabelClass", "on-rails"),
    QT_TRANSLATE_NOOP("LabelClass", "truck"),
    QT_TRANSLATE_NOOP("LabelClass", "other-vehicle"),
    QT_TRANSLATE_NOOP("LabelClass", "person"),
    QT_TRANSLATE_NOOP("LabelClass", "bicyclist"),
    QT_TRANSLATE_NOOP("LabelClass", "motorcyclist"),
    QT_TRANSLATE_NOOP("LabelClass", "road"),
    QT_TRANSLATE_NOOP("LabelClass", "parking"),
    QT_TRANSLATE_NOOP("LabelClass", "sidewalk"),
    QT_TRANSLATE_NOOP("LabelClass", "other-ground"),
    QT_TRANSLATE_NOOP("LabelClass", "building"),
    QT_TRANSLATE_NOOP("LabelClass", "fence"),
    QT_TRANSLATE_NOOP("LabelClass", "other-structure"),
    QT_TRANSLATE_NOOP("LabelClass", "lane-marking"),
    QT_TRANSLATE_NOOP("LabelClass", "vegetation"),
    QT_TRANSLATE_NOOP("LabelClass", "trunk"),
    QT_TRANSLATE_NOOP("LabelClass", "terrain"),
    QT_TRANSLATE_NOOP("LabelClass", "pole"),
    QT_TRANSLATE_NOOP("LabelClass", "traffic-sign"),
    QT_TRANSLATE_NOOP("LabelClass", "other-object"),
    QT_TRANSLATE_NOOP("LabelClass", "moving"),
    QT_TRANSLATE_NOOP("LabelClass", "moving-car"),
    QT_TRANSLATE_NOOP("LabelClass", "moving-bicyclist"),
    QT_TRANSLATE_NOOP("LabelClass", "moving-person"),
    QT_TRANSLATE_NOOP("LabelClass", "moving-motorcyclist"),
    QT_TRANSLATE_NOOP("LabelClass", "moving-on-rails"),
    QT_TRANSLATE_NOOP("LabelClass", "moving-bus"),
    QT_TRANSLATE_NOOP("LabelClass", "moving-truck"),
    QT_TRANSLATE_NOOP("LabelClass", "moving-other-vehicle"),
};

}  // namespace

QString className(std::uint16_t id) {
  const std::string name = LabelTable::builtin().name(id);
  return QCoreApplication::translate("LabelClass", name.c_str());
}

}  // namespace dynalabel::ui
