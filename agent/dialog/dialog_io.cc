#include "agent/dialog/dialog_io.h"

#include <limits>

namespace gda::dialog {
namespace {

constexpr std::pair<InputKind, const char*> kInputKinds[] = {
    {InputKind::kText, "text"},      {InputKind::kYes, "yes"},           {InputKind::kNo, "no"},
    {InputKind::kObject, "object"},  {InputKind::kNoneOfThem, "none"},   {InputKind::kChoice, "choice"}};
constexpr std::pair<Expects, const char*> kExpects[] = {{Expects::kText, "text"},     {Expects::kYesNo, "yes_no"},
                                                        {Expects::kObject, "object"}, {Expects::kChoice, "choice"},
                                                        {Expects::kNothing, "nothing"}};

}  // namespace

const char* ToString(InputKind kind) {
  for (const auto& [k, name] : kInputKinds)
    if (k == kind) return name;
  return "?";
}

const char* ToString(Expects expects) {
  for (const auto& [e, name] : kExpects)
    if (e == expects) return name;
  return "?";
}

nlohmann::json ToJson(const DialogInput& in) {
  nlohmann::json j = {{"kind", ToString(in.kind)}};
  if (in.kind == InputKind::kText) j["text"] = in.text;
  if (in.kind == InputKind::kObject) j["oidx"] = in.oidx;
  if (in.kind == InputKind::kChoice) j["choice"] = in.choice;
  return j;
}

nlohmann::json ToJson(const DialogOutput& out) {
  nlohmann::json spans = nlohmann::json::array();
  for (const RoleSpan& s : out.spans)
    spans.push_back({{"role", s.role}, {"begin", s.begin}, {"end", s.end}, {"referent", s.referent}});
  nlohmann::json j = {{"text", out.text},       {"spans", std::move(spans)},       {"expects", ToString(out.expects)},
                      {"options", out.options}, {"objects", out.objects}, {"done", out.done}};
  j["question"] = {{"kind", out.question.kind}, {"role", out.question.role}, {"value", out.question.value},
                   {"task", out.question.task}, {"word", out.question.word}};
  if (out.action) {
    nlohmann::json action = {{"action", out.action->action}};
    for (const auto& [role, value] : out.action->roles) action[role] = value;
    j["action"] = std::move(action);
  } else {
    j["action"] = nullptr;
  }
  return j;
}

std::optional<int> IntIfFits(const nlohmann::json& j) {
  constexpr int64_t kMin = std::numeric_limits<int>::min(), kMax = std::numeric_limits<int>::max();
  if (j.is_number_unsigned()) {
    if (j.get<uint64_t>() > static_cast<uint64_t>(kMax)) return std::nullopt;
  } else if (!j.is_number_integer() || j.get<int64_t>() < kMin || j.get<int64_t>() > kMax) {
    return std::nullopt;
  }
  return j.get<int>();
}

Result<DialogInput> InputFromJson(const nlohmann::json& j) {
  if (!j.is_object()) return Status::InvalidArgument("input must be a JSON object");
  auto kind_it = j.find("kind");
  if (kind_it == j.end() || !kind_it->is_string()) return Status::InvalidArgument("input needs a string 'kind'");
  DialogInput in;
  bool known = false;
  for (const auto& [k, name] : kInputKinds)
    if (*kind_it == name) {
      in.kind = k;
      known = true;
    }
  if (!known)
    return Status::InvalidArgument("unknown input kind '" + kind_it->get<std::string>() +
                                   "' (expected text, yes, no, object, none or choice)");
  if (in.kind == InputKind::kText) {
    auto t = j.find("text");
    if (t == j.end() || !t->is_string()) return Status::InvalidArgument("a text input needs a string 'text'");
    in.text = t->get<std::string>();
  } else if (in.kind == InputKind::kObject) {
    auto o = j.find("oidx");
    if (o == j.end() || !o->is_number_integer()) return Status::InvalidArgument("an object input needs an integer 'oidx'");
    std::optional<int> oidx = IntIfFits(*o);
    if (!oidx) return Status::InvalidArgument("'oidx' " + o->dump() + " is no object index");
    in.oidx = *oidx;
  } else if (in.kind == InputKind::kChoice) {
    auto c = j.find("choice");
    if (c == j.end() || !c->is_string()) return Status::InvalidArgument("a choice input needs a string 'choice'");
    in.choice = c->get<std::string>();
  }
  return in;
}

Result<DialogOutput> OutputFromJson(const nlohmann::json& j) {
  if (!j.is_object() || !j.contains("text") || !j["text"].is_string() || !j.contains("expects"))
    return Status::InvalidArgument("output needs 'text' and 'expects'");
  DialogOutput out;
  out.text = j["text"].get<std::string>();
  bool known = false;
  for (const auto& [e, name] : kExpects)
    if (j["expects"] == name) {
      out.expects = e;
      known = true;
    }
  if (!known) return Status::InvalidArgument("unknown 'expects' value");
  try {
    for (const auto& s : j.value("spans", nlohmann::json::array()))
      out.spans.push_back({s.at("role").get<std::string>(), s.at("begin").get<size_t>(), s.at("end").get<size_t>(),
                           s.at("referent").get<std::string>()});
    out.options = j.value("options", std::vector<std::string>{});
    out.objects = j.value("objects", std::vector<int>{});
    out.done = j.value("done", false);
    if (j.contains("question") && j["question"].is_object()) {
      const auto& q = j["question"];
      out.question.kind = q.value("kind", "");
      out.question.role = q.value("role", "");
      out.question.value = q.value("value", "");
      out.question.task = q.value("task", std::map<std::string, std::string>{});
      out.question.word = q.value("word", "");
    }
    if (j.contains("action") && j["action"].is_object()) {
      world::Task task;
      for (const auto& [k, v] : j["action"].items()) {
        if (k == "action") task.action = v.get<std::string>();
        else task.roles[k] = v.get<std::string>();
      }
      out.action = task;
    }
  } catch (const nlohmann::json::exception& e) {
    return Status::InvalidArgument(std::string("malformed output: ") + e.what());
  }
  for (const RoleSpan& s : out.spans)
    if (s.begin > s.end || s.end > out.text.size()) return Status::InvalidArgument("span outside the text");
  return out;
}

}  // namespace gda::dialog
