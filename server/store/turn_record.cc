#include "server/store/turn_record.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <map>
#include <vector>

namespace gda::store {
namespace {

using Json = nlohmann::json;

// Four significant digits: a mass or a confidence means no more.
std::string Rounded(double v) {
  if (!std::isfinite(v)) return "null";
  char buf[32];
  // As printf's %.4g (0.009615, 9.396e-09), without its locale and format parsing.
  auto [end, ec] = std::to_chars(buf, buf + sizeof buf, v, std::chars_format::general, 4);
  return ec == std::errc() ? std::string(buf, end) : "null";
}

void WriteNumber(double v, std::string* out) { out->append(Rounded(v)); }

// At least this many values of one distribution sharing a mass are folded into "*".
constexpr int kMinFolded = 3;

// Where a value sits in a record, which says how its children are written.
enum class Shape {
  kPlain,
  kRecord,         // the record: "belief", "understanding", "question", "labels" are shaped
  kBelief,         // role -> {confirmed, denied, mass, named}
  kBeliefRole,     // "mass" is a distribution; false and empty members left out
  kUnderstanding,  // "bx" is role -> distribution; "readings" a list
  kBx,
  kDistribution,   // value -> mass: small masses left out
  kQuestion,       // members at their default left out
  kLabels,         // [{predicate, oidx, label}] written as [[predicate, oidx, label]]
  kReadings,       // readings under kMinMass left out (the best always stays)
  kReading,        // "groundings" is a kGroundings list
  kGroundings,     // [{confidence, denotation}] written as [[denotation, confidence]]
  kOutput,         // a DialogOutput: members at their default left out; "question" a kOutputQuestion
  kOutputQuestion,
};

Shape ChildShape(Shape shape, const std::string& key) {
  switch (shape) {
    case Shape::kRecord:
      return key == "belief"          ? Shape::kBelief
             : key == "understanding" ? Shape::kUnderstanding
             : key == "question"      ? Shape::kQuestion
             : key == "labels"        ? Shape::kLabels
                                      : Shape::kPlain;
    case Shape::kBelief: return Shape::kBeliefRole;
    case Shape::kBeliefRole: return key == "mass" ? Shape::kDistribution : Shape::kPlain;
    case Shape::kUnderstanding: return key == "bx" ? Shape::kBx : key == "readings" ? Shape::kReadings : Shape::kPlain;
    case Shape::kBx: return Shape::kDistribution;
    case Shape::kReading: return key == "groundings" ? Shape::kGroundings : Shape::kPlain;
    case Shape::kOutput: return key == "question" ? Shape::kOutputQuestion : Shape::kPlain;
    default: return Shape::kPlain;
  }
}

// The members a question or a belief role has when they say nothing; the
// stored form leaves them out and reading puts them back.
const Json& Defaults(Shape shape) {
  static const Json kQuestion = {{"known", Json::object()}, {"neighbour", ""}, {"objects", Json::array()},
                                 {"oidx", -1},              {"options", Json::array()}, {"value", ""},
                                 {"variant", 0},            {"word", ""}};
  static const Json kBeliefRole = {{"confirmed", false}, {"denied", Json::array()}, {"named", Json::array()}};
  static const Json kOutput = {{"action", nullptr}, {"done", false}, {"objects", Json::array()},
                                {"options", Json::array()}, {"spans", Json::array()}};
  static const Json kOutputQuestion = {{"task", Json::object()}, {"value", ""}, {"word", ""}};
  static const Json kNone = Json::object();
  switch (shape) {
    case Shape::kQuestion: return kQuestion;
    case Shape::kBeliefRole: return kBeliefRole;
    case Shape::kOutput: return kOutput;
    case Shape::kOutputQuestion: return kOutputQuestion;
    default: return kNone;
  }
}

bool AtDefault(Shape shape, const std::string& key, const Json& value) {
  const Json& defaults = Defaults(shape);
  auto it = defaults.find(key);
  return it != defaults.end() && *it == value;
}

void Write(const Json& j, Shape shape, std::string* out);
// An object's members in key order, those at their shape's default left out;
// `spliced`: members given as stored text, in key order, standing for those of `j`.
struct Spliced {
  std::string_view key, text;
};
void WriteMembers(const Json& j, Shape shape, std::string* out, const std::vector<Spliced>& spliced = {});

// A reading whose weight (its share of the parses' mass) no role's mass would keep.
bool NegligibleReading(const Json& r) {
  auto w = r.is_object() ? r.find("weight") : r.end();
  return r.is_object() && w != r.end() && w->is_number() && w->get<double>() < kMinMass;
}

// A list whose elements are objects written as arrays of some of their members, in this order.
void WriteRows(const Json& list, std::initializer_list<const char*> members, std::string* out) {
  out->push_back('[');
  bool first = true;
  for (const Json& e : list) {
    if (!first) out->push_back(',');
    first = false;
    if (!e.is_object()) {
      Write(e, Shape::kPlain, out);
      continue;
    }
    out->push_back('[');
    bool first_member = true;
    for (const char* m : members) {
      if (!first_member) out->push_back(',');
      first_member = false;
      auto it = e.find(m);
      Write(it == e.end() ? Json() : *it, Shape::kPlain, out);
    }
    out->push_back(']');
  }
  out->push_back(']');
}

// One member of a distribution: a float mass, or (`value` not null and not a
// float) a value written as it is, an integer keeping its digits.
struct MassEntry {
  const std::string* key;
  const Json* value;  // null: `mass` is the member (a belief written without JSON)
  double mass;
  bool number() const { return value == nullptr || value->is_number(); }
};

// A distribution (value -> mass), in key order: masses under kMinMass left out
// (the largest always stays), and a mass that kMinFolded or more values share written once as "*".
void WriteDistribution(const std::vector<MassEntry>& entries, std::string* out) {
  double largest = -1;
  // Each number's rounded mass, in member order, as an index into the few
  // distinct texts a distribution has (most of its values hold one flat mass).
  thread_local std::vector<std::string> texts;
  thread_local std::vector<int> rounded, shared;  // per number: its text; per text: eligible values holding it
  texts.clear();
  rounded.clear();
  double last = 0;
  bool have_last = false;
  for (const MassEntry& e : entries) {
    if (!e.number()) continue;
    largest = std::max(largest, e.mass);
    if (have_last && e.mass == last && std::signbit(e.mass) == std::signbit(last)) {  // (-0 prints otherwise)
      rounded.push_back(rounded.back());
      continue;
    }
    std::string text = Rounded(e.mass);
    last = e.mass, have_last = true;
    auto it = std::find(texts.begin(), texts.end(), text);
    rounded.push_back(static_cast<int>(it - texts.begin()));
    if (it == texts.end()) texts.push_back(std::move(text));
  }
  // The mass most values share (the least as text among ties), folded into
  // "*" when at least kMinFolded share it; a mass that would be left out
  // anyway is not folded either.
  shared.assign(texts.size(), 0);
  size_t i = 0;
  for (const MassEntry& e : entries) {
    if (!e.number()) continue;
    const int text = rounded[i++];
    if (!e.key->empty() && e.mass >= kMinMass) ++shared[text];
  }
  int flat = -1;  // the folded text's index
  for (size_t t = 0; t < texts.size(); ++t)
    if (shared[t] >= kMinFolded &&
        (flat < 0 || shared[t] > shared[flat] || (shared[t] == shared[flat] && texts[t] < texts[flat])))
      flat = static_cast<int>(t);
  out->push_back('{');
  bool first = true;
  size_t number = 0;  // index into `rounded`
  for (const MassEntry& e : entries) {
    if (!e.number()) {  // not a mass: written as it is
      if (!first) out->push_back(',');
      first = false;
      WriteJsonString(*e.key, out);
      out->push_back(':');
      Write(*e.value, Shape::kPlain, out);
      continue;
    }
    const int text = rounded[number++];
    if (!e.key->empty()) {
      if (e.mass < kMinMass && e.mass != largest) continue;
      if (text == flat) continue;
    }
    if (!first) out->push_back(',');
    first = false;
    WriteJsonString(*e.key, out);
    out->push_back(':');
    if (e.value == nullptr || e.value->is_number_float()) out->append(texts[text]);
    else Write(*e.value, Shape::kPlain, out);  // an integer keeps its digits
  }
  if (flat >= 0) {
    if (!first) out->push_back(',');
    out->append("\"*\":").append(texts[flat]);
  }
  out->push_back('}');
}

void Write(const Json& j, Shape shape, std::string* out) {
  switch (j.type()) {
    case Json::value_t::null: out->append("null"); return;
    case Json::value_t::boolean: out->append(j.get<bool>() ? "true" : "false"); return;
    case Json::value_t::number_integer: out->append(std::to_string(j.get<int64_t>())); return;
    case Json::value_t::number_unsigned: out->append(std::to_string(j.get<uint64_t>())); return;
    case Json::value_t::number_float: WriteNumber(j.get<double>(), out); return;
    case Json::value_t::string: WriteJsonString(j.get_ref<const std::string&>(), out); return;
    case Json::value_t::array: {
      if (shape == Shape::kLabels) return WriteRows(j, {"predicate", "oidx", "label"}, out);
      if (shape == Shape::kGroundings) return WriteRows(j, {"denotation", "confidence"}, out);
      out->push_back('[');
      bool first = true;
      for (const Json& e : j) {
        if (shape == Shape::kReadings && !first && NegligibleReading(e)) continue;
        if (!first) out->push_back(',');
        first = false;
        Write(e, shape == Shape::kReadings ? Shape::kReading : Shape::kPlain, out);
      }
      out->push_back(']');
      return;
    }
    case Json::value_t::object: break;
    default: out->append("null"); return;  // binary and discarded values never occur in a record
  }
  if (shape == Shape::kDistribution) {
    thread_local std::vector<MassEntry> entries;  // reused: no allocation per distribution
    entries.clear();
    for (const auto& item : j.items())
      entries.push_back({&item.key(), &item.value(), item.value().is_number() ? item.value().get<double>() : 0.0});
    return WriteDistribution(entries, out);
  }
  WriteMembers(j, shape, out);
}

void WriteMembers(const Json& j, Shape shape, std::string* out, const std::vector<Spliced>& spliced) {
  out->push_back('{');
  bool first = true;
  auto member = [&](std::string_view key) {
    if (!first) out->push_back(',');
    first = false;
    WriteJsonString(key, out);
    out->push_back(':');
  };
  size_t next = 0;  // the next spliced member not written yet
  for (const auto& item : j.items()) {
    const std::string& key = item.key();
    const Json& value = item.value();
    if (shape == Shape::kRecord && (key == "input" || key == "output")) continue;  // the turn's own columns
    for (; next < spliced.size() && key >= spliced[next].key; ++next) member(spliced[next].key), out->append(spliced[next].text);
    if (std::any_of(spliced.begin(), spliced.end(), [&](const Spliced& m) { return m.key == key; })) continue;
    if (AtDefault(shape, key, value)) continue;
    member(key);
    Write(value, ChildShape(shape, key), out);
  }
  for (; next < spliced.size(); ++next) member(spliced[next].key), out->append(spliced[next].text);
  out->push_back('}');
}

// Rows written by WriteRows back into objects with these members.
void ExpandRows(Json& list, std::initializer_list<const char*> members) {
  if (!list.is_array()) return;
  for (Json& e : list) {
    if (!e.is_array() || e.size() != members.size()) continue;
    Json object = Json::object();
    size_t i = 0;
    for (const char* m : members) object[m] = std::move(e[i++]);
    e = std::move(object);
  }
}

// Undoes what Write left out or reshaped (rounding and dropped masses stay as stored).
void Expand(Json& j, Shape shape) {
  if (shape == Shape::kLabels) return ExpandRows(j, {"predicate", "oidx", "label"});
  if (shape == Shape::kGroundings) return ExpandRows(j, {"denotation", "confidence"});
  if (j.is_array()) {
    if (shape == Shape::kReadings)
      for (Json& e : j) Expand(e, Shape::kReading);
    return;
  }
  if (!j.is_object()) return;
  for (const auto& [key, value] : Defaults(shape).items())
    if (!j.contains(key)) j[key] = value;
  for (auto& item : j.items()) Expand(item.value(), ChildShape(shape, item.key()));
}

}  // namespace

void WriteStoredRecord(const Json& record, std::string* out) { WriteStoredRecord(record, {}, {}, out); }

void WriteStoredRecord(const Json& record, std::string_view stored_belief, std::string_view stored_understanding,
                       std::string* out) {
  out->clear();
  if (!record.is_object()) return Write(record, Shape::kRecord, out);
  thread_local std::vector<Spliced> spliced;
  spliced.clear();
  if (!stored_belief.empty()) spliced.push_back({"belief", stored_belief});  // (in key order)
  if (!stored_understanding.empty()) spliced.push_back({"understanding", stored_understanding});
  WriteMembers(record, Shape::kRecord, out, spliced);
}

void WriteStoredUnderstanding(const StoredUnderstanding& u, std::string* out) {
  out->clear();
  auto strings = [&](const std::vector<std::string>* list) {
    out->push_back('[');
    if (list != nullptr)
      for (size_t i = 0; i < list->size(); ++i) {
        if (i > 0) out->push_back(',');
        WriteJsonString((*list)[i], out);
      }
    out->push_back(']');
  };
  // kUnderstanding's members in key order: bx, perceptual_predicates, readings, tokens, unknown_words, yes_no.
  out->append("{\"bx\":{");
  thread_local std::vector<std::pair<std::string_view, const std::map<std::string, double>*>> roles;
  roles.assign(u.bx.begin(), u.bx.end());
  std::sort(roles.begin(), roles.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
  thread_local std::vector<MassEntry> entries;
  for (size_t i = 0; i < roles.size(); ++i) {
    if (i > 0) out->push_back(',');
    WriteJsonString(roles[i].first, out);
    out->push_back(':');
    entries.clear();
    for (const auto& [value, mass] : *roles[i].second) entries.push_back({&value, nullptr, mass});
    WriteDistribution(entries, out);
  }
  out->append("},\"perceptual_predicates\":");
  strings(u.perceptual_predicates);
  out->append(",\"readings\":[");
  // As kReadings: a reading no role's mass would keep left out, the first always written.
  bool first = true;
  for (const StoredReading& r : u.readings) {
    if (!first && r.weight < kMinMass) continue;
    if (!first) out->push_back(',');
    first = false;
    out->append("{\"category\":");
    WriteJsonString(r.category, out);
    out->append(",\"form\":");
    WriteJsonString(r.form, out);
    out->append(",\"groundings\":[");
    if (r.groundings != nullptr)
      for (size_t i = 0; i < r.groundings->size(); ++i) {
        if (i > 0) out->push_back(',');
        out->push_back('[');
        WriteJsonString((*r.groundings)[i].first, out);
        out->push_back(',');
        WriteNumber((*r.groundings)[i].second, out);
        out->push_back(']');
      }
    out->append("],\"score\":");
    WriteNumber(r.score, out);
    out->append(",\"weight\":");
    WriteNumber(r.weight, out);
    out->push_back('}');
  }
  out->append("],\"tokens\":");
  strings(u.tokens);
  out->append(",\"unknown_words\":");
  strings(u.unknown_words);
  out->append(",\"yes_no\":");
  out->append(!u.yes_no ? "null" : *u.yes_no ? "true" : "false");
  out->push_back('}');
}

void WriteStoredBelief(const std::vector<StoredBeliefRole>& roles, std::string* out) {
  out->clear();
  thread_local std::vector<const StoredBeliefRole*> sorted;  // by role name, as a JSON object's keys
  sorted.clear();
  for (const StoredBeliefRole& r : roles) sorted.push_back(&r);
  std::sort(sorted.begin(), sorted.end(), [](const auto* a, const auto* b) { return a->role < b->role; });
  thread_local std::vector<MassEntry> entries;
  bool first = true;
  auto member = [&](const char* name) {
    if (!first) out->push_back(',');
    first = false;
    out->push_back('"');
    out->append(name).append("\":");
  };
  auto list = [&](const char* name, const auto& values) {
    member(name);
    out->push_back('[');
    for (const std::string& v : values) {
      if (&v != &*values.begin()) out->push_back(',');
      WriteJsonString(v, out);
    }
    out->push_back(']');
  };
  out->push_back('{');
  for (const StoredBeliefRole* r : sorted) {
    if (r != sorted.front()) out->push_back(',');
    WriteJsonString(r->role, out);
    out->append(":{");
    first = true;
    // kBeliefRole's members in key order, those at their default (false, []) left out.
    if (r->confirmed) member("confirmed"), out->append("true");
    if (r->denied != nullptr && !r->denied->empty()) list("denied", *r->denied);
    member("mass");
    entries.clear();
    for (size_t i = 0; i < r->values->size(); ++i) entries.push_back({&(*r->values)[i], nullptr, (*r->mass)[i]});
    WriteDistribution(entries, out);
    if (r->named != nullptr && !r->named->empty()) list("named", *r->named);
    out->push_back('}');
  }
  out->push_back('}');
}

void WriteStoredOutput(const Json& output, std::string* out) {
  out->clear();
  Write(output, Shape::kOutput, out);
}

Json ReadStoredOutput(const std::string& stored) {
  if (stored.empty()) return nullptr;
  Json output = Json::parse(stored, nullptr, /*allow_exceptions=*/false);
  if (output.is_discarded()) return nullptr;
  Expand(output, Shape::kOutput);
  return output;
}

Json ReadStoredRecord(const std::string& stored, const std::string& input, const std::string& output) {
  Json record = Json::parse(stored, nullptr, /*allow_exceptions=*/false);
  if (!record.is_object()) return record;
  Expand(record, Shape::kRecord);
  if (!record.contains("input") && !input.empty()) record["input"] = Json::parse(input, nullptr, false);
  if (!record.contains("output") && !output.empty()) record["output"] = ReadStoredOutput(output);
  return record;
}

void WriteJsonString(std::string_view s, std::string* out) {
  // Printable ASCII without quotes or backslashes (keys, ids, most words) is
  // its own JSON text; anything else goes through the library, which escapes
  // control characters and quotes and replaces invalid UTF-8, as the service's replies do.
  for (char c : s)
    if (c < 0x20 || c > 0x7e || c == '"' || c == '\\')
      return out->append(Json(std::string(s)).dump(-1, ' ', false, Json::error_handler_t::replace)), void();
  out->push_back('"');
  out->append(s);
  out->push_back('"');
}

}  // namespace gda::store
