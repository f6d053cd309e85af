#include "server/plugin_host/plugin_library.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "server/plugin_host/plugin_host.h"

namespace trajbench::plugin_host {
namespace {

using ::testing::HasSubstr;

TEST(PluginLibraryTest, NewerMajorVersionIsRefusedNamingBothVersions) {
  auto library = PluginLibrary::Open(TRAJBENCH_ABI_NEXT_PLUGIN_PATH);
  ASSERT_FALSE(library.ok());
  // The fixture reports major TRAJBENCH_PLUGIN_ABI_MAJOR + 1 = 2, minor 0; the host is 1.0.
  EXPECT_THAT(library.status().message(), HasSubstr("plugin ABI 2.0, host ABI 1.0"));
  EXPECT_THAT(library.status().message(), HasSubstr(TRAJBENCH_ABI_NEXT_PLUGIN_PATH));
}

TEST(PluginLibraryTest, MissingEntrySymbolIsRefused) {
  auto library = PluginLibrary::Open(TRAJBENCH_NO_ENTRY_PLUGIN_PATH);
  ASSERT_FALSE(library.ok());
  EXPECT_THAT(library.status().message(), HasSubstr("trajbench_plugin_entry"));
  EXPECT_FALSE(PluginLibrary::Open("/nonexistent/libnothing.so").ok());
}

TEST(PluginLibraryTest, FaultPluginDescribesItself) {
  auto library = PluginLibrary::Open(TRAJBENCH_FAULT_PLUGIN_PATH);
  ASSERT_TRUE(library.ok()) << library.status();
  auto instance = PluginInstance::Create(*library, "{}");
  ASSERT_TRUE(instance.ok()) << instance.status();
  // What plugins/fault declares: all three tasks, 6 modes, not thread safe.
  const predictor::PredictorInfo& info = (*instance)->info();
  EXPECT_EQ(info.name, "fault");
  EXPECT_TRUE(info.marginal && info.joint && info.sim_agents);
  EXPECT_EQ(info.num_modes, 6);
  EXPECT_FALSE(info.thread_safe);
}

TEST(PluginLibraryTest, BadConfigFailsCreate) {
  auto library = PluginLibrary::Open(TRAJBENCH_FAULT_PLUGIN_PATH);
  ASSERT_TRUE(library.ok());
  auto instance = PluginInstance::Create(*library, R"({"mode": "bogus"})");
  ASSERT_FALSE(instance.ok());
  EXPECT_THAT(instance.status().message(), HasSubstr("bogus"));
}

TEST(PluginLibraryTest, ProcessModeReportsTheWorkersRefusal) {
  PluginHostOptions options;
  options.library_path = TRAJBENCH_ABI_NEXT_PLUGIN_PATH;
  options.worker_path = TRAJBENCH_PLUGIN_WORKER_PATH;
  auto predictor = OpenPlugin(options);
  ASSERT_FALSE(predictor.ok());
  EXPECT_THAT(predictor.status().message(), HasSubstr("plugin ABI 2.0, host ABI 1.0"));
}

TEST(PluginLibraryTest, ParseIsolation) {
  EXPECT_EQ(*ParseIsolation("inprocess"), Isolation::kInProcess);
  EXPECT_EQ(*ParseIsolation("process"), Isolation::kProcess);
  EXPECT_FALSE(ParseIsolation("remote").ok());
}

}  // namespace
}  // namespace trajbench::plugin_host
