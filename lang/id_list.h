// A list of symbol ids without repeats, in the order they were added, with
// a constant-time membership test. A sort unit's defs and uses are such
// lists; a PROCEDURE over whole arrays names every element (100,000 of them
// in a large model), where a search of the list for each new name made the
// checker's time grow as the square of the model.
#pragma once

#include <unordered_set>
#include <vector>

namespace intgrl::lang {

class IdList {
 public:
  // Adds id unless it is there already.
  void add(int id) {
    if (members_.insert(id).second) ids_.push_back(id);
  }
  bool contains(int id) const { return members_.contains(id); }
  void erase(int id) {
    if (members_.erase(id) != 0) std::erase(ids_, id);
  }
  template <typename Pred>
  void erase_if(Pred pred) {
    std::erase_if(ids_, [&](int id) {
      if (!pred(id)) return false;
      members_.erase(id);
      return true;
    });
  }

  std::vector<int>::const_iterator begin() const { return ids_.begin(); }
  std::vector<int>::const_iterator end() const { return ids_.end(); }
  std::size_t size() const { return ids_.size(); }
  bool empty() const { return ids_.empty(); }
  int front() const { return ids_.front(); }

 private:
  std::vector<int> ids_;
  std::unordered_set<int> members_;
};

}  // namespace intgrl::lang
