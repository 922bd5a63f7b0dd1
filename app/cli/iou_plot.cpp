#include "app/cli/iou_plot.hpp"

#include <QFont>
#include <QGuiApplication>
#include <QImage>
#include <QPainter>
#include <QPainterPath>
#include <memory>

#include "core/common/error.hpp"

namespace dynalabel::cli {
namespace {

/// Text needs a QGuiApplication; the CLI has none and may have no display: one offscreen
/// application for the process, made on first use.
void ensureGuiApplication() {
  if (QGuiApplication::instance()) return;
  if (qEnvironmentVariableIsEmpty("QT_QPA_PLATFORM")) qputenv("QT_QPA_PLATFORM", "offscreen");
  static int argc = 1;
  static char name[] = "dynalabel-cli";
  static char* argv[] = {name, nullptr};
  static auto app = std::make_unique<QGuiApplication>(argc, argv);
}

}  // namespace

void writeIouPlot(const std::string& path, const std::string& title,
                  const std::vector<std::pair<std::size_t, double>>& iou_per_scan) {
  ensureGuiApplication();
  const int width = 900, height = 360, left = 60, right = 20, top = 40, bottom = 50;
  QImage image(width, height, QImage::Format_RGB32);
  image.fill(Qt::white);
  QPainter p(&image);
  p.setRenderHint(QPainter::Antialiasing);
  QFont font = p.font();
  font.setPixelSize(13);
  p.setFont(font);
  const QRectF plot(left, top, width - left - right, height - top - bottom);
  std::size_t first = 0, last = 1;
  if (!iou_per_scan.empty()) {
    first = iou_per_scan.front().first;
    last = std::max(first + 1, iou_per_scan.back().first);
  }
  auto x_of = [&](double scan) {
    return plot.left() +
           plot.width() * (scan - static_cast<double>(first)) / static_cast<double>(last - first);
  };
  auto y_of = [&](double iou) { return plot.bottom() - plot.height() * iou; };
  // Grid and axes: IoU 0..1 in tenths, scans at about ten ticks.
  p.setPen(QPen(QColor(225, 225, 225), 1));
  for (int k = 0; k <= 10; ++k)
    p.drawLine(QPointF(plot.left(), y_of(k / 10.0)), QPointF(plot.right(), y_of(k / 10.0)));
  p.setPen(QPen(Qt::black, 1));
  p.drawRect(plot);
  for (int k = 0; k <= 10; k += 2)
    p.drawText(QRectF(0, y_of(k / 10.0) - 8, left - 8, 16), Qt::AlignRight | Qt::AlignVCenter,
               QString::number(k / 10.0, 'f', 1));
  const std::size_t step = std::max<std::size_t>(1, (last - first) / 10);
  for (std::size_t s = first; s <= last; s += step)
    p.drawText(QRectF(x_of(static_cast<double>(s)) - 30, plot.bottom() + 4, 60, 16),
               Qt::AlignHCenter | Qt::AlignTop, QString::number(s));
  p.drawText(QRectF(plot.left(), height - 22, plot.width(), 18), Qt::AlignHCenter, "scan");
  p.save();
  p.translate(14, plot.center().y());
  p.rotate(-90);
  p.drawText(QRectF(-40, -10, 80, 20), Qt::AlignCenter, "IoU");
  p.restore();
  p.drawText(QRectF(0, 8, width, 24), Qt::AlignHCenter, QString::fromStdString(title));
  if (!iou_per_scan.empty()) {
    QPainterPath line;
    double sum = 0.0;
    for (std::size_t k = 0; k < iou_per_scan.size(); ++k) {
      const QPointF at(x_of(static_cast<double>(iou_per_scan[k].first)),
                       y_of(iou_per_scan[k].second));
      k == 0 ? line.moveTo(at) : line.lineTo(at);
      sum += iou_per_scan[k].second;
    }
    p.setPen(QPen(QColor(30, 100, 200), 2));
    p.drawPath(line);
    const double mean = sum / static_cast<double>(iou_per_scan.size());
    p.setPen(QPen(QColor(200, 60, 40), 1, Qt::DashLine));
    p.drawLine(QPointF(plot.left(), y_of(mean)), QPointF(plot.right(), y_of(mean)));
    p.drawText(QRectF(plot.left() + 6, y_of(mean) - 18, 200, 16), Qt::AlignLeft,
               QString("mean %1").arg(mean, 0, 'f', 3));
  }
  p.end();
  if (!image.save(QString::fromStdString(path), "PNG")) fail("cannot write " + path);
}

}  // namespace dynalabel::cli
