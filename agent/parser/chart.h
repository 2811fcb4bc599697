// The CKY chart of one parse: every item built (category, meaning, inside
// score, back-pointers) and, per span, the items kept after beam pruning,
// grouped by category so combinators look up partners by category. Owned by
// a ParseResult; not thread-safe.
#ifndef GDA_AGENT_PARSER_CHART_H_
#define GDA_AGENT_PARSER_CHART_H_

#include <cstdint>
#include <vector>

#include "agent/parser/category.h"
#include "agent/parser/features.h"
#include "agent/semantics/term_pool.h"

namespace gda::parser {

struct ChartItem {
  CategoryId category = kNoCategory;
  semantics::TermId term = semantics::kNoTerm;       // as built, for printing
  semantics::TermId canonical = semantics::kNoTerm;  // for equality and dedup
  double score = 0;                                  // inside score
  int32_t left = -1;   // child items (unary rules use left only)
  int32_t right = -1;
  int32_t entry = -1;  // leaves: lexicon entry index, or -2 - k for extra entry k
  uint64_t entry_key = 0;   // leaves: the entry's feature key
  float similarity = 1.0f;  // borrowed leaves
  // Borrowed leaves: how many other neighbours give the token this category
  // with another meaning.
  int16_t rivals = 0;
  int16_t begin = 0;
  int16_t end = 0;
  Rule rule = Rule::kLexical;
};

class Chart {
 public:
  struct Group {
    CategoryId category;
    int32_t first;  // into cell_items_
    int32_t count;
  };
  struct Cell {
    int32_t group_first = 0;
    int32_t group_count = 0;
  };

  void Reset(int n) {
    n_ = n;
    items_.clear();
    cell_items_.clear();
    groups_.clear();
    cells_.assign(static_cast<size_t>(n) * (n + 1), Cell());
  }
  int size() const { return n_; }
  Cell& cell(int begin, int end) { return cells_[static_cast<size_t>(begin) * (n_ + 1) + end]; }
  const Cell& cell(int begin, int end) const { return cells_[static_cast<size_t>(begin) * (n_ + 1) + end]; }
  const Group& group(int32_t g) const { return groups_[g]; }
  int32_t item_at(int32_t slot) const { return cell_items_[slot]; }
  const ChartItem& item(int32_t i) const { return items_[i]; }
  const std::vector<ChartItem>& items() const { return items_; }

  // Stores kept items of cell [begin, end), already sorted by category then
  // score, as that cell's groups.
  void Commit(int begin, int end, const std::vector<ChartItem>& kept) {
    Cell& c = cell(begin, end);
    c.group_first = static_cast<int32_t>(groups_.size());
    c.group_count = 0;
    for (const ChartItem& it : kept) {
      int32_t id = static_cast<int32_t>(items_.size());
      items_.push_back(it);
      if (c.group_count == 0 || groups_.back().category != it.category) {
        groups_.push_back(Group{it.category, static_cast<int32_t>(cell_items_.size()), 0});
        ++c.group_count;
      }
      cell_items_.push_back(id);
      ++groups_.back().count;
    }
  }
  // Stores an item that belongs to no cell (a child kept by a unary rule).
  int32_t AddHidden(const ChartItem& it) {
    items_.push_back(it);
    return static_cast<int32_t>(items_.size()) - 1;
  }
  // Visits the ids of the items kept in a cell.
  template <typename F>
  void ForEachItem(int begin, int end, F&& f) const {
    const Cell& c = cell(begin, end);
    for (int32_t g = c.group_first; g < c.group_first + c.group_count; ++g) {
      for (int32_t s = groups_[g].first; s < groups_[g].first + groups_[g].count; ++s) f(cell_items_[s]);
    }
  }

 private:
  int n_ = 0;
  std::vector<ChartItem> items_;
  std::vector<int32_t> cell_items_;
  std::vector<Group> groups_;
  std::vector<Cell> cells_;
};

}  // namespace gda::parser

#endif  // GDA_AGENT_PARSER_CHART_H_
