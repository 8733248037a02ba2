#pragma once

// A stable sort by a double key for the ORM's hot loops: ArcOptimum sorts the (start key, index)
// pairs of hundreds of arc intervals per call in closed scenes (where std::sort's mispredicted
// compares took 5-13% of an episode's time), and the tunnel check a cluster's points by angle.
// Least-significant-digit radix passes over the top 32 bits of an order-preserving integer image
// of the key, then one insertion pass on the full key to order what those bits left tied. The
// result is std::stable_sort's by `<` on the key: ties keep their input order (std::sort leaves
// it unspecified). No allocation once `scratch` and the caller's vector have reached their size.

#include <array>
#include <bit>
#include <cstdint>
#include <vector>

namespace oabench::orm {

namespace stable_sort_detail {

// Unsigned integers in the order of the doubles (NaN excepted): flip every bit of a negative
// number, only the sign bit of a positive one. Adding +0 turns -0 into +0, so the two zeros,
// equal as doubles, are ties here too.
inline std::uint64_t OrderedBits(double x) {
  const std::uint64_t bits = std::bit_cast<std::uint64_t>(x + 0.0);
  return (bits >> 63) != 0 ? ~bits : bits | (std::uint64_t{1} << 63);
}

}  // namespace stable_sort_detail

// Sorts `items` by key_of(item) (a double, not NaN), ascending and stable. `scratch` is working
// space, overwritten.
template <class T, class KeyOf>
void StableSortByKey(std::vector<T>* items, std::vector<T>* scratch, KeyOf key_of) {
  std::vector<T>& v = *items;
  const size_t n = v.size();
  // Insertion sort: the whole job for short inputs, the tie-break for long ones (after the
  // radix passes only keys that share their top 32 bits can be out of order, and they are
  // neighbours).
  auto insertion_pass = [&] {
    for (size_t i = 1; i < n; ++i) {
      if (!(key_of(v[i]) < key_of(v[i - 1]))) continue;
      T item = v[i];
      const double key = key_of(item);
      size_t j = i;
      for (; j > 0 && key < key_of(v[j - 1]); --j) v[j] = v[j - 1];
      v[j] = item;
    }
  };
  constexpr size_t kInsertionMax = 48;
  if (n <= kInsertionMax) {
    insertion_pass();
    return;
  }
  // One histogram per byte of the top 32 bits, all from one read of the keys.
  std::array<std::array<std::uint32_t, 256>, 4> counts{};
  for (const T& item : v) {
    const auto top =
        static_cast<std::uint32_t>(stable_sort_detail::OrderedBits(key_of(item)) >> 32);
    for (int d = 0; d < 4; ++d) ++counts[d][(top >> (8 * d)) & 0xff];
  }
  scratch->resize(n);
  std::vector<T>* from = items;
  std::vector<T>* to = scratch;
  for (int d = 0; d < 4; ++d) {
    std::array<std::uint32_t, 256>& count = counts[d];
    // A digit every key shares orders nothing: skip its pass.
    const auto top_of_first =
        static_cast<std::uint32_t>(stable_sort_detail::OrderedBits(key_of((*from)[0])) >> 32);
    if (count[(top_of_first >> (8 * d)) & 0xff] == n) continue;
    std::uint32_t start = 0;
    for (std::uint32_t& c : count) {
      const std::uint32_t here = c;
      c = start;
      start += here;
    }
    for (const T& item : *from) {
      const auto top =
          static_cast<std::uint32_t>(stable_sort_detail::OrderedBits(key_of(item)) >> 32);
      (*to)[count[(top >> (8 * d)) & 0xff]++] = item;
    }
    std::swap(from, to);
  }
  if (from != items) items->swap(*scratch);
  insertion_pass();
}

}  // namespace oabench::orm
