#pragma once
// User settings: author name for edits and reviews, language, point size and the labeler's
// parameters (the paper's defaults, editable; invalid values are refused).
#include <string>

#include <QDialog>

class QLineEdit;
class QComboBox;
class QSpinBox;
class QTableWidget;

namespace dynalabel::ui {

class SettingsDialog : public QDialog {
  Q_OBJECT
 public:
  explicit SettingsDialog(QWidget* parent = nullptr);
  void accept() override;

 private:
  /// The labeller parameter of a table row, as named in labeler.json.
  std::string identifier(int row) const;
  QLineEdit* author_ = nullptr;
  QComboBox* language_ = nullptr;
  QSpinBox* point_size_ = nullptr;
  QTableWidget* parameters_ = nullptr;
};

}  // namespace dynalabel::ui
