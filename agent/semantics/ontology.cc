#include "agent/semantics/ontology.h"

#include <fstream>
#include <sstream>

#include "agent/util/strings.h"

namespace gda::semantics {

bool IsValidName(std::string_view name) {
  if (name.empty() || name == "lambda" || name == "and") return false;
  for (char c : name) {
    if (!IsNameChar(c)) return false;
  }
  return true;
}

Result<Ontology> Ontology::Load(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return Status::IoError("cannot open ontology file " + path);
  std::stringstream ss;
  ss << in.rdbuf();
  return Parse(ss.str(), path);
}

Result<Ontology> Ontology::Parse(std::string_view text, const std::string& source) {
  Ontology ont;
  int line_no = 0;
  for (const std::string& raw : Split(text, '\n')) {
    ++line_no;
    std::string_view line = Trim(raw);
    if (line.empty() || line[0] == '#') continue;
    bool commutative = false;
    if (line[0] == '*') {
      commutative = true;
      line = Trim(line.substr(1));
    }
    size_t colon = line.find(':');
    if (colon == std::string_view::npos) {
      return Status::AtLine(source, line_no, "expected 'name:type', got '" + std::string(line) + "'");
    }
    std::string_view name = Trim(line.substr(0, colon));
    std::string_view type_text = Trim(line.substr(colon + 1));
    if (!IsValidName(name)) {
      return Status::AtLine(source, line_no, "invalid constant name '" + std::string(name) + "'");
    }
    Result<TypeId> type = ont.types_.Parse(type_text);
    if (!type.ok()) return Status::AtLine(source, line_no, type.status().message());
    if (commutative && ont.types_.Arity(*type) != 2) {
      return Status::AtLine(source, line_no,
                            "commutative constant '" + std::string(name) + "' must take two arguments");
    }
    Result<ConstId> id = ont.Add(name, *type, commutative);
    if (!id.ok()) return Status::AtLine(source, line_no, id.status().message());
  }
  return ont;
}

Result<ConstId> Ontology::Add(std::string_view name, TypeId type, bool commutative) {
  if (!IsValidName(name)) return Status::InvalidArgument("invalid constant name '" + std::string(name) + "'");
  auto it = index_.find(std::string(name));
  if (it != index_.end()) {
    const Constant& c = constants_[it->second];
    if (c.type != type || c.commutative != commutative) {
      return Status::InvalidArgument("constant '" + std::string(name) + "' redeclared as " +
                                     types_.ToString(type) + ", was " + types_.ToString(c.type));
    }
    return it->second;
  }
  ConstId id = static_cast<ConstId>(constants_.size());
  constants_.push_back(Constant{std::string(name), type, commutative});
  index_.emplace(std::string(name), id);
  return id;
}

std::optional<ConstId> Ontology::Find(std::string_view name) const {
  auto it = index_.find(std::string(name));
  if (it == index_.end()) return std::nullopt;
  return it->second;
}

std::optional<ConstId> Ontology::ChoiceFor(TypeId entity) const {
  for (size_t i = 0; i < constants_.size(); ++i) {
    TypeId t = constants_[i].type;
    if (!types_.IsFunction(t) || types_.Ret(t) != entity) continue;
    TypeId pred = types_.Arg(t);
    if (types_.IsFunction(pred) && types_.Arg(pred) == entity && types_.Ret(pred) == types_.truth()) {
      return static_cast<ConstId>(i);
    }
  }
  return std::nullopt;
}

std::string Ontology::ToString() const {
  std::string out;
  for (const Constant& c : constants_) {
    if (c.commutative) out += '*';
    out += c.name + ":" + types_.ToString(c.type) + "\n";
  }
  return out;
}

}  // namespace gda::semantics
