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
  parameters_ = new QTableWidget(0, 2, this);
  parameters_->setHorizontalHeaderLabels({tr("Parameter"), tr("Value")});
  parameters_->horizontalHeader()->setSectionResizeMode(QHeaderView::Stretch);
  const nlohmann::json current = AppSettings::labelerConfig().toFlatJson();
  for (const auto& [key, value] : current.items()) {
    const int row = parameters_->rowCount();
    parameters_->insertRow(row);
    auto* name = new QTableWidgetItem(QString::fromStdString(key));
    name->setFlags(name->flags() & ~Qt::ItemIsEditable);
    parameters_->setItem(row, 0, name);
    parameters_->setItem(row, 1, new QTableWidgetItem(QString::fromStdString(value.dump())));
  }
  layout->addWidget(parameters_, 1);
  auto* buttons = new QDialogButtonBox(
      QDialogButtonBox::Ok | QDialogButtonBox::Cancel | QDialogButtonBox::RestoreDefaults, this);
  connect(buttons, &QDialogButtonBox::accepted, this, &SettingsDialog::accept);
  connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
  connect(buttons->button(QDialogButtonBox::RestoreDefaults), &QPushButton::clicked, this, [this] {
    const auto defaults = occupancy::LabelerConfig{}.toFlatJson();
    for (int r = 0; r < parameters_->rowCount(); ++r)
      parameters_->item(r, 1)->setText(
          QString::fromStdString(defaults[parameters_->item(r, 0)->text().toStdString()].dump()));
  });
  layout->addWidget(buttons);
  resize(560, 640);
}

void SettingsDialog::accept() {
  nlohmann::json j = nlohmann::json::object();
  try {
    for (int r = 0; r < parameters_->rowCount(); ++r)
      j[parameters_->item(r, 0)->text().toStdString()] =
          nlohmann::json::parse(parameters_->item(r, 1)->text().toStdString());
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
