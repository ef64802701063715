#include "qgis_environment.hpp"

#include <gtest/gtest.h>
#include <qgsapplication.h>
#include <unistd.h>

#include <cstdlib>
#include <memory>
#include <string>

#include "../../test_support.hpp"

namespace ommgps::test {
namespace {

std::filesystem::path& profileDir() {
  static std::filesystem::path dir;
  return dir;
}

class QgisEnvironment : public ::testing::Environment {
 public:
  void SetUp() override {
    setenv("QT_QPA_PLATFORM", "offscreen", 1);
    // ctest runs each test in its own process, maybe in parallel: one profile per process.
    profileDir() = scratchDir("qgis-profile-" + std::to_string(getpid()));
    QgsApplication::setPrefixPath(QStringLiteral("/usr"), true);
    app_ = std::make_unique<QgsApplication>(argc_, argv_, false,
                                            QString::fromStdString(profileDir().string()));
    QgsApplication::initQgis();
  }

  void TearDown() override {
    QgsApplication::exitQgis();
    app_.reset();
    std::filesystem::remove_all(profileDir());
  }

 private:
  char name_[20] = "ommgps-plugin-test";
  char* argv_[2] = {name_, nullptr};
  int argc_ = 1;  // QApplication keeps a reference: it must outlive app_
  std::unique_ptr<QgsApplication> app_;
};

[[maybe_unused]] ::testing::Environment* const kEnvironment =
    ::testing::AddGlobalTestEnvironment(new QgisEnvironment);

}  // namespace

std::filesystem::path qgisProfileDir() {
  return profileDir();
}

}  // namespace ommgps::test
