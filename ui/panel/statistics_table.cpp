#include "panel/statistics_table.hpp"

#include "ommgps/core/input_error.hpp"

#include <qgsfeatureiterator.h>
#include <qgsvectorlayer.h>

#include <QCoreApplication>
#include <QHeaderView>
#include <QTableWidget>
#include <algorithm>
#include <iterator>

namespace ommgps::plugin {

namespace {

// The statistics, in the rows of the paper's Table 2, and their fields.
struct Statistic {
  const char* field;
  const char* label;
};
const Statistic kStatistics[] = {
    {"n", QT_TRANSLATE_NOOP("ommgps", "Beacons (n)")},
    {"mean", QT_TRANSLATE_NOOP("ommgps", "Mean (m)")},
    {"sd", QT_TRANSLATE_NOOP("ommgps", "Standard deviation (m)")},
    {"range", QT_TRANSLATE_NOOP("ommgps", "Range (m)")},
    {"min", QT_TRANSLATE_NOOP("ommgps", "Minimum (m)")},
    {"max", QT_TRANSLATE_NOOP("ommgps", "Maximum (m)")},
};
// The sets, in the columns (Table 3's order: OMMGPS, 95 % cut-off, GPS only).
const Statistic kSets[] = {
    {"ommgps", QT_TRANSLATE_NOOP("ommgps", "OMMGPS")},
    {"ommgps_95", QT_TRANSLATE_NOOP("ommgps", "95 % cut-off")},
    {"gps_only", QT_TRANSLATE_NOOP("ommgps", "GPS only")},
};

QString tr(const char* text) {
  return QCoreApplication::translate("ommgps", text);
}

void setUp(QTableWidget& table, const QStringList& rows, const QStringList& columns) {
  table.clear();
  table.setRowCount(rows.size());
  table.setColumnCount(columns.size());
  table.setVerticalHeaderLabels(rows);
  table.setHorizontalHeaderLabels(columns);
  table.setEditTriggers(QAbstractItemView::NoEditTriggers);
  table.horizontalHeader()->setSectionResizeMode(QHeaderView::Stretch);
  table.verticalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
  table.setSizeAdjustPolicy(QAbstractScrollArea::AdjustToContents);
  table.setVerticalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
  for (int r = 0; r < rows.size(); ++r) {
    for (int c = 0; c < columns.size(); ++c) {
      auto* item = new QTableWidgetItem(QStringLiteral("–"));
      item->setTextAlignment(Qt::AlignRight | Qt::AlignVCenter);
      table.setItem(r, c, item);
    }
  }
  // Tall enough for every row: a layout must not squeeze the table into a scroll bar.
  table.resizeRowsToContents();
  table.setMinimumHeight(table.horizontalHeader()->sizeHint().height() +
                         table.verticalHeader()->length() + 2 * table.frameWidth());
}

// A count as an integer, a distance to the paper's 0.1 m, NULL as a dash.
QString cellText(const QVariant& value, bool count) {
  bool ok = false;
  const double v = value.toDouble(&ok);
  if (value.isNull() || !ok) return QStringLiteral("–");
  return count ? QString::number(qRound64(v)) : QString::number(v, 'f', 1);
}

}  // namespace

EpochCounts epochCounts(const QVariantMap& r) {
  return {r.value(QStringLiteral("GPS_EPOCHS")).toLongLong(),
          r.value(QStringLiteral("ODOMETER_EPOCHS")).toLongLong(),
          r.value(QStringLiteral("NONE_EPOCHS")).toLongLong(),
          r.value(QStringLiteral("TOTAL_EPOCHS")).toLongLong()};
}

void clearAccuracyTable(QTableWidget& table) {
  QStringList rows, columns;
  for (const Statistic& s : kStatistics) rows << tr(s.label);
  for (const Statistic& s : kSets) columns << tr(s.label);
  setUp(table, rows, columns);
}

void fillAccuracyTable(QTableWidget& table, const QgsVectorLayer& statistics) {
  QVector<int> fields;
  for (const char* name : {"set", "n", "mean", "sd", "range", "min", "max"}) {
    fields << statistics.fields().lookupField(name);
    if (fields.back() < 0) {
      throw InputError("layer '" + statistics.name().toStdString() + "'",
                       std::string("has no field '") + name + "' (expected the STATISTICS " +
                           "table of Evaluate beacons)");
    }
  }
  clearAccuracyTable(table);
  QgsFeature row;
  QgsFeatureIterator it = statistics.getFeatures();
  while (it.nextFeature(row)) {
    const QString set = row.attribute(fields[0]).toString();
    const auto column = std::find_if(std::begin(kSets), std::end(kSets),
                                     [&](const Statistic& s) { return set == s.field; });
    if (column == std::end(kSets)) continue;  // a set the panel does not show
    for (int r = 0; r < static_cast<int>(std::size(kStatistics)); ++r) {
      table.item(r, static_cast<int>(column - std::begin(kSets)))
          ->setText(cellText(row.attribute(fields[r + 1]), r == 0));
    }
  }
}

void fillEpochTable(QTableWidget& table, const EpochCounts& counts) {
  setUp(table, {tr("GPS (map-matched)"), tr("Odometer"), tr("No position"), tr("Total")},
        {tr("Epochs"), tr("Share (%)")});
  const long long values[] = {counts.gps, counts.odometer, counts.none, counts.total};
  for (int r = 0; r < 4; ++r) {
    table.item(r, 0)->setText(QString::number(values[r]));
    if (counts.total > 0) {
      table.item(r, 1)->setText(QString::number(100.0 * values[r] / counts.total, 'f', 1));
    }
  }
}

}  // namespace ommgps::plugin
