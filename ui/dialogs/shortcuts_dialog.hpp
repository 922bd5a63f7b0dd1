#pragma once
// Help: every action with its keyboard shortcut.
#include <QDialog>
#include <QList>

class QAction;

namespace dynalabel::ui {

class ShortcutsDialog : public QDialog {
  Q_OBJECT
 public:
  ShortcutsDialog(const QList<QAction*>& actions, QWidget* parent = nullptr);
};

}  // namespace dynalabel::ui
