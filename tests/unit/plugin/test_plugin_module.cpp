// The C++ plugin as QGIS sees it: libommgpsplugin.so loaded with QLibrary, its 3.22 entry
// points resolved by name, and the Processing provider they add and remove.

#include <gtest/gtest.h>
#include <qgisplugin.h>
#include <qgsapplication.h>
#include <qgsprocessingregistry.h>

#include <QFile>
#include <QLibrary>
#include <QSettings>
#include <QSvgRenderer>
#include <fstream>
#include <map>
#include <string>

#include "../../test_support.hpp"

namespace {

QgsProcessingRegistry& registry() {
  return *QgsApplication::processingRegistry();
}

class PluginModule : public ::testing::Test {
 protected:
  void SetUp() override {
    library_.setFileName(QStringLiteral(OMMGPS_PLUGIN_MODULE));
    ASSERT_TRUE(library_.load()) << library_.errorString().toStdString();
  }

  template <class Fn>
  Fn* entry(const char* symbol) {
    auto* fn = reinterpret_cast<Fn*>(library_.resolve(symbol));
    EXPECT_NE(fn, nullptr) << "libommgpsplugin.so does not export " << symbol;
    return fn;
  }

  std::string text(const char* symbol) {
    name_t* fn = entry<name_t>(symbol);  // all the metadata functions share this signature
    return fn ? fn()->toStdString() : std::string();
  }

  QLibrary library_;
};

// The [general] keys of the Python shim's metadata.txt, as the build configured it.
std::map<std::string, std::string> shimMetadata() {
  std::ifstream in(ommgps::test::binaryDir() / "python/ommgps/metadata.txt");
  std::map<std::string, std::string> keys;
  for (std::string line; std::getline(in, line);) {
    const auto eq = line.find('=');
    if (line.empty() || line[0] == '#' || eq == std::string::npos) continue;
    keys[line.substr(0, eq)] = line.substr(eq + 1);
  }
  return keys;
}

TEST_F(PluginModule, ExportsTheSameMetadataAsThePythonShim) {
  auto shim = shimMetadata();
  ASSERT_FALSE(shim.empty()) << "python/ommgps/metadata.txt missing from the build tree";
  EXPECT_EQ(shim["hasProcessingProvider"], "yes");  // else qgis_process ignores the shim
  EXPECT_EQ(text("name"), shim["name"]);
  EXPECT_EQ(text("description"), shim["description"]);
  EXPECT_EQ(text("category"), shim["category"]);
  EXPECT_EQ(text("version"), OMMGPS_PROJECT_VERSION);
  EXPECT_EQ(shim["version"], OMMGPS_PROJECT_VERSION);
  auto* type = entry<type_t>("type");
  ASSERT_NE(type, nullptr);
  EXPECT_EQ(type(), QgisPlugin::UI);
}

TEST_F(PluginModule, IconIsAnSvgCompiledIntoTheModule) {
  const QString icon = QString::fromStdString(text("icon"));
  ASSERT_TRUE(icon.startsWith(QStringLiteral(":/"))) << icon.toStdString();
  ASSERT_TRUE(QFile::exists(icon)) << icon.toStdString();
  EXPECT_TRUE(QSvgRenderer(icon).isValid());
}

TEST_F(PluginModule, PluginAddsTheProviderInInitGuiAndRemovesItOnUnload) {
  auto* create = entry<create_t>("classFactory");
  auto* destroy = entry<unload_t>("unload");
  ASSERT_TRUE(create && destroy);
  QgisPlugin* plugin = create(nullptr);
  ASSERT_NE(plugin, nullptr);
  EXPECT_EQ(registry().providerById("ommgps"), nullptr);
  plugin->initGui();
  const QgsProcessingProvider* provider = registry().providerById("ommgps");
  ASSERT_NE(provider, nullptr);
  EXPECT_EQ(provider->name().toStdString(), text("name"));
  EXPECT_EQ(provider->versionInfo().toStdString(), OMMGPS_PROJECT_VERSION);
  plugin->unload();
  EXPECT_EQ(registry().providerById("ommgps"), nullptr);
  destroy(plugin);
}

// The shim (qgis_process) and the C++ plugin (desktop) may both be loaded in one QGIS.
TEST_F(PluginModule, RegistrationsAreCountedSoShimAndPluginCanShareTheProvider) {
  auto* add = entry<int()>("ommgps_register_processing_provider");
  auto* remove = entry<void()>("ommgps_unregister_processing_provider");
  ASSERT_TRUE(add && remove);
  EXPECT_EQ(add(), 1);
  EXPECT_EQ(add(), 1);
  EXPECT_EQ(registry().providers().count(registry().providerById("ommgps")), 1);
  remove();
  EXPECT_NE(registry().providerById("ommgps"), nullptr);
  remove();
  EXPECT_EQ(registry().providerById("ommgps"), nullptr);
  remove();  // one too many must be harmless
  EXPECT_EQ(registry().providerById("ommgps"), nullptr);
}

}  // namespace
