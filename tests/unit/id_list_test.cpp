// lang/id_list.h: a sort unit's defs and uses, a list of symbol ids without
// repeats in the order they were added. The expectations follow from that
// contract; the sizes pass the table's doubling many times.
#include "lang/id_list.h"

#include <gtest/gtest.h>

#include <vector>

namespace intgrl::lang {
namespace {

std::vector<int> Ids(const IdList& list) { return {list.begin(), list.end()}; }

TEST(IdList, KeepsTheFirstOfRepeatsInTheOrderAdded) {
  IdList list;
  for (int id : {5, 3, 5, 0, 3, 7}) list.add(id);
  EXPECT_EQ(Ids(list), (std::vector<int>{5, 3, 0, 7}));
  EXPECT_TRUE(list.contains(0));
  EXPECT_FALSE(list.contains(1));
  EXPECT_EQ(list.front(), 5);
}

TEST(IdList, AnEmptyListContainsNothing) {
  IdList list;
  EXPECT_TRUE(list.empty());
  EXPECT_FALSE(list.contains(0));
  list.erase(0);
  EXPECT_TRUE(list.empty());
}

// The consecutive ids of an array's elements, added twice, backwards the
// second time.
TEST(IdList, ManyConsecutiveIdsAreEachThereOnce) {
  IdList list;
  const int n = 100000;
  for (int id = 0; id < n; ++id) list.add(1000 + id);
  for (int id = n - 1; id >= 0; --id) list.add(1000 + id);
  ASSERT_EQ(list.size(), static_cast<std::size_t>(n));
  const std::vector<int> ids = Ids(list);
  for (int id = 0; id < n; ++id) ASSERT_EQ(ids[id], 1000 + id);
  EXPECT_TRUE(list.contains(1000));
  EXPECT_TRUE(list.contains(1000 + n - 1));
  EXPECT_FALSE(list.contains(999));
  EXPECT_FALSE(list.contains(1000 + n));
}

TEST(IdList, EraseAndEraseIfKeepTheOrderOfTheRest) {
  IdList list;
  for (int id = 0; id < 100; ++id) list.add(id * 7);
  list.erase(14);
  list.erase(15);  // not there
  list.erase_if([](int id) { return id % 2 == 1; });
  std::vector<int> expected;
  for (int id = 0; id < 100; ++id) {
    if (id * 7 != 14 && id * 7 % 2 == 0) expected.push_back(id * 7);
  }
  EXPECT_EQ(Ids(list), expected);
  EXPECT_FALSE(list.contains(14));
  EXPECT_FALSE(list.contains(7));
  EXPECT_TRUE(list.contains(28));
  list.add(7);  // erased ids can come back, at the end
  EXPECT_EQ(Ids(list).back(), 7);
  EXPECT_EQ(list.size(), expected.size() + 1);
}

}  // namespace
}  // namespace intgrl::lang
