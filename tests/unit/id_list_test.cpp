// lang/id_list.h: a sort unit's defs and uses, a list of symbol ids without
// repeats in the order they were added. The expectations follow from that
// contract; the sizes pass the table's doubling many times, and the bitmap
// that a long list of close ids uses instead (from 1,024 ids).
#include "lang/id_list.h"

#include <gtest/gtest.h>

#include <random>
#include <set>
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

// An array's elements and then ids far from them: the bitmap over the
// elements gives way to the table, and back to a bitmap when the list has
// doubled and its ids are close enough again; nothing is lost or repeated.
TEST(IdList, IdsFarApartAfterCloseOnesKeepTheListWhole) {
  IdList list;
  std::vector<int> expected;
  for (int id = 0; id < 5000; ++id) {
    list.add(50000 + id);
    expected.push_back(50000 + id);
  }
  list.add(2000000000);  // beyond 32 bits per id of the span
  list.add(3);           // below the bitmap's start
  expected.push_back(2000000000);
  expected.push_back(3);
  for (int id = 0; id < 5000; ++id) list.add(50000 + id);  // all there already
  EXPECT_EQ(Ids(list), expected);
  EXPECT_TRUE(list.contains(2000000000));
  EXPECT_TRUE(list.contains(3));
  EXPECT_FALSE(list.contains(4));
  EXPECT_FALSE(list.contains(49999));
  list.erase(2000000000);
  list.erase(50000 + 17);
  EXPECT_FALSE(list.contains(2000000000));
  EXPECT_FALSE(list.contains(50000 + 17));
  EXPECT_TRUE(list.contains(50000 + 18));
  EXPECT_EQ(list.size(), expected.size() - 2);
}

// Against an independent model (a std::set for membership, a vector for the
// order): random adds, mostly within an array-like range, some far off,
// erases and erase_ifs, with every membership compared.
TEST(IdList, AgreesWithASetAndAVectorOnRandomUse) {
  std::mt19937 rng(16);
  for (int trial = 0; trial < 40; ++trial) {
    IdList list;
    std::set<int> in;
    std::vector<int> order;
    const int base = static_cast<int>(rng() % 1000000);
    const int spread = 1 + static_cast<int>(rng() % 50000);
    const int adds = static_cast<int>(rng() % 8000);
    for (int i = 0; i < adds; ++i) {
      const unsigned draw = rng() % 100;
      if (draw == 99 && !order.empty()) {
        const int gone = order[rng() % order.size()];
        list.erase(gone);
        in.erase(gone);
        std::erase(order, gone);
        continue;
      }
      if (draw == 98) {
        const int residue = static_cast<int>(rng() % 5);
        auto odd_one = [&](int id) { return id % 5 == residue; };
        list.erase_if(odd_one);
        std::erase_if(order, odd_one);
        std::erase_if(in, odd_one);
        continue;
      }
      const int id = draw < 60   ? base + i % spread
                     : draw < 95 ? base + static_cast<int>(rng() % spread)
                                 : static_cast<int>(rng() % 2000000000);
      list.add(id);
      if (in.insert(id).second) order.push_back(id);
    }
    ASSERT_EQ(Ids(list), order) << "trial " << trial;
    for (int id : order) ASSERT_TRUE(list.contains(id)) << "trial " << trial;
    for (int k = 0; k < 2000; ++k) {
      const int id = k % 2 == 0 ? base - 10 + static_cast<int>(rng() % (spread + 20))
                                : static_cast<int>(rng() % 2000000000);
      ASSERT_EQ(list.contains(id), in.count(id) > 0) << "trial " << trial << ", id " << id;
    }
  }
}

}  // namespace
}  // namespace intgrl::lang
