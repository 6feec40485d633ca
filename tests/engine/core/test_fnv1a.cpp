// FNV-1a 64 against the published test vectors (Fowler, Noll, Vo; L. C. Noll, "FNV hash",
// isthe.com/chongo/tech/comp/fnv, test suite fnv64a): a changed constant or byte order would
// rename every cached fin table file and re-key every shared table.
#include <gtest/gtest.h>

#include "engine/core/fnv1a.hpp"

namespace spinfin {
namespace {

TEST(Fnv1a, PublishedTestVectors) {
  EXPECT_EQ(fnv1a64(""), 0xcbf29ce484222325ULL);
  EXPECT_EQ(fnv1a64("a"), 0xaf63dc4c8601ec8cULL);
  EXPECT_EQ(fnv1a64("foobar"), 0x85944171f73967e8ULL);
}

TEST(Fnv1a, ChainingIsConcatenation) {
  EXPECT_EQ(fnv1a64("bar", fnv1a64("foo")), fnv1a64("foobar"));
}

}  // namespace
}  // namespace spinfin
