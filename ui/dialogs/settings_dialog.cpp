#include "ui/dialogs/settings_dialog.hpp"

#include <QComboBox>
#include <QDialogButtonBox>
#include <QFormLayout>
#include <QHeaderView>
#include <QLabel>
#include <QLineEdit>
#include <QMessageBox>
#include <QPushButton>
#include <QSpinBox>
#include <QTableWidget>
#include <QVBoxLayout>
#include <nlohmann/json.hpp>

#include "ui/app_settings.hpp"
#include "ui/dialogs/labeler_parameters.hpp"

namespace dynalabel::ui {

SettingsDialog::SettingsDialog(QWidget* parent) : QDialog(parent) {
  setWindowTitle(tr("Settings"));
  auto* layout = new QVBoxLayout(this);
  auto* form = new QFormLayout;
  author_ = new QLineEdit(AppSettings::author(), this);
  form->addRow(tr("Your name (recorded with edits and reviews)"), author_);
  language_ = new QComboBox(this);
  language_->addItem(tr("System language"), "");
  language_->addItem("English", "en");
  language_->addItem("Deutsch", "de");
  language_->setCurrentIndex(std::max(0, language_->findData(AppSettings::language())));
  form->addRow(tr("Language (after a restart)"), language_);
  point_size_ = new QSpinBox(this);
  point_size_->setRange(1, 10);
  point_size_->setValue(AppSettings::pointSize());
  form->addRow(tr("Point size in the 3D view"), point_size_);
  layout->addLayout(form);
  layout->addWidget(new QLabel(tr("Labeler parameters (defaults from the paper):"), this));
  parameters_ = new QTableWidget(0, 4, this);
  parameters_->setObjectName("labelerParameters");
  parameters_->setHorizontalHeaderLabels({tr("Parameter"), tr("Value"), tr("Unit"), tr("Source")});
  parameters_->horizontalHeader()->setSectionResizeMode(0, QHeaderView::Stretch);
  parameters_->verticalHeader()->hide();
  const nlohmann::json grouped = AppSettings::labelerConfig().toJson();
  for (const auto& [group, values] : grouped.items())
    for (const auto& [key, value] : values.items()) {
      const int row = parameters_->rowCount();
      parameters_->insertRow(row);
      const ParameterText text = parameterText(key);
      auto* name = new QTableWidgetItem(text.description);
      name->setData(Qt::UserRole, QString::fromStdString(key));
      name->setToolTip(tr("%1 in labeler.json").arg(QString::fromStdString(key)));
      parameters_->setItem(row, 0, name);
      parameters_->setItem(row, 1, new QTableWidgetItem(QString::fromStdString(value.dump())));
      parameters_->setItem(row, 2, new QTableWidgetItem(text.unit));
      parameters_->setItem(row, 3, new QTableWidgetItem(parameterGroupName(group)));
      for (int column : {0, 2, 3}) {
        auto* item = parameters_->item(row, column);
        item->setFlags(item->flags() & ~Qt::ItemIsEditable);
      }
    }
  parameters_->resizeColumnsToContents();
  parameters_->horizontalHeader()->setSectionResizeMode(0, QHeaderView::Stretch);
  layout->addWidget(parameters_, 1);
  auto* buttons = new QDialogButtonBox(
      QDialogButtonBox::Ok | QDialogButtonBox::Cancel | QDialogButtonBox::RestoreDefaults, this);
  connect(buttons, &QDialogButtonBox::accepted, this, &SettingsDialog::accept);
  connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
  connect(buttons->button(QDialogButtonBox::RestoreDefaults), &QPushButton::clicked, this, [this] {
    const auto defaults = occupancy::LabelerConfig{}.toFlatJson();
    for (int r = 0; r < parameters_->rowCount(); ++r)
      parameters_->item(r, 1)->setText(QString::fromStdString(defaults[identifier(r)].dump()));
  });
  layout->addWidget(buttons);
  resize(760, 680);
}

std::string SettingsDialog::identifier(int row) const {
  return parameters_->item(row, 0)->data(Qt::UserRole).toString().toStdString();
}

void SettingsDialog::accept() {
  nlohmann::json j = nlohmann::json::object();
  try {
    for (int r = 0; r < parameters_->rowCount(); ++r)
      j[identifier(r)] = nlohmann::json::parse(parameters_->item(r, 1)->text().toStdString());
    AppSettings::setLabelerConfig(occupancy::LabelerConfig::fromJson(j, "settings"));
  } catch (const std::exception& e) {
    QMessageBox::warning(this, tr("Invalid parameter"), QString::fromUtf8(e.what()));
    return;
  }
  AppSettings::setAuthor(author_->text());
  AppSettings::setLanguage(language_->currentData().toString());
  AppSettings::setPointSize(point_size_->value());
  QDialog::accept();
}

}  // namespace dynalabel::ui
