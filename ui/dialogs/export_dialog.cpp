#include "ui/dialogs/export_dialog.hpp"

#include <QCheckBox>
#include <QComboBox>
#include <QDialogButtonBox>
#include <QDoubleSpinBox>
#include <QFileDialog>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QLineEdit>
#include <QPushButton>

#include "ui/session/project_session.hpp"

namespace dynalabel::ui {

ExportDialog::ExportDialog(ProjectSession& session, QWidget* parent) : QDialog(parent) {
  setWindowTitle(tr("Export curated dataset"));
  auto* form = new QFormLayout(this);
  format_ = new QComboBox(this);
  format_->addItem(tr("SemanticKITTI layout"), "semantickitti");
  format_->addItem(tr("DOALS indices.csv"), "doals");
  format_->addItem(tr("PCD files with labels"), "pcd");
  form->addRow(tr("Format"), format_);
  set_ = new QComboBox(this);
  set_->addItem(tr("Per sequence: newest manual, else automatic"), 0);
  if (session.hasProject())
    for (const auto& s : session.project().labelSets())
      set_->addItem(tr("%1: %2 (sequence %3)")
                        .arg(s.id)
                        .arg(QString::fromStdString(s.name))
                        .arg(s.sequence_id),
                    static_cast<qlonglong>(s.id));
  form->addRow(tr("Label set"), set_);
  accepted_ = new QCheckBox(tr("Only scans whose review is accepted"), this);
  form->addRow(QString(), accepted_);
  split_ = new QComboBox(this);
  split_->addItem(tr("No split"), "none");
  split_->addItem(tr("Leave one location out"), "leave-one-location-out");
  split_->addItem(tr("One fold per sequence"), "sequence");
  form->addRow(tr("Split"), split_);
  min_range_ = new QDoubleSpinBox(this);
  min_range_->setRange(0.0, 100.0);
  min_range_->setSuffix(tr(" m"));
  max_range_ = new QDoubleSpinBox(this);
  max_range_->setRange(0.0, 500.0);
  max_range_->setValue(0.0);
  max_range_->setSpecialValueText(tr("no limit"));
  max_range_->setSuffix(tr(" m"));
  form->addRow(tr("Labels only from"), min_range_);
  form->addRow(tr("up to"), max_range_);
  auto* row = new QHBoxLayout;
  folder_ = new QLineEdit(this);
  auto* browse = new QPushButton(tr("Browse..."), this);
  connect(browse, &QPushButton::clicked, this, [this] {
    const QString dir = QFileDialog::getExistingDirectory(this, tr("Export into"));
    if (!dir.isEmpty()) folder_->setText(dir);
  });
  row->addWidget(folder_, 1);
  row->addWidget(browse);
  form->addRow(tr("Folder"), row);
  force_ = new QCheckBox(tr("Replace the folder if it is not empty"), this);
  form->addRow(QString(), force_);
  auto* buttons = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel, this);
  connect(buttons, &QDialogButtonBox::accepted, this, &QDialog::accept);
  connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
  form->addRow(buttons);
}

pipeline::ExportOptions ExportDialog::options() const {
  pipeline::ExportOptions o;
  o.out_dir = folder_->text().toStdString();
  o.format = pipeline::parseFormat(format_->currentData().toString().toStdString());
  if (set_->currentData().toLongLong() > 0) o.label_set = set_->currentData().toLongLong();
  o.only_accepted = accepted_->isChecked();
  o.split = pipeline::parseSplit(split_->currentData().toString().toStdString());
  o.min_range_m = min_range_->value();
  if (max_range_->value() > 0.0) o.max_range_m = max_range_->value();
  o.force = force_->isChecked();
  return o;
}

}  // namespace dynalabel::ui
