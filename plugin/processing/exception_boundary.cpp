#include "processing/exception_boundary.hpp"

#include <qgsmessagelog.h>

#include <QObject>
#include <new>

#include "ommgps/core/input_error.hpp"

namespace ommgps::plugin {

QgsProcessingException currentAsProcessingException() {
  try {
    throw;
  } catch (const QgsProcessingException& e) {
    return e;
  } catch (const QgsException& e) {  // e.g. a failed coordinate transform
    return QgsProcessingException(e.what());
  } catch (const InputError& e) {  // already names the input, line and what was expected
    return QgsProcessingException(QString::fromStdString(e.what()));
  } catch (const std::bad_alloc&) {
    return QgsProcessingException(QObject::tr("out of memory"));
  } catch (const std::exception& e) {
    return QgsProcessingException(QObject::tr("error: %1").arg(QString::fromStdString(e.what())));
  } catch (...) {
    return QgsProcessingException(QObject::tr("unknown error"));
  }
}

void logFailure(const QString& what, const QString& reason) {
  QgsMessageLog::logMessage(QObject::tr("%1 failed: %2").arg(what, reason),
                            QStringLiteral("OMMGPS"), Qgis::MessageLevel::Critical);
}

}  // namespace ommgps::plugin
