// The plugin registry: built-ins ranked by score, a real plugin loaded at run time, and broken
// plugins reported and skipped without harm.

#include "builtins/Builtins.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

namespace mien::plugin
{
namespace
{

namespace fs = std::filesystem;

TEST(Plugins, BuiltinsAreChosenByScoreOrByName)
{
  Registry r;
  registerBuiltins(r);
  EXPECT_EQ(r.importerFor("face.mien").name(), "mien-project");
  EXPECT_EQ(r.importerFor("FACE.OBJ").name(), "obj-mesh");
  EXPECT_EQ(r.importerFor("face.mien", "obj-mesh").name(), "obj-mesh"); // forced by name
  EXPECT_EQ(r.exporterFor("out.obj").name(), "obj-mesh");
  EXPECT_EQ(r.exporterFor("out.mien").name(), "mien-project");
  try
  {
    r.importerFor("face.xyz");
    FAIL();
  }
  catch (const std::runtime_error& e)
  {
    EXPECT_STREQ(e.what(), "face.xyz: no importer can read this file (`mien plugins` lists the formats)");
  }
  EXPECT_THROW(r.importerFor("face.mien", "nope"), std::runtime_error);
  ASSERT_EQ(r.plugins().size(), 1u);
  EXPECT_EQ(r.plugins()[0].origin, "built-in");
}

TEST(Plugins, LongerExtensionsScoreHigher)
{
  EXPECT_GT(extensionScore("a.rig.json", {".rig.json"}), extensionScore("a.rig.json", {".json"}));
  EXPECT_EQ(extensionScore("a.json", {".rig.json"}), 0);
  EXPECT_EQ(extensionScore(".obj", {".obj"}), 0); // a name that is only an extension
}

TEST(Plugins, ARealPluginLoadsAtRunTime)
{
  Registry r;
  registerBuiltins(r);
  const size_t before = r.importers().size();
  ASSERT_TRUE(r.load(MIEN_WATERS_MODULE)) << (r.problems().empty() ? "" : r.problems().front());
  EXPECT_EQ(r.importers().size(), before + 1);
  EXPECT_EQ(r.plugins().back().name, "waters-module");
  EXPECT_EQ(r.plugins().back().origin, MIEN_WATERS_MODULE);
  EXPECT_EQ(r.importerFor("x", "waters-face-module").name(), "waters-face-module");
  EXPECT_TRUE(r.problems().empty());
}

TEST(Plugins, BrokenPluginsAreReportedAndSkipped)
{
  Registry r;
  registerBuiltins(r);
  const size_t importers = r.importers().size();
  EXPECT_FALSE(r.load(MIEN_BROKEN_VERSION));
  EXPECT_FALSE(r.load(MIEN_BROKEN_SYMBOL));
  EXPECT_FALSE(r.load(MIEN_BROKEN_THROWS));
  EXPECT_FALSE(r.load("/nonexistent/plugin.so"));
  ASSERT_EQ(r.problems().size(), 4u);
  EXPECT_EQ(r.problems()[0], std::string(MIEN_BROKEN_VERSION) + ": built for plugin interface version " +
                               std::to_string(mien::plugin::interfaceVersion + 98) + ", this program has version " +
                               std::to_string(mien::plugin::interfaceVersion));
  EXPECT_EQ(r.problems()[1], std::string(MIEN_BROKEN_SYMBOL) +
                               ": not a Mien plugin (missing mien_plugin_interface_version or mien_plugin_register)");
  EXPECT_EQ(r.problems()[2],
            std::string(MIEN_BROKEN_THROWS) + ": failed while registering: cannot find my configuration");
  EXPECT_EQ(r.problems()[3].rfind("/nonexistent/plugin.so: cannot load: ", 0), 0u);
  // Nothing a refused plugin added stays, and the rest keep working.
  EXPECT_EQ(r.importers().size(), importers);
  EXPECT_EQ(r.plugins().size(), 1u);
  EXPECT_EQ(r.importerFor("face.mien").name(), "mien-project");
}

TEST(Plugins, AFolderScanLoadsTheGoodAndReportsTheBad)
{
  const fs::path dir = fs::temp_directory_path() / ("mien-plugins-" + std::to_string(::getpid()));
  fs::create_directories(dir);
  fs::copy_file(MIEN_WATERS_MODULE, dir / "a_waters.so", fs::copy_options::overwrite_existing);
  fs::copy_file(MIEN_BROKEN_THROWS, dir / "b_broken.so", fs::copy_options::overwrite_existing);
  std::ofstream(dir / "notes.txt") << "not a plugin";
  Registry r;
  r.loadFrom({dir, dir / "missing"});
  EXPECT_EQ(r.plugins().size(), 1u);
  EXPECT_EQ(r.problems().size(), 1u);
  fs::remove_all(dir);
}

} // namespace
} // namespace mien::plugin
