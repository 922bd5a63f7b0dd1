#pragma once
// IoU review: metrics of one label set against another per scan (table sortable worst first,
// plot over the sequence) or by the labeller's own doubt (with the reason), a click jumps to
// the scan, and review actions for the shown scan.
#include <map>
#include <utility>
#include <vector>

#include "core/pipeline/labeller_doubt.hpp"

#include <QDockWidget>

class QComboBox;
class QTableWidget;
class QLineEdit;
class QLabel;
class QChart;
class QChartView;

namespace dynalabel::ui {

class ProjectSession;

class ReviewDock : public QDockWidget {
  Q_OBJECT
 public:
  explicit ReviewDock(ProjectSession& session, QWidget* parent = nullptr);
  /// Shows the stored metrics of the chosen pair (after an evaluation job finished); with
  /// `keep_order` the rows keep the user's sorting (an edit recounted a scan).
  void showMetrics(bool keep_order = false);
  std::int64_t predSet() const;
  std::int64_t truthSet() const;
  int rows() const;

 signals:
  void evaluateRequested(std::int64_t pred, std::int64_t truth);
  void scoresChanged(const std::vector<double>& iou);
  void reviewChanged();

 private:
  void refreshSets();
  void review(int status);
  void replaceChart(QChart* chart);
  /// The labeller's doubt per scan for the automatic set `set` descends from (cached).
  std::map<std::size_t, pipeline::ScanDoubt> doubtOf(std::int64_t set);
  static QString doubtReason(const pipeline::ScanDoubt& d);

  ProjectSession& session_;
  QComboBox* pred_ = nullptr;
  QComboBox* truth_ = nullptr;
  QTableWidget* table_ = nullptr;
  QChartView* chart_ = nullptr;
  QLabel* summary_ = nullptr;
  QLineEdit* comment_ = nullptr;
  QLabel* status_ = nullptr;
  bool user_chose_ = false;
  /// Unsure share per scan of model sets (their probabilities never change once stored), so
  /// review actions do not reload every scan's probabilities.
  std::map<std::int64_t, std::vector<double>> unsure_by_set_;
  /// By (automatic set, model set or 0): flags and tracks never change once stored.
  std::map<std::pair<std::int64_t, std::int64_t>, std::map<std::size_t, pipeline::ScanDoubt>>
      doubt_by_source_;
};

}  // namespace dynalabel::ui
