#include "ui/recall_by_distance.hpp"

#include <QCoreApplication>
#include <QStringList>

namespace dynalabel::ui {

QString recallByDistance(const std::vector<evaluation::RangeBandConfusion>& bands) {
  QStringList out;
  for (const auto& [band, counts] : bands)
    out << QCoreApplication::translate("RecallByDistance", "%1-%2 m %3")
               .arg(band.from_m, 0, 'g', 4)
               .arg(band.to_m, 0, 'g', 4)
               .arg(counts.recall(), 0, 'f', 2);
  return out.join(QStringLiteral(", "));
}

}  // namespace dynalabel::ui
