#include "server/hit/hit_text.h"

#include <fstream>
#include <sstream>

#include "agent/dialog/dialog_io.h"
#include "agent/world/world.h"
#include "server/store/hit_tables.h"

namespace gda::hit {
namespace {

constexpr int kVersion = 1;
using Json = nlohmann::json;

bool IsText(const Json& j, const char* key) { return j.is_object() && j.contains(key) && j[key].is_string(); }

Status Check(const Json& j, HitText& out) {
  if (!j.is_object()) return Status::Corruption("not a JSON object");
  if (j.value("format", "") != "gda-hit-text") return Status::Corruption("\"format\" must be \"gda-hit-text\"");
  if (!j.contains("version") || !j["version"].is_number_integer()) return Status::Corruption("no integer \"version\"");
  if (std::optional<int> v = dialog::IntIfFits(j["version"]); !v || *v > kVersion)
    return Status::Unsupported("version " + j["version"].dump() + " is newer than this server's " +
                               std::to_string(kVersion));
  const Json& limits = j.value("limits", Json());
  for (const char* key : {"max_input_chars", "max_comment_chars"}) {
    const std::optional<int> n = limits.is_object() && limits.contains(key) ? dialog::IntIfFits(limits[key]) : std::nullopt;
    if (!n || *n < 1 || *n > 10000)
      return Status::Corruption(std::string("limits.") + key + " must be an integer in 1..10000");
  }
  out.max_input_chars = limits["max_input_chars"].get<int>();
  out.max_comment_chars = limits["max_comment_chars"].get<int>();

  const Json& ins = j.value("instructions", Json());
  for (const char* key : {"title", "intro", "after"})
    if (!IsText(ins, key)) return Status::Corruption(std::string("instructions.") + key + " must be a string");
  if (!ins.contains("tasks") || !ins["tasks"].is_array()) return Status::Corruption("instructions.tasks must be a list");
  for (const Json& t : ins["tasks"])
    if (!IsText(t, "name") || !IsText(t, "text"))
      return Status::Corruption("each of instructions.tasks needs string \"name\" and \"text\"");
  if (ins.contains("example")) {
    if (!ins["example"].is_array()) return Status::Corruption("instructions.example must be a list");
    for (const Json& t : ins["example"])
      if (!IsText(t, "who") || !IsText(t, "text"))
        return Status::Corruption("each of instructions.example needs string \"who\" and \"text\"");
  }

  const Json& survey = j.value("survey", Json());
  for (const char* key : {"title", "intro", "comment_label"})
    if (!IsText(survey, key)) return Status::Corruption(std::string("survey.") + key + " must be a string");
  const Json& scale = survey.value("scale", Json());
  if (!scale.is_object() || scale.value("min", 0) != 1 || scale.value("max", 0) != 7 || !IsText(scale, "min_label") ||
      !IsText(scale, "max_label"))
    return Status::Corruption("survey.scale must be {min: 1, max: 7, min_label, max_label} (answers are stored 0..6)");
  const Json& items = survey.value("items", Json());
  if (!items.is_array() || items.size() != store::kSurveyItems.size())
    return Status::Corruption("survey.items must list " + std::to_string(store::kSurveyItems.size()) + " items");
  for (size_t i = 0; i < items.size(); ++i) {
    if (!IsText(items[i], "key") || !IsText(items[i], "text"))
      return Status::Corruption("each of survey.items needs string \"key\" and \"text\"");
    if (items[i]["key"].get<std::string>() != store::kSurveyItems[i])
      return Status::Corruption("survey.items[" + std::to_string(i) + "].key must be \"" + store::kSurveyItems[i] +
                                "\" (the surveys table's columns, in order), not \"" +
                                items[i]["key"].get<std::string>() + "\"");
  }
  out.page = j;
  return Status::Ok();
}

}  // namespace

std::string DefaultHitTextPath() { return world::WorldPaths::Default().hits_dir + "/hit_text.json"; }

Result<HitText> ParseHitText(const std::string& text, const std::string& name) {
  Json j = Json::parse(text, nullptr, /*allow_exceptions=*/false);
  if (j.is_discarded()) return Status::Corruption(name + ": not valid JSON");
  HitText out;
  Status s = Check(j, out);
  if (!s.ok()) return Status::Corruption(name + ": " + s.message());
  return out;
}

Result<HitText> LoadHitText(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return Status::IoError(path + ": cannot open the HIT text");
  std::ostringstream text;
  text << in.rdbuf();
  return ParseHitText(text.str(), path);
}

size_t CountChars(const std::string& s) {
  size_t n = 0;
  for (unsigned char c : s) n += (c & 0xC0) != 0x80;
  return n;
}

}  // namespace gda::hit
