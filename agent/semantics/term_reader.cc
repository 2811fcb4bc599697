#include "agent/semantics/term_reader.h"

#include <string>
#include <vector>

#include "agent/semantics/term_writer.h"

namespace gda::semantics {

namespace {

constexpr int kMaxDepth = 200;  // deeper input is malformed; keeps the stack bounded

class Reader {
 public:
  Reader(TermPool* pool, std::string_view text) : pool_(pool), text_(text) {}

  Result<TermId> ReadAll() {
    Result<TermId> t = ReadTermAt(0);
    if (!t.ok()) return t;
    SkipSpace();
    if (pos_ != text_.size()) return Fail("unexpected text after the term");
    return t;
  }

 private:
  struct Bound {
    std::string name;
    VarId var;
    TypeId type;
  };

  Status Fail(const std::string& what) const {
    return Status::InvalidArgument("term '" + std::string(text_) + "': " + what + " at column " +
                                   std::to_string(pos_ + 1));
  }
  void SkipSpace() {
    while (pos_ < text_.size() && (text_[pos_] == ' ' || text_[pos_] == '\t')) ++pos_;
  }
  bool Eat(char c) {
    SkipSpace();
    if (pos_ < text_.size() && text_[pos_] == c) {
      ++pos_;
      return true;
    }
    return false;
  }
  std::string Name() {
    SkipSpace();
    size_t start = pos_;
    while (pos_ < text_.size() && IsNameChar(text_[pos_])) ++pos_;
    return std::string(text_.substr(start, pos_ - start));
  }
  std::string Describe(TermId t) const { return "'" + WriteTerm(*pool_, t) + "'"; }

  Result<TermId> ReadTermAt(int depth) {
    if (depth > kMaxDepth) return Fail("term nested too deeply");
    size_t start = pos_;
    std::string name = Name();
    if (name.empty()) return Fail("expected a name, 'lambda' or 'and'");
    if (name == "lambda") return ReadLambda(depth);
    if (name == "and") return ReadAnd(depth);
    TermId head = Resolve(name);
    if (head == kNoTerm) {
      pos_ = start;
      SkipSpace();
      return Fail("unknown constant or variable '" + name + "'");
    }
    if (!Eat('(')) return head;
    std::vector<TermId> args;
    do {
      Result<TermId> a = ReadTermAt(depth + 1);
      if (!a.ok()) return a;
      args.push_back(*a);
    } while (Eat(','));
    if (!Eat(')')) return Fail("expected ',' or ')'");
    // Type-check argument by argument so the error names the culprit.
    TypeId t = pool_->type(head);
    for (size_t k = 0; k < args.size(); ++k) {
      TypeTable& types = pool_->types();
      if (!types.IsFunction(t)) {
        return Fail("'" + name + "' of type " + types.ToString(pool_->type(head)) + " takes " +
                    std::to_string(k) + " argument(s), got " + std::to_string(args.size()));
      }
      if (types.Arg(t) != pool_->type(args[k])) {
        return Fail("argument " + std::to_string(k + 1) + " of '" + name + "' should have type " +
                    types.ToString(types.Arg(t)) + ", but " + Describe(args[k]) + " has type " +
                    types.ToString(pool_->type(args[k])));
      }
      t = types.Ret(t);
    }
    return pool_->ApplyHead(head, args);
  }

  Result<TermId> ReadLambda(int depth) {
    std::string var = Name();
    if (!IsValidName(var)) return Fail("expected a variable name after 'lambda'");
    if (!Eat(':')) return Fail("expected ':' after the variable");
    SkipSpace();
    size_t type_start = pos_;
    int angle = 0;
    while (pos_ < text_.size()) {
      char c = text_[pos_];
      if (c == '<') ++angle;
      if (c == '>') --angle;
      if (c == '.' && angle == 0) break;
      ++pos_;
    }
    Result<TypeId> type = pool_->types().Parse(text_.substr(type_start, pos_ - type_start));
    if (!type.ok()) {
      pos_ = type_start;
      return Fail(type.status().message());
    }
    if (!Eat('.')) return Fail("expected '.' after the variable's type");
    if (!Eat('(')) return Fail("expected '(' before the lambda body");
    VarId v = pool_->InternVar(var);
    scope_.push_back(Bound{var, v, *type});
    Result<TermId> body = ReadTermAt(depth + 1);
    scope_.pop_back();
    if (!body.ok()) return body;
    if (!Eat(')')) return Fail("expected ')' after the lambda body");
    return pool_->Lambda(v, *type, *body);
  }

  Result<TermId> ReadAnd(int depth) {
    if (!Eat('(')) return Fail("expected '(' after 'and'");
    std::vector<TermId> parts;
    do {
      Result<TermId> a = ReadTermAt(depth + 1);
      if (!a.ok()) return a;
      parts.push_back(*a);
    } while (Eat(','));
    if (!Eat(')')) return Fail("expected ',' or ')' in 'and'");
    if (parts.size() < 2) return Fail("'and' needs at least two conjuncts");
    TypeTable& types = pool_->types();
    for (TermId p : parts) {
      if (pool_->type(p) != pool_->type(parts[0])) {
        return Fail("conjuncts of 'and' differ in type: " + Describe(parts[0]) + " is " +
                    types.ToString(pool_->type(parts[0])) + ", " + Describe(p) + " is " +
                    types.ToString(pool_->type(p)));
      }
    }
    if (!types.EndsInTruth(pool_->type(parts[0]))) {
      return Fail("'and' conjoins truth values or predicates, not " + types.ToString(pool_->type(parts[0])));
    }
    return pool_->And(parts);
  }

  TermId Resolve(const std::string& name) {
    for (auto it = scope_.rbegin(); it != scope_.rend(); ++it) {
      if (it->name == name) return pool_->Var(it->var, it->type);
    }
    auto c = pool_->ontology().Find(name);
    if (c) return pool_->Const(*c);
    return kNoTerm;
  }

  TermPool* pool_;
  std::string_view text_;
  size_t pos_ = 0;
  std::vector<Bound> scope_;
};

}  // namespace

Result<TermId> ReadTerm(TermPool* pool, std::string_view text) {
  Reader reader(pool, text);
  return reader.ReadAll();
}

}  // namespace gda::semantics
