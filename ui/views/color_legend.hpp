#pragma once
// What the colours mean, for every colour mode: class swatches of the shown scan, the ramps'
// ends with their units, the difference's four cases with the two sets' names, and a sentence
// where a mode has nothing to show (no set to compare with, no model probabilities).
#include <QWidget>

#include "ui/label_colors.hpp"

namespace dynalabel::ui {

class ProjectSession;

struct LegendEntry {
  QString text;
  QColor colour;
};

/// A legend: swatches, or a ramp between two texts, and a note.
struct Legend {
  std::vector<LegendEntry> swatches;
  std::vector<QColor> ramp;  ///< colours from left to right; empty: no ramp
  QString ramp_low, ramp_high;
  QString note;
};

/// The legend of `mode` for what the session shows now.
Legend legendFor(ColorMode mode, ProjectSession& session);

class ColorLegend : public QWidget {
  Q_OBJECT
 public:
  explicit ColorLegend(ProjectSession& session, QWidget* parent = nullptr);
  void setColorMode(ColorMode mode);
  const Legend& legend() const { return legend_; }
  QSize sizeHint() const override;

 protected:
  void paintEvent(QPaintEvent*) override;

 private:
  void refresh();

  ProjectSession& session_;
  ColorMode mode_ = ColorMode::Labels;
  Legend legend_;
};

}  // namespace dynalabel::ui
