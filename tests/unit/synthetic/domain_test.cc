#include "datasets/synthetic/domain.h"

#include <gtest/gtest.h>

namespace trajbench::synthetic {
namespace {

TEST(DomainTest, NamesRoundTrip) {
  EXPECT_EQ(DomainName(Domain::kA2), "a2");
  EXPECT_EQ(DomainName(Domain::kWo), "wo");
  ASSERT_TRUE(ParseDomain("a2").ok());
  EXPECT_EQ(*ParseDomain("a2"), Domain::kA2);
  EXPECT_EQ(*ParseDomain("wo"), Domain::kWo);
}

TEST(DomainTest, UnknownNameIsAnError) {
  const absl::StatusOr<Domain> domain = ParseDomain("waymo-ish");
  ASSERT_FALSE(domain.ok());
  EXPECT_EQ(domain.status().code(), absl::StatusCode::kInvalidArgument);
  EXPECT_NE(domain.status().message().find("waymo-ish"), std::string::npos);
}

TEST(DomainTest, TimeAxesOfTheDatasets) {
  // A2: 110 steps, current 49; WO: 91 steps, current 10 (argoverse2.md, waymo.md).
  EXPECT_EQ(GetDomainConfig(Domain::kA2).num_steps, 110);
  EXPECT_EQ(GetDomainConfig(Domain::kA2).current_step, 49);
  EXPECT_EQ(GetDomainConfig(Domain::kWo).num_steps, 91);
  EXPECT_EQ(GetDomainConfig(Domain::kWo).current_step, 10);
  EXPECT_EQ(DomainDataset(Domain::kA2), scene::DatasetId::kArgoverse2);
  EXPECT_EQ(DomainDataset(Domain::kWo), scene::DatasetId::kWaymo);
}

}  // namespace
}  // namespace trajbench::synthetic
