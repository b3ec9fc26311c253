// A list of symbol ids without repeats, in the order they were added, with
// a constant-time membership test. A sort unit's defs and uses are such
// lists; a PROCEDURE over whole arrays names every element (100,000 of them
// in a large model), where a search of the list for each new name made the
// checker's time grow as the square of the model.
//
// The membership test is an open-addressing table of the ids (linear
// probing, at most half full) rather than a node-based set: adding an id
// allocates nothing but the table's occasional doubling, and the list costs
// about 12 bytes per id instead of about 40.
#pragma once

#include <algorithm>
#include <cstdint>
#include <limits>
#include <vector>

namespace intgrl::lang {

class IdList {
 public:
  // Adds id (a symbol id, never negative) unless it is there already.
  void add(int id) {
    if ((ids_.size() + 1) * 2 > table_.size()) Grow();
    std::size_t slot = Probe(id);
    if (table_[slot] == id) return;
    table_[slot] = id;
    ids_.push_back(id);
  }
  bool contains(int id) const { return !table_.empty() && table_[Probe(id)] == id; }
  void erase(int id) {
    if (!contains(id)) return;
    std::erase(ids_, id);
    Rebuild();
  }
  template <typename Pred>
  void erase_if(Pred pred) {
    if (std::erase_if(ids_, pred) != 0) Rebuild();
  }

  std::vector<int>::const_iterator begin() const { return ids_.begin(); }
  std::vector<int>::const_iterator end() const { return ids_.end(); }
  std::size_t size() const { return ids_.size(); }
  bool empty() const { return ids_.empty(); }
  int front() const { return ids_.front(); }

 private:
  static constexpr int kEmpty = std::numeric_limits<int>::min();
  static constexpr std::size_t kFirstCapacity = 8;

  // The table index holding id, or the empty one where it would go. The
  // table is never full, so the probe ends.
  std::size_t Probe(int id) const {
    const std::size_t mask = table_.size() - 1;
    // Fibonacci hashing spreads the consecutive ids of an array's elements.
    std::size_t slot = (static_cast<std::uint64_t>(static_cast<std::uint32_t>(id)) * 0x9E3779B97F4A7C15ull >> 32) & mask;
    while (table_[slot] != kEmpty && table_[slot] != id) slot = (slot + 1) & mask;
    return slot;
  }
  void Grow() { Refill(std::max(kFirstCapacity, table_.size() * 2)); }
  // After an erase: the same capacity, the ids that are left.
  void Rebuild() { Refill(table_.size()); }
  void Refill(std::size_t capacity) {
    table_.assign(capacity, kEmpty);
    for (int id : ids_) table_[Probe(id)] = id;
  }

  std::vector<int> ids_;
  std::vector<int> table_;  // a power of two in size, or empty
};

}  // namespace intgrl::lang
