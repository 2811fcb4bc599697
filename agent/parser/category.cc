#include "agent/parser/category.h"

namespace gda::parser {

namespace {
constexpr int kMaxCategoryDepth = 32;
bool IsAtomChar(char c) {
  return (c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '_';
}
}  // namespace

uint64_t StableStringHash(std::string_view s) {
  uint64_t h = 1469598103934665603ULL;
  for (unsigned char c : s) {
    h ^= c;
    h *= 1099511628211ULL;
  }
  return h;
}

CategoryId CategoryTable::Atomic(std::string_view name) {
  std::string text(name);
  auto it = index_.find(text);
  if (it != index_.end()) return it->second;
  CategoryId id = static_cast<CategoryId>(nodes_.size());
  nodes_.push_back(Node{Slash::kNone, kNoCategory, kNoCategory, text, StableStringHash(text)});
  index_.emplace(text, id);
  return id;
}

CategoryId CategoryTable::Complex(CategoryId result, Slash slash, CategoryId arg) {
  const uint64_t key = (static_cast<uint64_t>(static_cast<uint32_t>(result)) << 32) |
                       (static_cast<uint64_t>(static_cast<uint32_t>(arg)) << 1) | (slash == Slash::kForward ? 1 : 0);
  if (auto found = complex_index_.find(key); found != complex_index_.end()) return found->second;
  // Left-associative text: the result needs no parentheses, a complex argument does.
  std::string text = nodes_[result].text;
  text += slash == Slash::kForward ? '/' : '\\';
  if (IsAtomic(arg)) {
    text += nodes_[arg].text;
  } else {
    text += "(" + nodes_[arg].text + ")";
  }
  auto it = index_.find(text);
  if (it != index_.end()) return complex_index_[key] = it->second;
  CategoryId id = static_cast<CategoryId>(nodes_.size());
  nodes_.push_back(Node{slash, result, arg, text, StableStringHash(text)});
  index_.emplace(text, id);
  complex_index_[key] = id;
  return id;
}

std::string CategoryTable::ToString(CategoryId c) const {
  if (c < 0 || static_cast<size_t>(c) >= nodes_.size()) return "?";
  return nodes_[c].text;
}

Result<CategoryId> CategoryTable::Parse(std::string_view text) {
  size_t pos = 0;
  Result<CategoryId> c = ParseAt(text, &pos, 0);
  if (!c.ok()) return c;
  if (pos != text.size()) {
    return Status::InvalidArgument("category '" + std::string(text) + "': unexpected '" +
                                   std::string(1, text[pos]) + "' at column " + std::to_string(pos + 1));
  }
  return c;
}

Result<CategoryId> CategoryTable::ParseAt(std::string_view text, size_t* pos, int depth) {
  Result<CategoryId> left = ParsePrimary(text, pos, depth);
  if (!left.ok()) return left;
  CategoryId c = *left;
  while (*pos < text.size() && (text[*pos] == '/' || text[*pos] == '\\')) {
    Slash s = text[*pos] == '/' ? Slash::kForward : Slash::kBackward;
    ++*pos;
    Result<CategoryId> right = ParsePrimary(text, pos, depth);
    if (!right.ok()) return right;
    c = Complex(c, s, *right);
  }
  return c;
}

Result<CategoryId> CategoryTable::ParsePrimary(std::string_view text, size_t* pos, int depth) {
  auto fail = [&](const std::string& what) {
    return Status::InvalidArgument("category '" + std::string(text) + "': " + what + " at column " +
                                   std::to_string(*pos + 1));
  };
  if (depth > kMaxCategoryDepth) return fail("nested too deeply");
  if (*pos < text.size() && text[*pos] == '(') {
    ++*pos;
    Result<CategoryId> inner = ParseAt(text, pos, depth + 1);
    if (!inner.ok()) return inner;
    if (*pos >= text.size() || text[*pos] != ')') return fail("expected ')'");
    ++*pos;
    return inner;
  }
  size_t start = *pos;
  while (*pos < text.size() && IsAtomChar(text[*pos])) ++*pos;
  if (*pos == start) return fail("expected a category name or '('");
  return Atomic(text.substr(start, *pos - start));
}

}  // namespace gda::parser
