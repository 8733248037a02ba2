#include "algorithms/orm/stable_sort_by_key.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

namespace oabench::orm {
namespace {

struct Item {
  double key;
  int input_index;
  bool operator==(const Item&) const = default;
};

// Seeded inputs of every length up to 3000 in a few shapes: ArcOptimum's (pseudo-angles in
// [-2, 2] with a run of exactly -2, the wrapped arcs), many exact ties, keys that share their top
// 32 bits (differ below 2^-20 relative), and magnitudes from 1e-300 to 1e300 of both signs.
std::vector<Item> Input(std::mt19937_64& rng, int n, int shape) {
  std::uniform_real_distribution<double> pseudo_angle(-2.0, 2.0);
  std::uniform_int_distribution<int> small(0, 7);
  std::uniform_real_distribution<double> unit(0.0, 1.0), exponent(-300.0, 300.0);
  std::vector<Item> items;
  for (int i = 0; i < n; ++i) {
    double key = 0.0;
    switch (shape) {
      case 0:
        key = small(rng) == 0 ? -2.0 : pseudo_angle(rng);
        break;
      case 1:
        key = small(rng) - 3.5;
        break;
      case 2:
        key = 1.0 + 1e-9 * unit(rng);
        break;
      default:
        key = (small(rng) % 2 == 0 ? -1.0 : 1.0) * std::pow(10.0, exponent(rng));
        break;
    }
    items.push_back({key, i});
  }
  return items;
}

TEST(StableSortByKeyTest, EqualsStdStableSortOnSeededInputsOfEveryShape) {
  std::mt19937_64 rng(11);
  std::vector<Item> scratch;
  int inputs = 0;
  for (int shape = 0; shape < 4; ++shape) {
    for (int n : {0, 1, 2, 47, 48, 49, 50, 100, 257, 600, 1000, 3000}) {
      for (int repeat = 0; repeat < 5; ++repeat) {
        std::vector<Item> items = Input(rng, n, shape);
        std::vector<Item> expected = items;
        std::stable_sort(expected.begin(), expected.end(),
                         [](const Item& a, const Item& b) { return a.key < b.key; });
        StableSortByKey(&items, &scratch, [](const Item& item) { return item.key; });
        ASSERT_EQ(items, expected) << "shape " << shape << " n " << n;
        ++inputs;
      }
    }
  }
  EXPECT_EQ(inputs, 4 * 12 * 5);
}

// -0.0 == +0.0, so they are ties and keep their input order, on both paths (insertion only,
// and radix passes).
TEST(StableSortByKeyTest, ZerosOfBothSignsAreTies) {
  for (int n : {20, 100}) {
    std::vector<Item> items;
    for (int i = 0; i < n; ++i) items.push_back({i % 2 == 0 ? 0.0 : -0.0, i});
    items.push_back({-1.0, n});
    std::vector<Item> scratch;
    StableSortByKey(&items, &scratch, [](const Item& item) { return item.key; });
    EXPECT_EQ(items[0].input_index, n);
    for (int i = 1; i <= n; ++i) EXPECT_EQ(items[i].input_index, i - 1) << n;
  }
}

}  // namespace
}  // namespace oabench::orm
