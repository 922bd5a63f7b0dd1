#include "core/scan/label_table.hpp"

#include <yaml-cpp/yaml.h>

#include "core/common/error.hpp"
#include "core/scan/labels.hpp"

namespace dynalabel {
namespace embedded {
extern const std::string_view label_classes_yaml;
}

const LabelTable& LabelTable::builtin() {
  static const LabelTable table = fromYaml(embedded::label_classes_yaml, "label_classes.yaml");
  return table;
}

LabelTable LabelTable::fromYaml(std::string_view yaml, const std::string& source_name) {
  LabelTable table;
  table.index_.assign(65536, -1);
  try {
    const YAML::Node root = YAML::Load(std::string(yaml));
    const YAML::Node classes = root["classes"];
    if (!classes || !classes.IsSequence()) failInFile(source_name, "no 'classes' list");
    for (const auto& node : classes) {
      LabelClass c;
      const int id = node["id"].as<int>();
      if (id < 0 || id > 0xFFFF)
        failInFile(source_name, "class id out of range: " + std::to_string(id));
      c.id = static_cast<std::uint16_t>(id);
      c.name = node["name"].as<std::string>();
      const auto rgb = node["color"].as<std::vector<int>>();
      if (rgb.size() != 3) failInFile(source_name, "colour of class " + c.name + " needs 3 values");
      for (int k = 0; k < 3; ++k) c.rgb[k] = static_cast<std::uint8_t>(rgb[k]);
      c.moving = node["moving"] ? node["moving"].as<bool>() : false;
      if (c.moving != label::isMovingClass(c.id))
        failInFile(source_name,
                   "class " + c.name + ": 'moving' must hold exactly for ids 251..259");
      if (table.index_[c.id] >= 0)
        failInFile(source_name, "duplicate class id " + std::to_string(id));
      table.index_[c.id] = static_cast<int>(table.classes_.size());
      table.classes_.push_back(std::move(c));
    }
  } catch (const YAML::Exception& e) {
    failInFile(source_name, std::string("invalid label table: ") + e.what());
  }
  return table;
}

const LabelClass* LabelTable::find(std::uint16_t id) const {
  const int k = index_.empty() ? -1 : index_[id];
  return k < 0 ? nullptr : &classes_[static_cast<std::size_t>(k)];
}

const LabelClass* LabelTable::findByName(std::string_view name) const {
  for (const auto& c : classes_)
    if (c.name == name) return &c;
  return nullptr;
}

std::array<std::uint8_t, 3> LabelTable::color(std::uint16_t id) const {
  const LabelClass* c = find(id);
  return c ? c->rgb : std::array<std::uint8_t, 3>{255, 0, 255};
}

std::string LabelTable::name(std::uint16_t id) const {
  const LabelClass* c = find(id);
  return c ? c->name : "class " + std::to_string(id);
}

}  // namespace dynalabel
