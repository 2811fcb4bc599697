#include "server/store/turn_record.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>

namespace gda::store {
namespace {

using Json = nlohmann::json;

void WriteString(const std::string& s, std::string* out) {
  // Control characters and quotes escaped; invalid UTF-8 replaced, as the service's replies do.
  out->append(Json(s).dump(-1, ' ', false, Json::error_handler_t::replace));
}

// Four significant digits: a mass or a confidence means no more.
std::string Rounded(double v) {
  if (!std::isfinite(v)) return "null";
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.4g", v);
  return buf;
}

void WriteNumber(double v, std::string* out) { out->append(Rounded(v)); }

// At least this many values of one distribution sharing a mass are folded into "*".
constexpr int kMinFolded = 3;

// Where a value sits in a record, which says how its children are written.
enum class Shape {
  kPlain,
  kRecord,         // the record: "belief", "understanding" are shaped
  kBelief,         // role -> {confirmed, denied, mass, named}
  kBeliefRole,     // "mass" is a distribution
  kUnderstanding,  // "bx" is role -> distribution
  kBx,
  kDistribution,   // value -> mass: small masses left out
};

Shape ChildShape(Shape shape, const std::string& key) {
  switch (shape) {
    case Shape::kRecord: return key == "belief" ? Shape::kBelief : key == "understanding" ? Shape::kUnderstanding : Shape::kPlain;
    case Shape::kBelief: return Shape::kBeliefRole;
    case Shape::kBeliefRole: return key == "mass" ? Shape::kDistribution : Shape::kPlain;
    case Shape::kUnderstanding: return key == "bx" ? Shape::kBx : Shape::kPlain;
    case Shape::kBx: return Shape::kDistribution;
    default: return Shape::kPlain;
  }
}

void Write(const Json& j, Shape shape, std::string* out) {
  switch (j.type()) {
    case Json::value_t::null: out->append("null"); return;
    case Json::value_t::boolean: out->append(j.get<bool>() ? "true" : "false"); return;
    case Json::value_t::number_integer: out->append(std::to_string(j.get<int64_t>())); return;
    case Json::value_t::number_unsigned: out->append(std::to_string(j.get<uint64_t>())); return;
    case Json::value_t::number_float: WriteNumber(j.get<double>(), out); return;
    case Json::value_t::string: WriteString(j.get_ref<const std::string&>(), out); return;
    case Json::value_t::array: {
      out->push_back('[');
      bool first = true;
      for (const Json& e : j) {
        if (!first) out->push_back(',');
        first = false;
        Write(e, Shape::kPlain, out);
      }
      out->push_back(']');
      return;
    }
    case Json::value_t::object: break;
    default: out->append("null"); return;  // binary and discarded values never occur in a record
  }
  double largest = -1;
  std::string flat;  // the rounded mass shared by most values, folded into "*"
  if (shape == Shape::kDistribution) {
    std::map<std::string, int> shares;
    for (const auto& item : j.items()) {
      if (!item.value().is_number()) continue;
      largest = std::max(largest, item.value().get<double>());
      if (!item.key().empty()) ++shares[Rounded(item.value().get<double>())];
    }
    int most = kMinFolded - 1;
    for (const auto& [mass, count] : shares)
      if (count > most) most = count, flat = mass;
  }
  out->push_back('{');
  bool first = true;
  for (const auto& item : j.items()) {
    const std::string& key = item.key();
    const Json& value = item.value();
    if (shape == Shape::kRecord && (key == "input" || key == "output")) continue;  // the turn's own columns
    if (shape == Shape::kDistribution && value.is_number() && !key.empty()) {
      const double mass = value.get<double>();
      if (mass < kMinMass && mass != largest) continue;
      if (!flat.empty() && Rounded(mass) == flat) continue;
    }
    if (!first) out->push_back(',');
    first = false;
    WriteString(key, out);
    out->push_back(':');
    Write(value, ChildShape(shape, key), out);
  }
  if (!flat.empty()) {
    if (!first) out->push_back(',');
    out->append("\"*\":").append(flat);
  }
  out->push_back('}');
}

}  // namespace

void WriteStoredRecord(const Json& record, std::string* out) {
  out->clear();
  Write(record, Shape::kRecord, out);
}

Json ReadStoredRecord(const std::string& stored, const std::string& input, const std::string& output) {
  Json record = Json::parse(stored, nullptr, /*allow_exceptions=*/false);
  if (!record.is_object()) return record;
  if (!record.contains("input") && !input.empty()) record["input"] = Json::parse(input, nullptr, false);
  if (!record.contains("output") && !output.empty()) record["output"] = Json::parse(output, nullptr, false);
  return record;
}

}  // namespace gda::store
