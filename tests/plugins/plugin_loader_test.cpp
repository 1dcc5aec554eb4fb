#include <gtest/gtest.h>

#include <cstdlib>
#include <optional>
#include <sot/error.hpp>
#include <sot/factory.hpp>
#include <sot/paths.hpp>
#include <sot/plugin.hpp>
#include <sot/plugin_loader.hpp>
#include <string>
#include <tuple>
#include <vector>

SOT_PLUGIN_DECLARE(tutorial);

namespace {

using Listing = std::vector<std::tuple<std::string, std::string, std::string>>;
using Strings = std::vector<std::string>;

/// The whole factory content, comparable: a refused plugin must leave it exactly as it was.
Listing listing(const sot::Factory& factory) {
  Listing out;
  for (const sot::FactoryEntry& e : factory.list()) out.emplace_back(e.type, e.plugin, e.doc);
  return out;
}

/// Sets (or, with nullptr, unsets) an environment variable for one scope.
class ScopedEnv {
 public:
  ScopedEnv(std::string name, const char* value) : name_(std::move(name)) {
    if (const char* old = std::getenv(name_.c_str())) old_ = old;
    set(value);
  }
  ScopedEnv(const ScopedEnv&) = delete;
  ScopedEnv& operator=(const ScopedEnv&) = delete;
  ~ScopedEnv() { set(old_ ? old_->c_str() : nullptr); }

 private:
  void set(const char* value) {
    if (value != nullptr) {
      ::setenv(name_.c_str(), value, 1);
    } else {
      ::unsetenv(name_.c_str());
    }
  }
  std::string name_;
  std::optional<std::string> old_;
};

/// Creates the tutorial's entities and runs one integration step.
void expectTutorialEntitiesWork(const sot::Factory& factory) {
  auto pendulum = factory.create("InvertedPendulum", "pendulum");
  ASSERT_NE(pendulum, nullptr);
  EXPECT_EQ(pendulum->name(), "pendulum");
  EXPECT_EQ(pendulum->className(), "InvertedPendulum");
  pendulum->signal("force").setValue(sot::Value(1.0));
  pendulum->call("incr", {sot::Value(0.01)});
  const sot::Vector state = pendulum->signal("state").peek().asVector();
  ASSERT_EQ(state.size(), 4);
  EXPECT_GT(state(2), 0.0) << "a positive force must push the cart towards +x";
  EXPECT_NE(factory.create("FeedbackController", "controller"), nullptr);
}

class PluginLoaderTest : public ::testing::Test {
 protected:
  /// The loader's path depends on the environment: start from the default path only.
  ScopedEnv env_{"SOT_PLUGIN_PATH", nullptr};
  sot::Factory factory_;
  sot::PluginLoader loader_{factory_};

  /// The good plugin must load (or already be loaded) and work after any refusal.
  void expectTutorialLoads() {
    EXPECT_EQ(loader_.load("tutorial"), "tutorial");
    expectTutorialEntitiesWork(factory_);
  }

  /// `loader` refuses `plugin` with a PluginError whose message holds every fragment, leaving
  /// the factory and the list of loaded plugins unchanged; the tutorial still loads afterwards.
  void expectRefused(sot::PluginLoader& loader, const std::string& plugin,
                     const Strings& fragments) {
    const Listing before = listing(factory_);
    const Strings loadedBefore = loader.loaded();
    try {
      loader.load(plugin);
      ADD_FAILURE() << "loading " << plugin << " did not throw";
    } catch (const sot::Error& e) {
      const std::string message = e.what();
      EXPECT_EQ(e.code(), sot::ErrorCode::PluginError) << sot::errorCodeName(e.code());
      for (const std::string& f : fragments) {
        EXPECT_NE(message.find(f), std::string::npos) << "'" << message << "' lacks '" << f << "'";
      }
    } catch (const std::exception& e) {
      ADD_FAILURE() << "loading " << plugin << " threw a non-sot::Error: " << e.what();
    }
    EXPECT_EQ(listing(factory_), before);
    EXPECT_EQ(loader.loaded(), loadedBefore);
    expectTutorialLoads();
  }
  void expectRefused(const std::string& plugin, const Strings& fragments) {
    expectRefused(loader_, plugin, fragments);
  }
};

TEST_F(PluginLoaderTest, RefusesAFileThatIsNotASharedLibrary) {
  expectRefused(SOT_TEST_NOT_A_LIBRARY, {SOT_TEST_NOT_A_LIBRARY, "not a loadable shared library"});
}

TEST_F(PluginLoaderTest, RefusesALibraryWithoutEntryPoint) {
  expectRefused(SOT_TEST_NO_ENTRY,
                {SOT_TEST_NO_ENTRY, "no entry point '" SOT_PLUGIN_ENTRY_SYMBOL "'", "sot plugin"});
}

TEST_F(PluginLoaderTest, RefusesAnEntryPointReturningNothing) {
  expectRefused(SOT_TEST_NULL_ENTRY, {SOT_TEST_NULL_ENTRY, "its entry point returned nothing"});
}

TEST_F(PluginLoaderTest, RefusesAnEntryPointThatThrows) {
  expectRefused(SOT_TEST_ENTRY_THROWS,
                {SOT_TEST_ENTRY_THROWS, "its entry point threw an exception"});
}

TEST_F(PluginLoaderTest, RefusesAPluginBuiltForAnotherAbiVersion) {
  expectRefused(SOT_TEST_ABI_VERSION,
                {SOT_TEST_ABI_VERSION, "ABI mismatch", "plugin built for ABI 999",
                 "framework has ABI " + std::to_string(sot::kPluginAbiVersion), "rebuild"});
}

TEST_F(PluginLoaderTest, RefusesAPluginBuiltWithOtherLayoutSettings) {
  expectRefused(SOT_TEST_BUILD_FINGERPRINT,
                {SOT_TEST_BUILD_FINGERPRINT, "build mismatch", "eigen-align=64",
                 "framework with '" SOT_BUILD_FINGERPRINT "'", "rebuild"});
}

TEST_F(PluginLoaderTest, RefusesAPluginBuiltWithAnotherCompilerAbi) {
  expectRefused(SOT_TEST_COMPILER_ABI,
                {SOT_TEST_COMPILER_ABI, "ABI mismatch",
                 "(compiler ABI " + std::to_string(__GXX_ABI_VERSION + 1) + ")",
                 "(compiler ABI " + std::to_string(__GXX_ABI_VERSION) + ")"});
}

TEST_F(PluginLoaderTest, RefusesATypeAlreadyRegisteredAndRegistersNoneOfItsTypes) {
  ASSERT_EQ(loader_.load("tutorial"), "tutorial");
  expectRefused(SOT_TEST_DUPLICATE_TYPE,
                {SOT_TEST_DUPLICATE_TYPE, "plugin 'duplicate_type'", "type 'InvertedPendulum'",
                 "already registered by plugin 'tutorial'"});
  EXPECT_FALSE(factory_.has("DuplicateFirst"));
  EXPECT_FALSE(factory_.has("DuplicateLast"));
  EXPECT_EQ(factory_.list().at(0).plugin, "tutorial");
}

TEST_F(PluginLoaderTest, RefusesAPluginRegisteringATypeTwice) {
  expectRefused(SOT_TEST_TYPE_TWICE,
                {SOT_TEST_TYPE_TWICE, "plugin 'type_twice'", "type 'TwiceType' twice"});
  EXPECT_FALSE(factory_.has("TwiceOther"));
}

TEST_F(PluginLoaderTest, RefusesARegistrationThatThrowsAndKeepsNothing) {
  expectRefused(SOT_TEST_THROWS,
                {SOT_TEST_THROWS, "plugin 'throws'", "registration failed", "broken on purpose"});
  EXPECT_FALSE(factory_.has("ThrowsFirst"));
}

TEST_F(PluginLoaderTest, RefusesARegistrationThrowingANonStandardException) {
  expectRefused(SOT_TEST_THROWS_NON_STANDARD,
                {SOT_TEST_THROWS_NON_STANDARD, "registration failed", "non-standard exception"});
  EXPECT_FALSE(factory_.has("NonStandardFirst"));
}

TEST_F(PluginLoaderTest, RefusesALibraryWithAnUnresolvedSymbol) {
  expectRefused(SOT_TEST_UNRESOLVED, {SOT_TEST_UNRESOLVED, "not a loadable shared library",
                                      "undefined symbol", "sotTestUndefinedFunction"});
}

TEST_F(PluginLoaderTest, ARefusalIsNotRemembered) {
  expectRefused(SOT_TEST_THROWS, {"broken on purpose"});
  expectRefused(SOT_TEST_THROWS, {"broken on purpose"});
}

TEST_F(PluginLoaderTest, RefusesAMissingFile) {
  const std::string missing = SOT_TEST_BROKEN_DIR "/sot_missing.so";
  expectRefused(missing, {missing, "no such file"});
}

TEST_F(PluginLoaderTest, RefusesAnUnknownNameListingTheSearchPath) {
  loader_.setSearchPath({"/nonexistent/first", SOT_TEST_BROKEN_DIR, sot::defaultPluginDir()});
  const std::string path =
      std::string("/nonexistent/first:" SOT_TEST_BROKEN_DIR ":") + sot::defaultPluginDir();
  expectRefused("no_such_plugin", {"plugin no_such_plugin", "no such file",
                                   "search path: " + path + ";", "SOT_PLUGIN_PATH"});
}

TEST_F(PluginLoaderTest, RefusesAnyNameOnAnEmptySearchPath) {
  sot::PluginLoader empty(factory_);
  empty.setSearchPath({});
  expectRefused(empty, "tutorial", {"plugin tutorial", "no such file", "search path: empty"});
}

TEST_F(PluginLoaderTest, LoadingTwiceIsANoOp) {
  ASSERT_EQ(loader_.load("tutorial"), "tutorial");
  const Listing once = listing(factory_);
  EXPECT_EQ(loader_.load("tutorial"), "tutorial");
  EXPECT_EQ(loader_.load(SOT_TEST_TUTORIAL), "tutorial");
  // Another spelling of the same file is the same plugin.
  EXPECT_EQ(loader_.load(SOT_TEST_PLUGIN_DIR "/./sot_tutorial.so"), "tutorial");
  EXPECT_EQ(listing(factory_), once);
  EXPECT_EQ(loader_.loaded(), Strings{"tutorial"});
  expectTutorialEntitiesWork(factory_);
}

TEST_F(PluginLoaderTest, LoadingByPathThenByNameIsANoOp) {
  ASSERT_EQ(loader_.load(SOT_TEST_TUTORIAL), "tutorial");
  EXPECT_EQ(loader_.load("tutorial"), "tutorial");
  EXPECT_EQ(loader_.loaded(), Strings{"tutorial"});
}

TEST_F(PluginLoaderTest, DefaultPluginDirIsTheBuildTreePluginFolder) {
  EXPECT_STREQ(sot::defaultPluginDir(), SOT_TEST_PLUGIN_DIR);
  EXPECT_EQ(loader_.searchPath(), Strings{SOT_TEST_PLUGIN_DIR});
  EXPECT_EQ(loader_.find("tutorial"), SOT_TEST_TUTORIAL);
  EXPECT_EQ(loader_.find("no_entry"), "");
  expectTutorialLoads();
}

TEST(InstallLayoutTest, FoldersAreFoundBesideTheMappedLibsot) {
  // The build tree is laid out as an install prefix: lib/, lib/sot/plugins/, share/sot/.
  EXPECT_EQ(sot::frameworkLibraryDir(), SOT_TEST_LIB_DIR);
  EXPECT_EQ(sot::defaultPluginDir(), std::string(SOT_TEST_LIB_DIR "/sot/plugins"));
  EXPECT_EQ(sot::dataDir(), SOT_TEST_DATA_DIR);
}

TEST_F(PluginLoaderTest, EnvironmentPathIsSearchedBeforeTheDefaultFolder) {
  const ScopedEnv env("SOT_PLUGIN_PATH",
                      "/nonexistent::" SOT_TEST_SHADOW_DIR ":" SOT_TEST_BROKEN_DIR);
  sot::PluginLoader shadowed(factory_);
  EXPECT_EQ(shadowed.searchPath(), (Strings{"/nonexistent", SOT_TEST_SHADOW_DIR,
                                            SOT_TEST_BROKEN_DIR, sot::defaultPluginDir()}));
  EXPECT_EQ(shadowed.find("tutorial"), SOT_TEST_SHADOW_DIR "/sot_tutorial.so");
  EXPECT_EQ(shadowed.find("no_entry"), SOT_TEST_NO_ENTRY);

  EXPECT_EQ(shadowed.load("tutorial"), "shadow_tutorial");
  EXPECT_TRUE(factory_.has("ShadowType"));
  EXPECT_FALSE(factory_.has("InvertedPendulum"));
  expectRefused(shadowed, "no_entry", {SOT_TEST_NO_ENTRY, "no entry point"});
}

TEST_F(PluginLoaderTest, EnvironmentIsReadWhenTheLoaderIsConstructed) {
  const ScopedEnv env("SOT_PLUGIN_PATH", SOT_TEST_SHADOW_DIR);
  EXPECT_EQ(loader_.find("tutorial"), SOT_TEST_TUTORIAL);
  EXPECT_EQ(sot::PluginLoader(factory_).find("tutorial"), SOT_TEST_SHADOW_DIR "/sot_tutorial.so");
}

TEST(StaticRegistrationTest, RegistersOnceThenRefusesLeavingTheFactoryUnchanged) {
  sot::Factory factory;
  sot::registerPlugin(factory, "tutorial", &sot_plugin_register_tutorial);
  ASSERT_TRUE(factory.has("InvertedPendulum"));
  ASSERT_TRUE(factory.has("FeedbackController"));
  EXPECT_EQ(factory.list().at(0).plugin, "tutorial");
  expectTutorialEntitiesWork(factory);

  const Listing once = listing(factory);
  try {
    sot::registerPlugin(factory, "tutorial", &sot_plugin_register_tutorial);
    ADD_FAILURE() << "a second registration did not throw";
  } catch (const sot::Error& e) {
    EXPECT_EQ(e.code(), sot::ErrorCode::PluginError) << sot::errorCodeName(e.code());
    EXPECT_NE(std::string(e.what()).find("already registered by plugin 'tutorial'"),
              std::string::npos)
        << e.what();
  }
  EXPECT_EQ(listing(factory), once);
  expectTutorialEntitiesWork(factory);
}

TEST(StaticRegistrationTest, TheLoaderRefusesTheModuleOfAStaticallyRegisteredPlugin) {
  const ScopedEnv env("SOT_PLUGIN_PATH", nullptr);
  sot::Factory factory;
  sot::registerPlugin(factory, "tutorial", &sot_plugin_register_tutorial);
  const Listing once = listing(factory);
  sot::PluginLoader loader(factory);
  EXPECT_THROW(
      {
        try {
          loader.load("tutorial");
        } catch (const sot::Error& e) {
          EXPECT_EQ(e.code(), sot::ErrorCode::PluginError);
          EXPECT_NE(std::string(e.what()).find(SOT_TEST_TUTORIAL), std::string::npos) << e.what();
          throw;
        }
      },
      sot::Error);
  EXPECT_EQ(listing(factory), once);
  EXPECT_TRUE(loader.loaded().empty());
  expectTutorialEntitiesWork(factory);
}

}  // namespace
