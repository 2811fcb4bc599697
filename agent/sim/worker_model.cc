#include "agent/sim/worker_model.h"

#include <cstdio>
#include <fstream>
#include <set>
#include <sstream>

namespace gda::sim {
namespace {

// Turn bands for quitting: narrow where most workers leave (the first turns), wide later.
constexpr std::pair<int, int> kBands[] = {{0, 0}, {1, 1}, {2, 2}, {3, 4}, {5, 7}, {8, 11}, {12, 19}, {20, 29}, {30, 1000}};

// The input kinds a question expects; anything else answers something else.
std::set<std::string> Expected(const std::string& kind) {
  if (kind == "confirm_role" || kind == "confirm_task" || kind == "concept_yes_no" ||
      kind == "new_word_is_perceptual" || kind == "new_word_synonym")
    return {"yes", "no"};
  if (kind == "choose_role") return {"choice"};
  if (kind == "concept_show") return {"object", "none"};
  return {"text"};
}

nlohmann::json RateJson(const Rate& r) { return {{"k", r.k}, {"n", r.n}, {"rate", r.Value()}}; }

Result<Rate> RateFrom(const nlohmann::json& j, const std::string& name) {
  if (!j.is_object() || !j.contains("k") || !j.contains("n") || !j["k"].is_number_integer() ||
      !j["n"].is_number_integer())
    return Status::InvalidArgument(name + " needs integer k and n");
  Rate r{j["k"].get<int>(), j["n"].get<int>()};
  if (r.k < 0 || r.n < 0 || r.k > r.n) return Status::InvalidArgument(name + ": k must be within 0..n");
  return r;
}

// The fields of AnswerRates by name, for the file and the table.
struct RateField {
  const char* name;
  Rate AnswerRates::*member;
};
constexpr RateField kFields[] = {{"off_topic", &AnswerRates::off_topic},
                                 {"denied_right", &AnswerRates::denied_right},
                                 {"confirmed_wrong", &AnswerRates::confirmed_wrong},
                                 {"wrong_entry", &AnswerRates::wrong_entry},
                                 {"no_entry", &AnswerRates::no_entry},
                                 {"disagree", &AnswerRates::disagree},
                                 {"none_when_some", &AnswerRates::none_when_some},
                                 {"wrong_object", &AnswerRates::wrong_object}};

std::string TaskValue(const dialog::TaskValues& task, const std::string& role_name) {
  auto role = dialog::RoleFromName(role_name);
  if (!role) return "";
  auto it = task.find(*role);
  return it == task.end() ? "" : it->second;
}

}  // namespace

const AnswerRates& WorkerModel::For(const std::string& kind) const {
  static const AnswerRates kNone;
  auto it = kinds.find(kind);
  return it == kinds.end() ? kNone : it->second;
}

double WorkerModel::QuitChance(int turns_given) const {
  for (const QuitBand& b : quitting)
    if (turns_given >= b.from_turn && turns_given <= b.to_turn) return b.quit.Value();
  return 0;
}

WorkerModel CalibrateWorkers(const std::vector<learning::RecordedDialog>& dialogs) {
  WorkerModel m;
  // Votes per (predicate, object) over every turn, for the leave-one-out majority.
  std::map<std::pair<std::string, int>, std::pair<int, int>> votes;  // -> (yes, no)
  auto each_label = [](const nlohmann::json& record, auto&& f) {
    auto it = record.find("labels");
    if (it == record.end() || !it->is_array()) return;
    for (const auto& l : *it)
      if (l.is_object() && l.value("predicate", "") != "" && l.contains("oidx") && l["oidx"].is_number_integer())
        f(l["predicate"].get<std::string>(), l["oidx"].get<int>(), l.value("label", false));
  };
  for (const auto& d : dialogs)
    for (const auto& r : d.turns)
      each_label(r, [&](const std::string& p, int o, bool yes) {
        auto& v = votes[{p, o}];
        (yes ? v.first : v.second)++;
      });
  // The majority of the other workers: +1 applies, -1 does not, 0 tied or no one else.
  auto majority = [&](const std::string& p, int o, bool own) {
    auto [yes, no] = votes[{p, o}];
    (own ? yes : no)--;
    return yes > no ? 1 : no > yes ? -1 : 0;
  };
  for (auto [from, to] : kBands) m.quitting.push_back({from, to, {}});
  auto band = [&](int t) -> Rate& {
    for (QuitBand& b : m.quitting)
      if (t >= b.from_turn && t <= b.to_turn) return b.quit;
    return m.quitting.back().quit;
  };

  for (const auto& d : dialogs) {
    if (d.status != "done" && d.status != "exited") continue;
    ++m.dialogs;
    const int t = d.WorkerTurns();
    for (int p = 0; p < t; ++p) band(p).n++;
    if (d.status == "exited") {
      band(t).n++;
      band(t).k++;
    }
    for (const auto& r : d.turns) {
      if (!r.contains("question") || !r["question"].is_object() || !r.contains("input") || !r["input"].is_object())
        continue;
      const nlohmann::json& q = r["question"];
      const std::string kind = q.value("kind", "");
      const std::string input = r["input"].value("kind", "");
      if (kind.empty()) continue;
      AnswerRates& a = m.kinds[kind];
      ++a.asked;
      a.off_topic.n++;
      if (!Expected(kind).count(input)) {
        a.off_topic.k++;
        continue;
      }
      if (kind == "confirm_role" || kind == "confirm_task") {
        bool right;
        if (kind == "confirm_role") {
          right = q.value("value", "") != "" && q.value("value", "") == TaskValue(d.drawn, q.value("role", ""));
        } else {
          dialog::TaskValues asked;
          if (q.contains("known") && q["known"].is_object())
            for (const auto& [role, value] : q["known"].items())
              if (auto rr = dialog::RoleFromName(role); rr && value.is_string()) asked[*rr] = value.get<std::string>();
          right = asked == d.drawn;
        }
        Rate& rate = right ? a.denied_right : a.confirmed_wrong;
        rate.n++;
        rate.k += (input == (right ? "no" : "yes"));
      } else if (kind == "choose_role") {
        const std::string choice = r["input"].value("choice", "");
        a.wrong_entry.n++;
        a.no_entry.n++;
        if (choice.empty()) a.no_entry.k++;
        else if (choice != TaskValue(d.drawn, q.value("role", ""))) a.wrong_entry.k++;
      } else if (kind == "concept_yes_no" || kind == "concept_show") {
        bool decided = false, disagrees = false, some_positive = false, object_negative = false;
        each_label(r, [&](const std::string& p, int o, bool yes) {
          int maj = majority(p, o, yes);
          if (maj == 0) return;
          decided = true;
          disagrees = disagrees || (maj > 0) != yes;
          some_positive = some_positive || maj > 0;
          object_negative = object_negative || (yes && maj < 0);
        });
        if (!decided) continue;
        a.disagree.n++;
        a.disagree.k += disagrees;
        if (kind == "concept_show" && input == "none") {
          a.none_when_some.n++;
          a.none_when_some.k += some_positive;
        } else if (kind == "concept_show") {
          a.wrong_object.n++;
          a.wrong_object.k += object_negative;
        }
      }
    }
  }
  return m;
}

nlohmann::json WorkerModel::ToJson() const {
  nlohmann::json k = nlohmann::json::object();
  for (const auto& [kind, a] : kinds) {
    nlohmann::json j = {{"asked", a.asked}};
    for (const RateField& f : kFields)
      if ((a.*f.member).n) j[f.name] = RateJson(a.*f.member);
    k[kind] = j;
  }
  nlohmann::json q = nlohmann::json::array();
  for (const QuitBand& b : quitting) q.push_back({{"from_turn", b.from_turn}, {"to_turn", b.to_turn}, {"quit", RateJson(b.quit)}});
  return {{"magic", kMagic}, {"version", kVersion}, {"rebuilt_by", rebuilt_by}, {"phases", phases},
          {"dialogs", dialogs}, {"kinds", k}, {"quitting", q}};
}

Result<WorkerModel> WorkerModel::FromJson(const nlohmann::json& j) {
  if (!j.is_object() || j.value("magic", "") != kMagic) return Status::InvalidArgument("not a gda worker model (no magic)");
  if (!j.contains("version") || !j["version"].is_number_integer())
    return Status::InvalidArgument("worker model has no version");
  if (j["version"].get<int>() > kVersion)
    return Status::Unsupported("worker model version " + std::to_string(j["version"].get<int>()) +
                               " is newer than this build reads (" + std::to_string(kVersion) + ")");
  WorkerModel m;
  m.rebuilt_by = j.value("rebuilt_by", "");
  m.dialogs = j.value("dialogs", 0);
  if (j.contains("phases") && j["phases"].is_array())
    for (const auto& p : j["phases"])
      if (p.is_string()) m.phases.push_back(p.get<std::string>());
  if (!j.contains("kinds") || !j["kinds"].is_object()) return Status::InvalidArgument("worker model has no kinds");
  for (const auto& [kind, kj] : j["kinds"].items()) {
    AnswerRates a;
    a.asked = kj.value("asked", 0);
    for (const RateField& f : kFields) {
      if (!kj.contains(f.name)) continue;
      auto r = RateFrom(kj[f.name], kind + "." + f.name);
      if (!r.ok()) return r.status();
      a.*f.member = *r;
    }
    m.kinds[kind] = a;
  }
  if (!j.contains("quitting") || !j["quitting"].is_array()) return Status::InvalidArgument("worker model has no quitting");
  for (const auto& b : j["quitting"]) {
    if (!b.is_object() || !b.contains("from_turn") || !b.contains("to_turn"))
      return Status::InvalidArgument("a quitting band needs from_turn and to_turn");
    auto r = RateFrom(b.value("quit", nlohmann::json()), "quitting.quit");
    if (!r.ok()) return r.status();
    m.quitting.push_back({b["from_turn"].get<int>(), b["to_turn"].get<int>(), *r});
  }
  return m;
}

Result<WorkerModel> WorkerModel::Load(const std::string& path) {
  std::ifstream in(path);
  if (!in) return Status::IoError("cannot read worker model " + path);
  nlohmann::json j = nlohmann::json::parse(in, nullptr, false);
  if (j.is_discarded()) return Status::Corruption(path + ": not JSON");
  auto m = FromJson(j);
  if (!m.ok() && m.status().code() == StatusCode::kUnsupported) return Status::Unsupported(path + ": " + m.status().message());
  if (!m.ok()) return Status::Corruption(path + ": " + m.status().message());
  return m;
}

Status WorkerModel::Save(const std::string& path) const {
  std::ofstream out(path);
  if (!out) return Status::IoError("cannot write " + path);
  out << ToJson().dump(2) << "\n";
  return out ? Status::Ok() : Status::IoError("cannot write " + path);
}

std::string WorkerModel::Table() const {
  std::ostringstream out;
  auto cell = [](const Rate& r) {
    char buf[32];
    if (!r.n) return std::string("      -");
    std::snprintf(buf, sizeof buf, "%6.1f%%", 100.0 * r.Value());
    return std::string(buf);
  };
  char line[256];
  std::snprintf(line, sizeof line, "%-23s %6s %7s %7s %7s %7s %7s %7s %7s %7s\n", "question", "asked", "other", "no|ok",
                "yes|bad", "wrong", "none", "concept", "none|W", "obj|!W");
  out << line;
  for (const auto& [kind, a] : kinds) {
    std::snprintf(line, sizeof line, "%-23s %6d %s %s %s %s %s %s %s %s\n", kind.c_str(), a.asked,
                  cell(a.off_topic).c_str(), cell(a.denied_right).c_str(), cell(a.confirmed_wrong).c_str(),
                  cell(a.wrong_entry).c_str(), cell(a.no_entry).c_str(), cell(a.disagree).c_str(),
                  cell(a.none_when_some).c_str(), cell(a.wrong_object).c_str());
    out << line;
  }
  out << "other: a reply of another kind than asked; no|ok: no to the right value; yes|bad: yes to a wrong one;\n"
         "wrong/none: choice lists; concept: disagrees with the other workers' majority; none|W: none although the\n"
         "majority names a nearby object; obj|!W: an object the majority does not call W\n";
  out << "quitting per turn (turns given: chance of leaving before the next, k/n)\n";
  for (const QuitBand& b : quitting) {
    std::snprintf(line, sizeof line, "  %2d-%-4d %6.1f%%  %d/%d\n", b.from_turn, b.to_turn, 100.0 * b.quit.Value(), b.quit.k,
                  b.quit.n);
    out << line;
  }
  std::snprintf(line, sizeof line, "%d dialogs\n", dialogs);
  out << line;
  return out.str();
}

}  // namespace gda::sim
