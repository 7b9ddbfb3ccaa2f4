// Configuration variables and the console's commands: types, ranges, canonical values,
// listeners told only of real changes, completion.
#include "viewer/core/config_variables.h"

#include <gtest/gtest.h>

namespace nb::viewer {
namespace {

ConfigVariables sample(int* changes) {
    ConfigVariables v;
    v.add({"r_lightingModel", ConfigType::Int, "0", "lighting model", 0, 2},
          [changes](const ConfigVariable&) { ++*changes; });
    v.add({"r_ambient", ConfigType::Double, "0.160000", "ambient", 0.0, 1.0});
    v.add({"r_bgTop", ConfigType::Color, "#EDEFF5", "top colour"});
    v.add({"screenshot_keepAspect", ConfigType::Bool, "on", "keep aspect"});
    v.add({"screenshot_dir", ConfigType::Text, "", "folder"});
    return v;
}

TEST(ConfigVariablesTest, ValuesAreCheckedAndKeptCanonical) {
    int changes = 0;
    ConfigVariables v = sample(&changes);
    EXPECT_EQ(v.find("r_ambient")->value, "0.16");
    EXPECT_EQ(v.find("r_bgTop")->value, "#edeff5");
    EXPECT_TRUE(v.boolean("screenshot_keepAspect"));

    EXPECT_EQ(v.set("r_lightingModel", " 2 "), "");
    EXPECT_EQ(v.integer("r_lightingModel"), 2);
    EXPECT_EQ(changes, 1);
    EXPECT_EQ(v.set("r_lightingModel", "2"), "");  // the same value: nobody is told
    EXPECT_EQ(changes, 1);
    EXPECT_NE(v.set("r_lightingModel", "3").find("goes from 0 to 2"), std::string::npos);
    EXPECT_NE(v.set("r_lightingModel", "1.5").find("integer"), std::string::npos);
    EXPECT_EQ(v.integer("r_lightingModel"), 2);  // a bad value changes nothing
    EXPECT_EQ(changes, 1);

    EXPECT_NE(v.set("r_ambient", "nan").find("number"), std::string::npos);
    EXPECT_NE(v.set("r_ambient", "1.5").find("goes from"), std::string::npos);
    EXPECT_EQ(v.set("r_ambient", "0.25"), "");
    EXPECT_DOUBLE_EQ(v.number("r_ambient"), 0.25);

    EXPECT_EQ(v.set("r_bgTop", "1 0 0.5"), "");
    EXPECT_EQ(v.find("r_bgTop")->value, "#ff0080");
    EXPECT_NEAR(v.color("r_bgTop").b, 128.0f / 255.0f, 1e-6f);
    EXPECT_NE(v.set("r_bgTop", "red").find("colour"), std::string::npos);
    EXPECT_NE(v.set("r_bgTop", "#12345").find("colour"), std::string::npos);

    EXPECT_EQ(v.set("screenshot_keepAspect", "OFF"), "");
    EXPECT_FALSE(v.boolean("screenshot_keepAspect"));
    EXPECT_NE(v.set("screenshot_keepAspect", "maybe").find("boolean"), std::string::npos);
    EXPECT_EQ(v.set("screenshot_dir", " /tmp/shots "), "");
    EXPECT_EQ(v.text("screenshot_dir"), "/tmp/shots");
    EXPECT_NE(v.set("nope", "1").find("no variable"), std::string::npos);

    EXPECT_EQ(v.reset("r_lightingModel"), "");
    EXPECT_EQ(v.integer("r_lightingModel"), 0);
    EXPECT_EQ(changes, 2);
    EXPECT_THROW(v.add({"bad", ConfigType::Int, "x", "bad default", 0, 1}), std::invalid_argument);
}

TEST(ConfigVariablesTest, ConsoleCommandsShowSetListAndComplete) {
    int changes = 0;
    ConfigVariables v = sample(&changes);
    EXPECT_EQ(runConsoleCommand(v, "r_lightingModel 1"), "r_lightingModel = 1");
    EXPECT_EQ(changes, 1);
    const std::string shown = runConsoleCommand(v, "r_lightingModel");
    EXPECT_NE(shown.find("r_lightingModel = 1 (default 0)"), std::string::npos) << shown;
    EXPECT_NE(shown.find("lighting model [integer, 0 to 2]"), std::string::npos) << shown;
    EXPECT_EQ(runConsoleCommand(v, "list r_"),
              "r_ambient = 0.16\nr_bgTop = #edeff5\n"
              "r_lightingModel = 1");
    EXPECT_NE(runConsoleCommand(v, "list x").find("no variable starts with"), std::string::npos);
    EXPECT_EQ(runConsoleCommand(v, "reset r_lightingModel"), "r_lightingModel = 0");
    EXPECT_NE(runConsoleCommand(v, "r_lightingModel 7").find("goes from"), std::string::npos);
    EXPECT_NE(runConsoleCommand(v, "frobnicate").find("unknown command or variable"),
              std::string::npos);
    EXPECT_NE(runConsoleCommand(v, "help").find("reset NAME"), std::string::npos);
    EXPECT_EQ(runConsoleCommand(v, "   "), "");

    EXPECT_EQ(completeConsoleWord(v, "r_l"), "r_lightingModel ");
    EXPECT_EQ(completeConsoleWord(v, "r_"), "r_");  // r_ambient, r_bgTop, r_lightingModel
    EXPECT_EQ(completeConsoleWord(v, "scr"), "screenshot_");
    EXPECT_EQ(completeConsoleWord(v, "he"), "help ");
    EXPECT_EQ(completeConsoleWord(v, "zz"), "zz");
}

}  // namespace
}  // namespace nb::viewer
