#include "agent/semantics/type_table.h"

namespace gda::semantics {

namespace {
constexpr int kMaxTypeDepth = 64;  // deeper types are certainly malformed input
}

TypeTable::TypeTable() { truth_ = Atomic("t"); }

TypeId TypeTable::Atomic(std::string_view name) {
  auto it = atomic_index_.find(std::string(name));
  if (it != atomic_index_.end()) return it->second;
  TypeId id = static_cast<TypeId>(nodes_.size());
  nodes_.push_back(Node{std::string(name), kNoType, kNoType});
  atomic_index_.emplace(std::string(name), id);
  return id;
}

TypeId TypeTable::Function(TypeId arg, TypeId ret) {
  uint64_t key = (static_cast<uint64_t>(static_cast<uint32_t>(arg)) << 32) | static_cast<uint32_t>(ret);
  auto it = function_index_.find(key);
  if (it != function_index_.end()) return it->second;
  TypeId id = static_cast<TypeId>(nodes_.size());
  nodes_.push_back(Node{std::string(), arg, ret});
  function_index_.emplace(key, id);
  return id;
}

bool TypeTable::EndsInTruth(TypeId t) const {
  while (IsFunction(t)) t = Ret(t);
  return t == truth_;
}

int TypeTable::Arity(TypeId t) const {
  int n = 0;
  while (IsFunction(t)) {
    t = Ret(t);
    ++n;
  }
  return n;
}

Result<TypeId> TypeTable::Parse(std::string_view text) {
  size_t pos = 0;
  Result<TypeId> t = ParseAt(text, &pos, 0);
  if (!t.ok()) return t;
  if (pos != text.size()) {
    return Status::InvalidArgument("type '" + std::string(text) + "': unexpected text at column " +
                                   std::to_string(pos + 1));
  }
  return t;
}

Result<TypeId> TypeTable::ParseAt(std::string_view text, size_t* pos, int depth) {
  auto fail = [&](const std::string& what) {
    return Status::InvalidArgument("type '" + std::string(text) + "': " + what + " at column " +
                                   std::to_string(*pos + 1));
  };
  if (depth > kMaxTypeDepth) return fail("nested too deeply");
  if (*pos >= text.size()) return fail("expected a type");
  if (text[*pos] == '<') {
    ++*pos;
    Result<TypeId> arg = ParseAt(text, pos, depth + 1);
    if (!arg.ok()) return arg;
    if (*pos >= text.size() || text[*pos] != ',') return fail("expected ','");
    ++*pos;
    while (*pos < text.size() && text[*pos] == ' ') ++*pos;
    Result<TypeId> ret = ParseAt(text, pos, depth + 1);
    if (!ret.ok()) return ret;
    if (*pos >= text.size() || text[*pos] != '>') return fail("expected '>'");
    ++*pos;
    return Function(*arg, *ret);
  }
  size_t start = *pos;
  while (*pos < text.size() && IsNameChar(text[*pos])) ++*pos;
  if (*pos == start) return fail("expected a type name or '<'");
  return Atomic(text.substr(start, *pos - start));
}

std::string TypeTable::ToString(TypeId t) const {
  std::string out;
  Write(t, &out);
  return out;
}

void TypeTable::Write(TypeId t, std::string* out) const {
  if (t < 0 || static_cast<size_t>(t) >= nodes_.size()) {
    *out += "?";
    return;
  }
  const Node& n = nodes_[t];
  if (n.arg == kNoType) {
    *out += n.name;
    return;
  }
  *out += '<';
  Write(n.arg, out);
  *out += ',';
  Write(n.ret, out);
  *out += '>';
}

}  // namespace gda::semantics
