// A list of symbol ids without repeats, in the order they were added, with
// a constant-time membership test. A sort unit's defs and uses are such
// lists; a PROCEDURE over whole arrays names every element (100,000 of them
// in a large model), where a search of the list for each new name made the
// checker's time grow as the square of the model.
//
// The membership test is an open-addressing table of the ids (linear
// probing, at most half full) rather than a node-based set: adding an id
// allocates nothing but the table's occasional doubling, and the list costs
// about 12 bytes per id instead of about 40. A long list of ids close
// together (an array's elements are consecutive symbols) tests membership
// in a bitmap over the range its ids span instead: a bit test and set per
// id where the table hashed and probed (about 100 instructions per id, 8
// per whole-array use of an element in the heat equation's PROCEDURE), and
// a bit per id of the range where the table took 8 bytes per id.
#pragma once

#include <algorithm>
#include <bit>
#include <cstdint>
#include <limits>
#include <vector>

namespace intgrl::lang {

class IdList {
 public:
  // Adds id (a symbol id, never negative) unless it is there already.
  void add(int id) {
    if (!dense() && (ids_.size() + 1) * 2 > table_.size()) Grow();
    if (dense()) {
      if (AddDense(id)) return;
      LeaveDense();
    }
    std::size_t slot = Probe(id);
    if (table_[slot] == id) return;
    table_[slot] = id;
    ids_.push_back(id);
    Span(id);
  }
  bool contains(int id) const {
    if (dense()) return InWindow(id) && TestBit(id);
    return !table_.empty() && table_[Probe(id)] == id;
  }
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
  // The bitmap is taken for lists of this many ids or more whose ids span
  // at most kBitsPerId bits per id (4 bytes per id at most, the table's 8
  // at least); below that the table is small anyway.
  static constexpr std::size_t kDenseFrom = 1024;
  static constexpr std::int64_t kBitsPerId = 32;

  // The table index holding id, or the empty one where it would go. The
  // table is never full, so the probe ends.
  std::size_t Probe(int id) const {
    const std::size_t mask = table_.size() - 1;
    // Fibonacci hashing spreads the consecutive ids of an array's elements.
    std::size_t slot = (static_cast<std::uint64_t>(static_cast<std::uint32_t>(id)) * 0x9E3779B97F4A7C15ull >> 32) & mask;
    while (table_[slot] != kEmpty && table_[slot] != id) slot = (slot + 1) & mask;
    return slot;
  }
  void Grow() {
    if (ids_.size() + 1 >= kDenseFrom && DenseEnough(low_, high_)) {
      EnterDense();
      return;
    }
    Refill(std::max(kFirstCapacity, table_.size() * 2));
  }
  // After an erase: the same representation, the ids that are left (low_
  // and high_ may then bound more than the ids: they stay bounds).
  void Rebuild() {
    if (dense()) {
      SetWindow(low_, high_);
    } else {
      Refill(table_.size());
    }
  }
  void Refill(std::size_t capacity) {
    table_.assign(capacity, kEmpty);
    low_ = std::numeric_limits<int>::max();
    high_ = -1;
    for (int id : ids_) {
      table_[Probe(id)] = id;
      Span(id);
    }
  }
  // low_ and high_ bound the ids added (kept in both representations).
  void Span(int id) {
    low_ = std::min(low_, id);
    high_ = std::max(high_, id);
  }
  bool DenseEnough(int low, int high) const {
    if (high < low) return false;
    return static_cast<std::int64_t>(high) - low + 1 <= kBitsPerId * static_cast<std::int64_t>(ids_.size() + 1);
  }

  bool dense() const { return !words_.empty(); }
  bool InWindow(int id) const {
    return id >= base_ && static_cast<std::size_t>(id - base_) < 64 * words_.size();
  }
  bool TestBit(int id) const {
    const auto bit = static_cast<std::size_t>(id - base_);
    return (words_[bit / 64] >> (bit % 64) & 1u) != 0;
  }
  void SetBit(int id) {
    const auto bit = static_cast<std::size_t>(id - base_);
    words_[bit / 64] |= std::uint64_t{1} << (bit % 64);
  }
  // Adds id in the bitmap, widening it if the ids stay close enough; false
  // if they would not (then the table takes over, with room for one more).
  bool AddDense(int id) {
    if (!InWindow(id)) {
      const int low = std::min(low_, id), high = std::max(high_, id);
      if (!DenseEnough(low, high)) return false;
      SetWindow(low, high);
    }
    if (TestBit(id)) return true;
    SetBit(id);
    Span(id);
    ids_.push_back(id);
    return true;
  }
  void EnterDense() {
    table_.clear();
    table_.shrink_to_fit();
    SetWindow(low_, high_);
  }
  void LeaveDense() {
    words_.clear();
    words_.shrink_to_fit();
    Refill(std::max(kFirstCapacity, std::bit_ceil(2 * (ids_.size() + 1))));
  }
  // A bitmap over [low, high] and half as much again on each side (so that
  // ids added one past the end, or before the start, seldom rebuild it),
  // set from the ids.
  void SetWindow(int low, int high) {
    const std::int64_t margin = (static_cast<std::int64_t>(high) - low + 1) / 2;
    base_ = static_cast<int>(std::max<std::int64_t>(0, low - margin)) / 64 * 64;
    const std::int64_t top = static_cast<std::int64_t>(high) + margin;
    words_.assign(static_cast<std::size_t>((top - base_) / 64 + 1), 0);
    for (int id : ids_) SetBit(id);
  }

  std::vector<int> ids_;
  std::vector<int> table_;  // a power of two in size, or empty
  std::vector<std::uint64_t> words_;  // the bitmap from base_, or empty
  int base_ = 0;
  int low_ = std::numeric_limits<int>::max();
  int high_ = -1;
};

}  // namespace intgrl::lang
