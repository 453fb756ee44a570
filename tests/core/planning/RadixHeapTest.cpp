// The monotone priority queue of the coarse A*: pops in key order under Dijkstra-like use
// (every push at or above the last popped key), lifts keys below the last popped one.
#include "camctl/planning/RadixHeap.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <vector>

using camctl::RadixHeap;

TEST(RadixHeap, PopsInKeyOrderWhilePushesFollowThePoppedKey) {
  std::mt19937 random(2);
  std::uniform_real_distribution<double> step(0.0, 1e6);
  std::uniform_int_distribution<int> pushes(0, 4);
  RadixHeap<int> heap;
  std::vector<double> reference;  // the same multiset of keys, kept sorted
  heap.push(0.0, 0);
  reference.push_back(0.0);
  double last = 0.0;
  int popped = 0;
  while (!heap.empty()) {
    const auto [key, value] = heap.pop();
    ASSERT_EQ(key, reference.front());
    reference.erase(reference.begin());
    EXPECT_GE(key, last);
    last = key;
    if (++popped > 20000) continue;
    for (int k = pushes(random); k-- > 0;) {
      const double next = last + (k == 0 ? 0.0 : step(random));  // ties too
      heap.push(next, value + 1);
      reference.insert(std::upper_bound(reference.begin(), reference.end(), next), next);
    }
    EXPECT_EQ(heap.size(), reference.size());
  }
  EXPECT_GT(popped, 20000);
}

TEST(RadixHeap, KeysBelowTheLastPoppedAreQueuedAtIt) {
  RadixHeap<char> heap;
  heap.push(5.0, 'a');
  heap.push(9.0, 'b');
  EXPECT_EQ(heap.pop().second, 'a');
  heap.push(4.999999, 'c');  // rounding in g + h
  heap.push(-1.0, 'd');
  EXPECT_EQ(heap.pop().first, 5.0);
  EXPECT_EQ(heap.pop().first, 5.0);
  EXPECT_EQ(heap.pop(), std::make_pair(9.0, 'b'));
  EXPECT_TRUE(heap.empty());
  heap.push(std::numeric_limits<double>::infinity(), 'e');
  heap.push(1.0, 'f');
  EXPECT_EQ(heap.pop().second, 'f');
  EXPECT_EQ(heap.pop().second, 'e');
  heap.clear();
  heap.push(0.5, 'g');
  EXPECT_EQ(heap.pop().first, 0.5);
}
