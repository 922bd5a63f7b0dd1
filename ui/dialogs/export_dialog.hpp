#pragma once
// Options of a curated dataset export (format, label set, accepted scans only, split, range).
#include <QDialog>

#include "core/pipeline/dataset_export.hpp"

class QComboBox;
class QCheckBox;
class QDoubleSpinBox;
class QLineEdit;

namespace dynalabel::ui {

class ProjectSession;

class ExportDialog : public QDialog {
  Q_OBJECT
 public:
  ExportDialog(ProjectSession& session, QWidget* parent = nullptr);
  pipeline::ExportOptions options() const;

 private:
  QComboBox* format_ = nullptr;
  QComboBox* set_ = nullptr;
  QComboBox* split_ = nullptr;
  QCheckBox* accepted_ = nullptr;
  QCheckBox* force_ = nullptr;
  QDoubleSpinBox* min_range_ = nullptr;
  QDoubleSpinBox* max_range_ = nullptr;
  QLineEdit* folder_ = nullptr;
};

}  // namespace dynalabel::ui
