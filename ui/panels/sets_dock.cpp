#include "ui/panels/sets_dock.hpp"

#include <QComboBox>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QPushButton>
#include <QTreeWidget>
#include <QVBoxLayout>

#include "ui/panels/set_names.hpp"
#include "ui/session/project_session.hpp"

namespace dynalabel::ui {

SetsDock::SetsDock(ProjectSession& session, QWidget* parent)
    : QDockWidget(tr("Sequences and label sets"), parent), session_(session) {
  setObjectName("setsDock");
  auto* body = new QWidget(this);
  auto* layout = new QVBoxLayout(body);
  tree_ = new QTreeWidget(body);
  tree_->setHeaderLabels({tr("Name"), tr("Kind"), tr("Id")});
  tree_->header()->setSectionResizeMode(0, QHeaderView::Stretch);
  tree_->setToolTip(tr("Double-click a label set to show it; a sequence to open it"));
  layout->addWidget(tree_, 1);
  auto* row = new QHBoxLayout;
  row->addWidget(new QLabel(tr("Compare with:"), body));
  compare_ = new QComboBox(body);
  compare_->setObjectName("compareSet");
  compare_->setSizeAdjustPolicy(QComboBox::AdjustToContents);
  row->addWidget(compare_, 1);
  layout->addLayout(row);
  auto* buttons = new QHBoxLayout;
  auto* add = new QPushButton(tr("Add sequence..."), body);
  auto* run = new QPushButton(tr("Run labeler"), body);
  run->setObjectName("runLabeler");
  buttons->addWidget(add);
  buttons->addWidget(run);
  layout->addLayout(buttons);
  setWidget(body);

  connect(add, &QPushButton::clicked, this, &SetsDock::addSequenceRequested);
  connect(run, &QPushButton::clicked, this, &SetsDock::runLabelerRequested);
  connect(tree_, &QTreeWidget::itemDoubleClicked, this, [this](QTreeWidgetItem* item) {
    const auto sequence = item->data(0, Qt::UserRole).toLongLong();
    const auto set = item->data(0, Qt::UserRole + 1).toLongLong();
    if (set > 0) {
      if (sequence != session_.sequenceId()) session_.selectSequence(sequence);
      session_.setShownSet(set);
    } else if (sequence > 0) {
      session_.selectSequence(sequence);
    }
  });
  connect(compare_, &QComboBox::currentIndexChanged, this, [this](int index) {
    if (refreshing_ || index < 0) return;
    const auto id = compare_->itemData(index).toLongLong();
    session_.setCompareSet(id > 0 ? std::optional<std::int64_t>(id) : std::nullopt);
    emit compareChosen(id);
  });
  connect(&session_, &ProjectSession::setsChanged, this, &SetsDock::refresh);
  connect(&session_, &ProjectSession::projectChanged, this, &SetsDock::refresh);
}

void SetsDock::refresh() {
  refreshing_ = true;
  tree_->clear();
  compare_->clear();
  compare_->addItem(tr("(nothing)"), 0);
  if (session_.hasProject()) {
    for (const auto& seq : session_.project().sequences()) {
      auto* top = new QTreeWidgetItem(
          tree_,
          {QString::fromStdString(seq.location.empty() ? seq.path : seq.location + ": " + seq.path),
           tr("%1 scans").arg(seq.scans), QString::number(seq.id)});
      top->setData(0, Qt::UserRole, static_cast<qlonglong>(seq.id));
      top->setToolTip(0, QString::fromStdString(seq.path));
      for (const auto& set : session_.project().labelSets(seq.id)) {
        auto* item = new QTreeWidgetItem(
            top, {QString::fromStdString(set.name), kindName(set.kind), QString::number(set.id)});
        item->setData(0, Qt::UserRole, static_cast<qlonglong>(seq.id));
        item->setData(0, Qt::UserRole + 1, static_cast<qlonglong>(set.id));
        item->setToolTip(0, labelSetToolTip(set));
        const bool shown =
            set.id == session_.shownSet() || (session_.editSet() && set.id == *session_.editSet());
        if (shown) {
          QFont f = item->font(0);
          f.setBold(true);
          item->setFont(0, f);
          item->setText(0, tr("%1 (shown)").arg(item->text(0)));
        }
        if (seq.id == session_.sequenceId()) {
          compare_->addItem(setDisplayName(set), static_cast<qlonglong>(set.id));
          compare_->setItemData(compare_->count() - 1, labelSetToolTip(set), Qt::ToolTipRole);
          if (session_.compareSet() && *session_.compareSet() == set.id)
            compare_->setCurrentIndex(compare_->count() - 1);
        }
      }
      top->setExpanded(seq.id == session_.sequenceId());
    }
  }
  refreshing_ = false;
}

}  // namespace dynalabel::ui
