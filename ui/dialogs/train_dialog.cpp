#include "ui/dialogs/train_dialog.hpp"

#include <QCheckBox>
#include <QComboBox>
#include <QDateTime>
#include <QDialogButtonBox>
#include <QDir>
#include <QFileDialog>
#include <QFileInfo>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QLineEdit>
#include <QListWidget>
#include <QPushButton>
#include <QSpinBox>

#include "core/learning/starter_model.hpp"
#include "core/store/project.hpp"
#include "ui/session/project_session.hpp"

namespace dynalabel::ui {
namespace {

std::vector<std::int64_t> checkedIds(const QListWidget* list) {
  std::vector<std::int64_t> ids;
  for (int i = 0; i < list->count(); ++i)
    if (list->item(i)->checkState() == Qt::Checked)
      ids.push_back(list->item(i)->data(Qt::UserRole).toLongLong());
  return ids;
}

}  // namespace

QString defaultModelPath(const QString& project_path, const QString& variant) {
  const QFileInfo project(project_path);
  const QString stamp = QDateTime::currentDateTime().toString("yyyyMMdd-HHmmss");
  return QDir(project.absolutePath())
      .filePath(QString("models/%1-mininet-%2-%3.pt").arg(project.baseName(), variant, stamp));
}

TrainDialog::TrainDialog(ProjectSession& session, QWidget* parent) : QDialog(parent) {
  setWindowTitle(tr("Train 3D-MiniNet"));
  auto* form = new QFormLayout(this);
  train_ = new QListWidget(this);
  validation_ = new QListWidget(this);
  if (session.hasProject()) {
    for (const auto& sequence : session.project().sequences()) {
      const QString location = QString::fromStdString(sequence.location);
      for (const auto& set : session.project().labelSets(sequence.id)) {
        const QString text = tr("%1 #%2 (%3, sequence %4 at %5)")
                                 .arg(QString::fromStdString(set.name))
                                 .arg(set.id)
                                 .arg(QString::fromStdString(store::toString(set.kind)))
                                 .arg(sequence.id)
                                 .arg(location.isEmpty() ? tr("no location") : location);
        for (QListWidget* list : {train_, validation_}) {
          auto* item = new QListWidgetItem(text, list);
          item->setData(Qt::UserRole, static_cast<qlonglong>(set.id));
          const bool wanted = list == train_ ? set.kind == store::LabelSetKind::Auto
                                             : set.kind == store::LabelSetKind::GroundTruth;
          item->setCheckState(wanted ? Qt::Checked : Qt::Unchecked);
        }
      }
    }
  }
  form->addRow(tr("Train on"), train_);
  form->addRow(tr("Validate on (held out)"), validation_);
  variant_ = new QComboBox(this);
  variant_->addItem(tr("small (1.1 M parameters)"), "small");
  variant_->addItem(tr("tiny (0.45 M parameters)"), "tiny");
  variant_->addItem(tr("full (3.9 M parameters)"), "full");
  form->addRow(tr("Variant"), variant_);
  epochs_ = new QSpinBox(this);
  epochs_->setRange(1, 500);
  epochs_->setValue(learning::TrainConfig{}.epochs);
  form->addRow(tr("Epochs"), epochs_);
  compare_scans_ = new QCheckBox(tr("Compare each scan with earlier ones"), this);
  compare_scans_->setObjectName("compareScans");
  compare_scans_->setToolTip(
      tr("Adds the range residuals against earlier scans (aligned by the poses) to the network's "
         "input: it then tells parked from driving cars and standing from walking people, "
         "which one scan cannot. The sequences need poses."));
  form->addRow(tr("Input"), compare_scans_);
  intensity_ = new QComboBox(this);
  intensity_->setObjectName("intensity");
  intensity_->addItem(tr("automatic (the starting model's, else ranks within each scan)"),
                      QString());
  intensity_->addItem(tr("ranks within each scan (any sensor's units)"),
                      QString::fromStdString(toString(learning::IntensityEncoding::ScanRank)));
  intensity_->addItem(tr("none (for training on simulated scans)"),
                      QString::fromStdString(toString(learning::IntensityEncoding::None)));
  intensity_->setToolTip(
      tr("A simulator's reflectances are made up: a network that learnt them calls real ground "
         "moving. Train on simulated scans without intensity. Fine-tuning must feed intensity "
         "as the starting model was fed it."));
  form->addRow(tr("Intensity"), intensity_);
  reproject_height_ = new QCheckBox(tr("Re-project crops for the sensor height jitter"), this);
  reproject_height_->setObjectName("heightReprojection");
  reproject_height_->setToolTip(
      tr("The height augmentation then shows each crop as a sensor higher or lower would see "
         "it: points move to the ring of their new elevation and a pixel sees its nearest "
         "return, not only every point lower or higher. The starter models were trained so: it "
         "raised their IoU on real KITTI scans."));
  form->addRow(tr("Augmentation"), reproject_height_);
  keep_best_epoch_ = new QCheckBox(tr("Keep the epoch that validated best"), this);
  keep_best_epoch_->setObjectName("keepBestEpoch");
  keep_best_epoch_->setToolTip(
      tr("The model file then holds the weights of the epoch with the highest validation IoU "
         "instead of the last epoch's: the validation IoU of a training on automatic labels "
         "moves from epoch to epoch. Needs label sets to validate on."));
  form->addRow(tr("Weights written"), keep_best_epoch_);
  auto* start_row = new QHBoxLayout;
  init_from_ = new QLineEdit(this);
  init_from_->setObjectName("initFrom");
  init_from_->setPlaceholderText(tr("random weights"));
  auto* pick = new QPushButton(tr("Browse..."), this);
  connect(pick, &QPushButton::clicked, this, [this] {
    const QString file = QFileDialog::getOpenFileName(this, tr("Start from model"), QString(),
                                                      tr("3D-MiniNet models (*.pt)"));
    if (!file.isEmpty()) init_from_->setText(file);
  });
  auto* starter = new QPushButton(tr("Starter model"), this);
  starter->setObjectName("useStarter");
  starter->setToolTip(
      tr("The model that ships with dynalabel (tiny: the variant is set to match): the one "
         "that compares scans when each scan is compared with earlier ones, else the one that "
         "sees each scan alone."));
  connect(starter, &QPushButton::clicked, this, [this] {
    init_from_->setText(QString::fromUtf8(learning::kStarterModelName));
    variant_->setCurrentIndex(variant_->findData("tiny"));
  });
  start_row->addWidget(init_from_, 1);
  start_row->addWidget(pick);
  start_row->addWidget(starter);
  form->addRow(tr("Start from"), start_row);
  auto* row = new QHBoxLayout;
  model_ = new QLineEdit(defaultModelPath(session.projectPath(), "small"), this);
  connect(variant_, &QComboBox::currentIndexChanged, this, [this, &session] {
    model_->setText(defaultModelPath(session.projectPath(), variant_->currentData().toString()));
  });
  auto* browse = new QPushButton(tr("Browse..."), this);
  connect(browse, &QPushButton::clicked, this, [this] {
    const QString file = QFileDialog::getSaveFileName(this, tr("Model file"), model_->text(),
                                                      tr("3D-MiniNet models (*.pt)"));
    if (!file.isEmpty()) model_->setText(file);
  });
  row->addWidget(model_, 1);
  row->addWidget(browse);
  form->addRow(tr("Model file"), row);
  auto* buttons = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel, this);
  buttons->button(QDialogButtonBox::Ok)->setText(tr("Train"));
  connect(buttons, &QDialogButtonBox::accepted, this, &QDialog::accept);
  connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
  form->addRow(buttons);
}

std::vector<std::int64_t> TrainDialog::trainSets() const {
  return checkedIds(train_);
}
std::vector<std::int64_t> TrainDialog::validationSets() const {
  return checkedIds(validation_);
}

learning::TrainConfig TrainDialog::config() const {
  learning::TrainConfig c;
  c.variant = learning::parseVariant(variant_->currentData().toString().toStdString());
  c.epochs = epochs_->value();
  c.init_from = init_from_->text().trimmed().toStdString();
  if (compare_scans_->isChecked()) c.residual_offsets = learning::kComparedScanOffsets;
  const QString intensity = intensity_->currentData().toString();
  if (!intensity.isEmpty()) c.intensity = learning::parseIntensityEncoding(intensity.toStdString());
  c.height_jitter_reprojects = reproject_height_->isChecked();
  c.keep_best_epoch = keep_best_epoch_->isChecked();
  return c;
}

QString TrainDialog::modelPath() const {
  return model_->text();
}

}  // namespace dynalabel::ui
