// skyweave-uav --id: a plain id, or auto from the docker-compose replica name reverse DNS gives.
#include "common/app/replica_id.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <stdexcept>
#include <string>

namespace skyweave {
namespace {

using ::testing::HasSubstr;

// The message of the std::invalid_argument `f` throws, or "" if it throws none.
template <typename F>
std::string invalid_argument_of(F f) {
  try {
    f();
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

TEST(ReplicaName, TakesTheReplicaNumberOfComposeOneAndTwoNames) {
  EXPECT_EQ(uav_id_from_replica_name("skyweave_uav_3", 5), 3);
  // The DNS name: the network after the first dot (itself with an underscore).
  EXPECT_EQ(uav_id_from_replica_name("skyweave_uav_3.skyweave_skyweave", 5), 3);
  EXPECT_EQ(uav_id_from_replica_name("my-project-uav-12", 12), 12);
  // A project name with separators of its own.
  EXPECT_EQ(uav_id_from_replica_name("wt_compose_uav_1.wt_compose_net", 1), 1);
}

TEST(ReplicaName, RefusesNamesOfOtherServicesOrWithoutANumber) {
  for (const char* name :
       {"skyweave_env_1", "skyweave_uav", "skyweave_uav_", "uav_2", "skyweave_uav_02",
        "skyweave_uav_x", "skyweave_myuav_2", "27fcdfcdc350", ""}) {
    const std::string message = invalid_argument_of([&] { uav_id_from_replica_name(name, 5); });
    EXPECT_THAT(message, HasSubstr("replica name '" + std::string(name) + "'")) << name;
    EXPECT_THAT(message, HasSubstr("is not PROJECT_uav_K")) << name;
  }
}

TEST(ReplicaName, RefusesAReplicaBeyondTheRunsUavCount) {
  // --scale uav=4 with uavs.count 3: the fourth replica has no UAV to fly.
  const std::string message =
      invalid_argument_of([] { uav_id_from_replica_name("skyweave_uav_4.net", 3); });
  EXPECT_THAT(message, HasSubstr("'skyweave_uav_4.net' is UAV 4, but the run has 3 UAVs"));
  EXPECT_THAT(message, HasSubstr("scale the service uav to uavs.count"));
}

TEST(UavIdOption, TakesAPlainIdWithoutLookingUpAnything) {
  int lookups = 0;
  const auto lookup = [&] {
    ++lookups;
    return std::vector<AddressName>{};
  };
  EXPECT_EQ(parse_uav_id_option("1", 3, lookup), 1);
  EXPECT_EQ(parse_uav_id_option("3", 3, lookup), 3);
  EXPECT_EQ(lookups, 0);
}

TEST(UavIdOption, RefusesIdsOutsideOneToN) {
  for (const char* value : {"0", "4", "-1", "+2", "2x", "", "02", "Auto"}) {
    const std::string message = invalid_argument_of(
        [&] { parse_uav_id_option(value, 3, [] { return std::vector<AddressName>{}; }); });
    EXPECT_EQ(message, "--id " + std::string(value) + ": not a UAV id; allowed: 1..3 or auto")
        << value;
  }
}

TEST(UavIdOption, AutoTakesTheFirstAddressWithAName) {
  const auto lookup = [] {
    return std::vector<AddressName>{{"10.0.0.7", ""},
                                    {"172.28.0.4", "skyweave_uav_2.skyweave_skyweave"}};
  };
  EXPECT_EQ(parse_uav_id_option("auto", 3, lookup), 2);
}

TEST(UavIdOption, AutoNamesTheAddressWhoseNameIsNoUavReplica) {
  const auto lookup = [] {
    return std::vector<AddressName>{{"172.28.0.3", "skyweave_bs_1.skyweave_skyweave"}};
  };
  const std::string message = invalid_argument_of([&] { parse_uav_id_option("auto", 3, lookup); });
  EXPECT_THAT(
      message,
      HasSubstr("--id auto: 172.28.0.3: replica name 'skyweave_bs_1.skyweave_skyweave' is not"));
}

TEST(UavIdOption, AutoWithoutAnyNameSaysWhereItLookedAndWhatElseToDo) {
  const auto lookup = [] {
    return std::vector<AddressName>{{"10.0.0.7", ""}, {"192.168.1.2", ""}};
  };
  const std::string message = invalid_argument_of([&] { parse_uav_id_option("auto", 3, lookup); });
  EXPECT_THAT(message, HasSubstr("no name for this host's addresses (10.0.0.7, 192.168.1.2)"));
  EXPECT_THAT(message, HasSubstr("elsewhere give --id 1..3"));
  const std::string none = invalid_argument_of(
      [&] { parse_uav_id_option("auto", 3, [] { return std::vector<AddressName>{}; }); });
  EXPECT_THAT(none, HasSubstr("(none but loopback)"));
}

}  // namespace
}  // namespace skyweave
