#pragma once
// The sequence timeline: a scan slider with play/pause at 10 Hz and step buttons, above a strip
// that colours each scan by its IoU (worst scans stand out) and marks its review status.
#include <map>
#include <vector>

#include <QTimer>
#include <QWidget>

#include "core/store/project.hpp"

class QSlider;
class QToolButton;
class QLabel;

namespace dynalabel::ui {

class ProjectSession;

class ScoreStrip : public QWidget {
  Q_OBJECT
 public:
  explicit ScoreStrip(QWidget* parent = nullptr);
  void setCount(std::size_t n);
  void setScores(std::vector<double> iou);  ///< per scan, NaN when unknown
  void setReviews(std::map<std::size_t, store::ReviewStatus> reviews);
  void setCurrent(std::size_t scan);
 signals:
  void scanClicked(std::size_t scan);

 protected:
  void paintEvent(QPaintEvent*) override;
  void mousePressEvent(QMouseEvent*) override;

 private:
  std::size_t count_ = 0, current_ = 0;
  std::vector<double> scores_;
  std::map<std::size_t, store::ReviewStatus> reviews_;
};

class TimelineWidget : public QWidget {
  Q_OBJECT
 public:
  explicit TimelineWidget(ProjectSession& session, QWidget* parent = nullptr);
  void setScores(std::vector<double> iou) { strip_->setScores(std::move(iou)); }
  void refreshReviews();
  bool playing() const { return timer_.isActive(); }

 public slots:
  void togglePlay();
  void step(int delta);

 private:
  void syncFromSession();

  ProjectSession& session_;
  QSlider* slider_ = nullptr;
  QToolButton* play_ = nullptr;
  QLabel* label_ = nullptr;
  ScoreStrip* strip_ = nullptr;
  QTimer timer_;
};

}  // namespace dynalabel::ui
