// The model registry and model plugins: names refused twice, the unknown-model message, the
// example's compass-gait plugin loaded into the process and through the command line, and
// the plugins that must be refused with a message naming the file (no such file, not a
// shared library, no entry point, other headers, a taken name).
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <regex>
#include <stdexcept>
#include <string>

#include "cli/cli_test_util.h"
#include "examples/own_model/compass_gait.h"
#include "gaitcont/models.h"
#include "gaitcont/plugin.h"
#include "gaitcont/register_model.h"

namespace gaitcont {
namespace {

using ::gaitcont::testing::RunCliArgs;
using ::testing::HasSubstr;

std::string MessageOf(const std::function<void()>& f) {
  try {
    f();
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "(no std::invalid_argument thrown)";
}

TEST(ModelRegistry, RefusesANameTwice) {
  ModelRegistry r;
  RegisterModel<own_model::CompassGait>(r, "first");
  EXPECT_THAT(MessageOf([&] { RegisterModel<own_model::CompassGait>(r, "second"); }),
              HasSubstr("model 'compass_gait' is already registered (built-in)"));
  EXPECT_EQ(r.Names(), std::vector<std::string>{"compass_gait"});
  EXPECT_THAT(MessageOf([] {
                RegisterModel<own_model::CompassGait>("a");
                RegisterModel<own_model::CompassGait>("b");
              }),
              HasSubstr("already registered"));
}

// The example's walker with names that do not match its dimensions.
struct FewSectionNames : own_model::CompassGait {
  using CompassGait::CompassGait;
  static constexpr const char* kName = "few_section_names";
  static std::vector<std::string> SectionNames() { return {"theta"}; }
};
struct ShortTrajectoryRows : own_model::CompassGait {
  using CompassGait::CompassGait;
  static constexpr const char* kName = "short_trajectory_rows";
  std::vector<double> TrajectoryRow(const State& x, double x_offset) const {
    std::vector<double> row = CompassGait::TrajectoryRow(x, x_offset);
    row.pop_back();
    return row;
  }
};

// A default changed in the parameters' struct but not in their Info(): `gaitcont models`
// would state the old one.
struct OtherDefaultParams : own_model::CompassGaitParams {
  OtherDefaultParams() { phi = 2 * phi; }
};
struct MisstatedDefaults : own_model::CompassGait {
  using Params = OtherDefaultParams;
  static constexpr const char* kName = "misstated_defaults";
  explicit MisstatedDefaults(const Params& p) : CompassGait(p), own_(p) {}
  const Params& params() const { return own_; }
  Params own_;
};

TEST(ModelRegistry, RefusesInfoDefaultsThatAreNotTheParamsDefaults) {
  ModelRegistry r;
  EXPECT_THAT(MessageOf([&] { RegisterModel<MisstatedDefaults>(r, "x"); }),
              HasSubstr("model misstated_defaults: parameter phi: Info() states the default"));
  EXPECT_TRUE(r.Names().empty());
}

TEST(ModelRegistry, RefusesNamesThatDoNotMatchTheDimensions) {
  ModelRegistry r;
  EXPECT_THAT(MessageOf([&] { RegisterModel<FewSectionNames>(r, "x"); }),
              HasSubstr("model few_section_names: SectionNames() has 1 names; kSectionDim is " +
                        std::to_string(own_model::CompassGait::kSectionDim)));
  const std::size_t columns = own_model::CompassGait::TrajectoryColumns().size();
  EXPECT_THAT(
      MessageOf([&] { RegisterModel<ShortTrajectoryRows>(r, "x"); }),
      HasSubstr("model short_trajectory_rows: TrajectoryColumns() has " + std::to_string(columns) +
                " names; TrajectoryRow() returns " + std::to_string(columns - 1) + " values"));
  EXPECT_TRUE(r.Names().empty());
}

TEST(ModelRegistry, BuiltInsAreRegisteredAndNamedInTheUnknownModelMessage) {
  EXPECT_THAT(Models().Names(),
              ::testing::IsSupersetOf({"torso_biped", "rimless_wheel", "simplest_walker"}));
  EXPECT_THAT(MessageOf([] { MakeReturnMap("no_such_walker"); }),
              HasSubstr("unknown model 'no_such_walker': known models are torso_biped, "
                        "rimless_wheel, simplest_walker"));
  EXPECT_THAT(MessageOf([] {
                RegisterModel<own_model::CompassGait>(Models(), "x");
                RegisterModel<own_model::CompassGait>(Models(), "x");
              }),
              HasSubstr("already registered"));
}

TEST(Plugin, AddsItsModelWithItsParameters) {
  const auto added = LoadPlugin(GAITCONT_TEST_PLUGIN);
  EXPECT_EQ(added, std::vector<std::string>{"compass_gait"});
  const ModelInfo info = FindModel("compass_gait");
  EXPECT_EQ(info.origin, GAITCONT_TEST_PLUGIN);
  ASSERT_EQ(info.parameters.size(), 6u);
  EXPECT_EQ(info.parameters[1].name, "m_H");
  auto map = MakeReturnMap("compass_gait");
  EXPECT_EQ(map->model_name(), "compass_gait");
  const StepRecord r = map->Evaluate(map->DefaultStart());
  EXPECT_TRUE(r.ok());
  EXPECT_TRUE(r.z_next.allFinite());
  // The unknown-model message names the plugin's model too.
  EXPECT_THAT(MessageOf([] { MakeReturnMap("no_such_walker"); }),
              HasSubstr("kneed_walker, compass_gait"));
  // Loading the same file again adds nothing and is no error.
  EXPECT_TRUE(LoadPlugin(GAITCONT_TEST_PLUGIN).empty());
}

TEST(Plugin, ATakenNameRefusesThePluginWhole) {
  ModelRegistry r;
  RegisterModel<own_model::CompassGait>(r, "registered first");
  EXPECT_THAT(MessageOf([&] { LoadPlugin(GAITCONT_TEST_PLUGIN, r); }),
              HasSubstr("model 'compass_gait' is already registered (built-in)"));
  const std::string why = MessageOf([] { LoadPlugin(GAITCONT_THROWING_PLUGIN); });
  EXPECT_THAT(why, HasSubstr(std::string("plugin '") + GAITCONT_THROWING_PLUGIN +
                             "' could not register its models"));
  EXPECT_THAT(why, HasSubstr("model 'torso_biped' is already registered"));
  EXPECT_FALSE(Models().Contains("fresh_model"));
}

TEST(Plugin, RefusesAMissingFile) {
  EXPECT_THAT(MessageOf([] { LoadPlugin("/nonexistent/libwalker.so"); }),
              HasSubstr("plugin '/nonexistent/libwalker.so': no such file"));
  EXPECT_THAT(MessageOf([] { LoadPlugin(""); }), HasSubstr("must not be empty"));
}

TEST(Plugin, RefusesAFileThatIsNotASharedLibrary) {
  const std::string source = std::string(GAITCONT_SOURCE_DIR) + "/tests/plugin/plugin_test.cc";
  const std::string why = MessageOf([&] { LoadPlugin(source); });
  EXPECT_THAT(why, HasSubstr("plugin '" + source + "' cannot be loaded: "));
  EXPECT_THAT(why, HasSubstr(source + ": "));  // dlerror() names the file and the reason
}

TEST(Plugin, RefusesALibraryWithoutTheEntryPoint) {
  const std::string why = MessageOf([] { LoadPlugin(GAITCONT_NO_ENTRY_PLUGIN); });
  EXPECT_THAT(why, HasSubstr(std::string("plugin '") + GAITCONT_NO_ENTRY_PLUGIN +
                             "' is not a gaitcont plugin: it has no entry point "
                             "gaitcont_plugin_abi"));
  EXPECT_THAT(why, HasSubstr("undefined symbol: gaitcont_plugin_abi"));  // dlerror()
}

TEST(Plugin, RefusesAPluginBuiltAgainstOtherHeaders) {
  const std::string why = MessageOf([] { LoadPlugin(GAITCONT_WRONG_ABI_PLUGIN); });
  EXPECT_THAT(why, HasSubstr("was built against other gaitcont headers ('gaitcont 0.1 "
                             "plugin-interface 0"));
  EXPECT_THAT(why, HasSubstr(std::string("this program is '") + PluginAbi() + "'"));
  EXPECT_THAT(why, HasSubstr("rebuild it against gaitcont " GAITCONT_VERSION));
}

// The command line: --plugin before the subcommand, exit 2 with the file named.
TEST(PluginCli, ListsThePluginsModelWithItsParameters) {
  const auto r = RunCliArgs({"--plugin", GAITCONT_TEST_PLUGIN, "models"});
  ASSERT_EQ(r.exit_code, 0) << r.out;
  EXPECT_THAT(r.out, HasSubstr("compass_gait\n  compass-gait biped"));
  EXPECT_THAT(r.out, HasSubstr("    m_H      kg       default 10"));
  EXPECT_THAT(r.out, HasSubstr("torso_biped\n"));
}

TEST(PluginCli, FindsThePluginsGaitWithFiniteMultipliers) {
  const auto r = RunCliArgs({"--plugin", GAITCONT_TEST_PLUGIN, "gait", "--model", "compass_gait"});
  ASSERT_EQ(r.exit_code, 0) << r.out;
  EXPECT_THAT(r.out, HasSubstr("Floquet multipliers"));
  std::smatch m;
  ASSERT_TRUE(std::regex_search(r.out, m, std::regex(R"(max \|multiplier\| = ([0-9.eE+-]+))")))
      << r.out;
  const double mu = std::stod(m[1]);
  EXPECT_TRUE(std::isfinite(mu));
  EXPECT_LT(mu, 1.0) << r.out;  // the passive compass gait at 3 degrees is stable
}

TEST(PluginCli, UnknownModelNamesThePluginsModel) {
  const auto r = RunCliArgs({"--plugin", GAITCONT_TEST_PLUGIN, "gait", "--model", "nope"});
  EXPECT_EQ(r.exit_code, 2) << r.out;
  EXPECT_THAT(r.out, HasSubstr("unknown model 'nope': known models are torso_biped"));
  EXPECT_THAT(r.out, HasSubstr("compass_gait"));
}

TEST(PluginCli, RefusedPluginsExitWithTwoNamingTheFile) {
  struct Case {
    std::string path, message;
  };
  const std::vector<Case> cases = {
      {"/nonexistent/libwalker.so", "--plugin: plugin '/nonexistent/libwalker.so': no such file"},
      {GAITCONT_NO_ENTRY_PLUGIN, "has no entry point gaitcont_plugin_abi"},
      {GAITCONT_WRONG_ABI_PLUGIN, "was built against other gaitcont headers"},
      {GAITCONT_THROWING_PLUGIN, "could not register its models"},
  };
  for (const auto& c : cases) {
    const auto r = RunCliArgs({"--plugin", c.path, "models"});
    EXPECT_EQ(r.exit_code, 2) << c.path << "\n" << r.out;
    EXPECT_THAT(r.out, HasSubstr("gaitcont: error: --plugin: plugin '" + c.path + "'"));
    EXPECT_THAT(r.out, HasSubstr(c.message));
  }
  const auto none = RunCliArgs({"--plugin", "models"});
  EXPECT_EQ(none.exit_code, 2) << none.out;
}

}  // namespace
}  // namespace gaitcont
