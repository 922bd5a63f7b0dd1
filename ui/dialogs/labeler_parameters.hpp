#pragma once
// The labeller's parameters as an annotator reads them in the settings: a sentence, a unit and
// whether the paper gives the value; the identifier (as in labeler.json) stays in a tooltip.
#include <QString>

namespace dynalabel::ui {

struct ParameterText {
  QString description;  ///< translated
  QString unit;         ///< "m", "°", "scans", ... or empty
};

/// The text of a LabelerConfig field by its identifier; the identifier itself when unknown.
ParameterText parameterText(const std::string& identifier);
/// "from the paper", "beyond the paper", "execution" for the config's groups.
QString parameterGroupName(const std::string& group);

}  // namespace dynalabel::ui
