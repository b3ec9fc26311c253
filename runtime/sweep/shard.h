// --shard K/N: the K-th of N interleaved slices of a run list, for job
// arrays. Point i (0-based) belongs to shard (i mod N) + 1, so every shard
// gets points from the whole list (a slow corner of the grid is spread over
// all of them) and the shards of one list together hold each point once.
#pragma once

#include <string>

namespace intgrl::sweep {

struct Shard {
  long long index = 1;  // K, 1-based
  long long count = 1;  // N

  bool Contains(long long point) const { return point % count == index - 1; }
};

// "3/8" -> {3, 8}; false, with `error` set, unless 1 <= K <= N.
bool ParseShard(const std::string& text, Shard& out, std::string& error);

}  // namespace intgrl::sweep
