#pragma once
// The label class table (ids, names, colours), loaded from resources/label_classes.yaml, which
// is embedded into the library at build time.
#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace dynalabel {

struct LabelClass {
  std::uint16_t id = 0;
  std::string name;
  std::array<std::uint8_t, 3> rgb{0, 0, 0};
  bool moving = false;
};

class LabelTable {
 public:
  /// The built-in table (SemanticKITTI ids and colours).
  static const LabelTable& builtin();
  /// Parses a table in the format of resources/label_classes.yaml; throws Error.
  static LabelTable fromYaml(std::string_view yaml, const std::string& source_name);

  const std::vector<LabelClass>& classes() const { return classes_; }
  const LabelClass* find(std::uint16_t id) const;
  const LabelClass* findByName(std::string_view name) const;
  /// Colour for any class id; unknown ids get a neutral magenta so they stand out.
  std::array<std::uint8_t, 3> color(std::uint16_t id) const;
  std::string name(std::uint16_t id) const;

 private:
  std::vector<LabelClass> classes_;
  std::vector<int> index_;  // class id -> position in classes_, or -1
};

}  // namespace dynalabel
