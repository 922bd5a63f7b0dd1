#pragma once
// Background jobs with their progress, estimated time left and a cancel button.
#include <map>

#include <QDockWidget>
#include <QElapsedTimer>

class QVBoxLayout;
class QProgressBar;
class QLabel;
class QPushButton;

namespace dynalabel::ui {

class JobRunner;

class JobsDock : public QDockWidget {
  Q_OBJECT
 public:
  JobsDock(JobRunner& runner, QWidget* parent = nullptr);

 private:
  struct Row {
    QWidget* widget = nullptr;
    QProgressBar* bar = nullptr;
    QLabel* text = nullptr;
    QPushButton* cancel = nullptr;
    QElapsedTimer clock;
    QString stage;
  };
  JobRunner& runner_;
  QVBoxLayout* list_ = nullptr;
  std::map<int, Row> rows_;
};

}  // namespace dynalabel::ui
