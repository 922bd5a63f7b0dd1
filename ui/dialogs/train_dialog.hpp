#pragma once
// Choosing what 3D-MiniNet trains on: label sets for training (by default the automatic ones)
// and held-out sets for validation (by default ground truth of other locations), the variant,
// the epochs, whether each scan is compared with earlier ones, how intensity is fed, whether
// the height augmentation re-projects the crops, whether the epoch that validated best is kept, an
// optional trained model to start from (fine-tuning) and where the model goes.
#include <vector>

#include <QDialog>

#include "core/learning/trainer.hpp"

class QCheckBox;
class QComboBox;
class QLineEdit;
class QListWidget;
class QSpinBox;

namespace dynalabel::ui {

class ProjectSession;

class TrainDialog : public QDialog {
  Q_OBJECT
 public:
  TrainDialog(ProjectSession& session, QWidget* parent = nullptr);
  std::vector<std::int64_t> trainSets() const;
  std::vector<std::int64_t> validationSets() const;
  learning::TrainConfig config() const;
  QString modelPath() const;

 private:
  QListWidget* train_ = nullptr;
  QListWidget* validation_ = nullptr;
  QComboBox* variant_ = nullptr;
  QSpinBox* epochs_ = nullptr;
  QCheckBox* compare_scans_ = nullptr;
  QComboBox* intensity_ = nullptr;
  QCheckBox* reproject_height_ = nullptr;
  QCheckBox* keep_best_epoch_ = nullptr;
  QLineEdit* model_ = nullptr;
  QLineEdit* init_from_ = nullptr;
};

/// Where a new model goes by default: a models/ folder beside the project.
QString defaultModelPath(const QString& project_path, const QString& variant);

}  // namespace dynalabel::ui
