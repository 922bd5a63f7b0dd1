#include "ui/views/color_legend.hpp"

#include <QPainter>
#include <set>

#include "core/store/project.hpp"
#include "ui/panels/set_names.hpp"
#include "ui/session/project_session.hpp"

namespace dynalabel::ui {
namespace {

std::vector<QColor> rampColours(Rgb (*colour)(float)) {
  std::vector<QColor> out;
  for (int k = 0; k <= 16; ++k) out.push_back(toQColor(colour(static_cast<float>(k) / 16.0f)));
  return out;
}

Rgb grayRamp(float t) {
  const auto g = static_cast<std::uint8_t>(255.0f * (0.15f + 0.85f * t));
  return {g, g, g};
}

QString setName(ProjectSession& session, std::int64_t id) {
  return setDisplayName(session.project().labelSet(id));
}

}  // namespace

Legend legendFor(ColorMode mode, ProjectSession& session) {
  Legend l;
  switch (mode) {
    case ColorMode::Labels: {
      std::set<std::uint16_t> classes;
      for (const Label x : session.labels()) classes.insert(label::classOf(x));
      for (const std::uint16_t c : classes)
        l.swatches.push_back({className(c), c == label::kStatic
                                                ? QColor(150, 150, 160)
                                                : toQColor(labelColor(label::make(c)))});
      if (classes.count(label::kUnlabeled))
        l.note = ColorLegend::tr("unlabeled: outside the labeller's range, shown by intensity");
      if (session.labels().empty())
        l.note = ColorLegend::tr("no labels in the shown set for this scan");
      break;
    }
    case ColorMode::Intensity:
      l.ramp = rampColours(grayRamp);
      l.ramp_low = ColorLegend::tr("low intensity");
      l.ramp_high = ColorLegend::tr("high (99th percentile of the scan)");
      break;
    case ColorMode::Range:
      l.ramp = rampColours(rampColor);
      l.ramp_low = ColorLegend::tr("0 m");
      l.ramp_high = ColorLegend::tr("%1 m and more").arg(static_cast<double>(kRangeColourEnd));
      break;
    case ColorMode::Height:
      l.ramp = rampColours(rampColor);
      l.ramp_low = ColorLegend::tr("2 m below the sensor");
      l.ramp_high = ColorLegend::tr("3 m above the sensor");
      break;
    case ColorMode::Difference: {
      if (!session.hasProject() || !session.compareSet()) {
        l.note = ColorLegend::tr(
            "choose a set under 'Compare with' (label sets dock) to see where two sets differ");
        break;
      }
      const std::int64_t shown = session.editSet() ? *session.editSet() : session.shownSet();
      const QString a = shown ? setName(session, shown) : QString();
      const QString b = setName(session, *session.compareSet());
      l.swatches = {{ColorLegend::tr("moving in both"), QColor(200, 60, 200)},
                    {ColorLegend::tr("moving only in %1").arg(a), QColor(230, 40, 40)},
                    {ColorLegend::tr("moving only in %1").arg(b), QColor(40, 120, 240)},
                    {ColorLegend::tr("static in both"), QColor(70, 70, 70)}};
      break;
    }
    case ColorMode::Probability:
      if (session.probabilities().empty()) {
        l.note = ColorLegend::tr(
            "the shown set has no model probabilities: run 3D-MiniNet (Jobs menu) or show a "
            "3D-MiniNet set");
        break;
      }
      l.ramp = rampColours(probabilityColor);
      l.ramp_low = ColorLegend::tr("static (0)");
      l.ramp_high = ColorLegend::tr("moving (1); yellow: unsure");
      break;
  }
  return l;
}

ColorLegend::ColorLegend(ProjectSession& session, QWidget* parent)
    : QWidget(parent), session_(session) {
  setObjectName("colorLegend");
  setSizePolicy(QSizePolicy::Expanding, QSizePolicy::Fixed);
  for (auto signal : {&ProjectSession::labelsChanged, &ProjectSession::setsChanged,
                      &ProjectSession::projectChanged})
    connect(&session_, signal, this, [this] { refresh(); });
  refresh();
}

void ColorLegend::setColorMode(ColorMode mode) {
  mode_ = mode;
  refresh();
}

void ColorLegend::refresh() {
  legend_ = legendFor(mode_, session_);
  QStringList text;  // also the tooltip: the whole legend when it does not fit
  for (const auto& s : legend_.swatches) text << s.text;
  if (!legend_.ramp.empty()) text << legend_.ramp_low + " … " + legend_.ramp_high;
  if (!legend_.note.isEmpty()) text << legend_.note;
  setToolTip(text.join('\n'));
  update();
}

QSize ColorLegend::sizeHint() const {
  return {400, fontMetrics().height() + 8};
}

void ColorLegend::paintEvent(QPaintEvent*) {
  QPainter p(this);
  p.fillRect(rect(), palette().window());
  const int h = fontMetrics().height();
  const int y = (height() - h) / 2;
  int x = 6;
  auto text = [&](const QString& t) {
    p.setPen(palette().windowText().color());
    const int w = fontMetrics().horizontalAdvance(t);
    p.drawText(QRect(x, y, w + 2, h), Qt::AlignVCenter, t);
    x += w + 12;
  };
  for (const auto& s : legend_.swatches) {
    p.fillRect(QRect(x, y + 2, h - 4, h - 4), s.colour);
    x += h;
    text(s.text);
  }
  if (!legend_.ramp.empty()) {
    text(legend_.ramp_low);
    const int w = 160;
    QLinearGradient g(x, 0, x + w, 0);
    for (std::size_t k = 0; k < legend_.ramp.size(); ++k)
      g.setColorAt(static_cast<double>(k) / static_cast<double>(legend_.ramp.size() - 1),
                   legend_.ramp[k]);
    p.fillRect(QRect(x, y + 2, w, h - 4), g);
    x += w + 6;
    text(legend_.ramp_high);
  }
  if (!legend_.note.isEmpty()) text(legend_.note);
}

}  // namespace dynalabel::ui
