// Status names (engine/core/status.hpp) read back to the same status: history files and merged
// CSVs are parsed through status_named, so a status missing from all_statuses would be read as
// unknown and a resumed optimization would lose its candidates' validity.
#include <gtest/gtest.h>

#include <algorithm>
#include <set>
#include <string>

#include "engine/core/status.hpp"

namespace spinfin {
namespace {

TEST(StatusNames, EveryStatusRoundTripsAndNamesAreDistinct) {
  std::set<std::string> names;
  for (Status s : all_statuses) {
    const auto back = status_named(status_name(s));
    ASSERT_TRUE(back.has_value()) << status_name(s);
    EXPECT_EQ(*back, s) << status_name(s);
    names.emplace(status_name(s));
  }
  EXPECT_EQ(names.size(), all_statuses.size());
  // The list covers the enum: the enumerators are 0..N-1 and the last one is in the list.
  for (std::size_t k = 0; k < all_statuses.size(); ++k)
    EXPECT_NE(std::find(all_statuses.begin(), all_statuses.end(), static_cast<Status>(k)), all_statuses.end()) << k;
  EXPECT_EQ(status_name(static_cast<Status>(all_statuses.size())), "error")
      << "an enumerator past the list: add it to all_statuses";
  EXPECT_FALSE(status_named("bogus").has_value());
}

// The order of the flags (docs/resonance-metrics.md, "What each flag does"): the leeward body
// pressure held at its floor is as mild as a leeward fin face at vacuum (what it replaces is
// below 0.7% of the windward pressure where the shipped flights meet it), milder than a
// detached fin shock, which is milder than a subsonic surface and a clamped table.
TEST(StatusSeverity, LeewardFloorIsMildAndATableEdgeWorst) {
  EXPECT_EQ(status_severity(Status::leeward_expansion_limit), status_severity(Status::vacuum_limit));
  EXPECT_EQ(worse_status(Status::leeward_expansion_limit, Status::detached), Status::detached);
  EXPECT_EQ(worse_status(Status::detached, Status::leeward_expansion_limit), Status::detached);
  EXPECT_EQ(worse_status(Status::leeward_expansion_limit, Status::vacuum_limit), Status::leeward_expansion_limit);  // tie: the first
  EXPECT_EQ(worse_status(Status::subsonic_surface, Status::outside_table), Status::outside_table);
  EXPECT_GT(status_severity(Status::subsonic_surface), status_severity(Status::detached));
  EXPECT_GT(status_severity(Status::leeward_expansion_limit), status_severity(Status::ok));
}

}  // namespace
}  // namespace spinfin
