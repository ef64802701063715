#include "processing/beacon_html_report.hpp"

#include <QObject>

#include "processing/beacon_statistics_table.hpp"

namespace ommgps::plugin {

QString htmlReport(const std::vector<QgsAttributes>& rows, const evaluation::BeaconReport& r) {
  QString html = QStringLiteral(
      "<html><head><meta charset=\"utf-8\"><title>OMMGPS accuracy at the beacons</title></head>"
      "<body><h1>Accuracy at the beacons</h1><table border=\"1\"><tr>");
  for (const char* c : statisticsColumns()) html += QStringLiteral("<th>%1</th>").arg(c);
  html += QStringLiteral("</tr>");
  for (const QgsAttributes& row : rows) {
    html += QStringLiteral("<tr>");
    for (const QVariant& v : row) {
      html += QStringLiteral("<td>%1</td>")
                  .arg(v.type() == QVariant::Double ? QString::number(v.toDouble(), 'f', 2)
                                                    : v.toString());
    }
    html += QStringLiteral("</tr>");
  }
  return html + QObject::tr(
                    "</table><p>Errors in metres (2D). %1 beacons; no estimate at %2, no "
                    "GPS at %3; cut-off: %4.</p></body></html>")
                    .arg(r.beacons.size())
                    .arg(r.no_estimate)
                    .arg(r.no_gps)
                    .arg(QString::fromStdString(r.ommgps_cutoff.rule_text));
}

}  // namespace ommgps::plugin
