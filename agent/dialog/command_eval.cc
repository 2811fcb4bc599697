#include "agent/dialog/command_eval.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>

#include "agent/dialog/understanding.h"

namespace gda::dialog {
namespace {

const char* const kActions[] = {"walk", "bring", "move"};

// The action's role values, or {} when `d` is not an action denotation.
TaskValues ActionValues(const std::string& d) {
  auto [head, args] = SplitDenotation(d);
  std::vector<Role> roles = RolesOfAction(head);
  if (roles.empty()) return {};  // an atom; an action's name alone is a bare verb ("deliver")
  TaskValues v{{Role::kAction, head}};
  for (size_t a = 0; a < args.size() && a < roles.size(); ++a) v[roles[a]] = args[a];
  return v;
}

// Confidences this close name equally good denotations (untrained concept
// models give every object 0.5; an ambiguous description spreads evenly).
bool Tied(double a, double b) { return std::fabs(a - b) <= 1e-9 * std::max(1.0, std::fabs(b)); }

bool TypeFits(const std::string& type, Role role) {
  switch (role) {
    case Role::kPatient: return type == "i";
    case Role::kRecipient: return type == "p";
    case Role::kSource:
    case Role::kGoal: return type == "l";
    case Role::kAction: return false;  // actions answer through action denotations
  }
  return false;
}

std::string Percent(double x) {
  char buf[16];
  std::snprintf(buf, sizeof buf, "%5.1f%%", 100 * x);
  return buf;
}

std::string TallyLine(const std::string& name, const Tally& t, bool command) {
  auto rate = [&](int k) { return t.n ? static_cast<double>(k) / t.n : 0.0; };
  char buf[256];
  std::snprintf(buf, sizeof buf, "%-10s n=%-5d exact=%s %s%s coverage=%s no_parse=%s  role P=%.3f R=%.3f F1=%.3f",
                name.c_str(), t.n, Percent(rate(t.exact)).c_str(), command ? "belief_exact=" : "",
                command ? (Percent(rate(t.belief_exact)) + " action=" + Percent(rate(t.action_right))).c_str() : "",
                Percent(rate(t.parsed)).c_str(), Percent(t.n ? 1.0 - rate(t.parsed) : 0.0).c_str(), t.roles.Precision(),
                t.roles.Recall(), t.roles.F1());
  return buf;
}

}  // namespace

Result<CommandPair> ParseCommandPair(const std::string& line) {
  nlohmann::json j = nlohmann::json::parse(line, nullptr, /*allow_exceptions=*/false);
  if (j.is_discarded() || !j.is_object()) return Status::InvalidArgument("not a JSON object");
  CommandPair pair;
  if (!j.contains("task") || !j["task"].is_object()) return Status::InvalidArgument("no task");
  for (const auto& [key, value] : j["task"].items()) {
    auto role = RoleFromName(key);
    if (!role) return Status::InvalidArgument("unknown role '" + key + "' in task");
    if (!value.is_string()) return Status::InvalidArgument("task." + key + " is not a string");
    pair.task[*role] = value.get<std::string>();
  }
  if (!pair.task.count(Role::kAction)) return Status::InvalidArgument("no task.action");
  if (!j.contains("command") || !j["command"].is_string()) return Status::InvalidArgument("no command");
  pair.command = j["command"].get<std::string>();
  if (j.contains("rephrasings") && j["rephrasings"].is_array())
    for (const auto& r : j["rephrasings"])
      if (r.is_string()) pair.rephrasings.push_back(r.get<std::string>());
  if (j.contains("role_answers") && j["role_answers"].is_array()) {
    for (const auto& a : j["role_answers"]) {
      if (!a.is_object() || !a.contains("role") || !a.contains("utterance") || !a["role"].is_string() ||
          !a["utterance"].is_string())
        return Status::InvalidArgument("role answer needs role and utterance strings");
      auto role = RoleFromName(a["role"].get<std::string>());
      if (!role) return Status::InvalidArgument("unknown role '" + a["role"].get<std::string>() + "' in role_answers");
      pair.role_answers.push_back({*role, a["utterance"].get<std::string>()});
    }
  }
  return pair;
}

Result<std::vector<CommandPair>> LoadCommandPairs(const std::string& path) {
  std::ifstream in(path);
  if (!in) return Status::IoError("cannot open " + path);
  std::vector<CommandPair> pairs;
  std::string line;
  for (int n = 1; std::getline(in, line); ++n) {
    if (line.find_first_not_of(" \t\r") == std::string::npos) continue;
    auto pair = ParseCommandPair(line);
    if (!pair.ok()) return Status::AtLine(path, n, pair.status().message());
    pairs.push_back(std::move(*pair));
  }
  return pairs;
}

TaskValues TopAction(const Understanding& u) {
  for (const Reading& r : u.readings) {
    TaskValues agreed;
    double best = -1;
    for (const auto& [d, conf] : r.groundings) {
      TaskValues v = ActionValues(d);
      if (v.empty()) continue;
      if (best < 0) {
        best = conf;
        agreed = std::move(v);
      } else if (Tied(conf, best)) {
        for (auto it = agreed.begin(); it != agreed.end();) {
          auto other = v.find(it->first);
          it = other == v.end() || other->second != it->second ? agreed.erase(it) : std::next(it);
        }
      } else {
        break;
      }
    }
    if (best >= 0) return agreed;
  }
  return {};
}

std::string TopAnswer(const Understanding& u, Role role, const semantics::Ontology& ontology) {
  for (const Reading& r : u.readings) {
    std::string answer;
    double best = -1;
    for (const auto& [d, conf] : r.groundings) {
      std::string value;
      if (TaskValues v = ActionValues(d); !v.empty()) {
        if (v.count(role)) value = v[role];
      } else if (auto id = ontology.Find(d);
                 id && TypeFits(ontology.types().ToString(ontology.constant(*id).type), role)) {
        value = d;
      }
      if (value.empty()) continue;
      if (best < 0) {
        best = conf;
        answer = value;
      } else if (!Tied(conf, best)) {
        break;
      } else if (value != answer) {
        return "";  // tied values: the answer does not pick one
      }
    }
    if (best >= 0) return answer;
  }
  return "";
}

TaskValues BeliefArgmax(const Understanding& u) {
  TaskValues out;
  for (const auto& [role, dist] : u.bx) {
    const std::string* best = nullptr;
    double best_mass = -1;
    bool tied = false;
    for (const auto& [value, mass] : dist) {
      if (best && Tied(mass, best_mass)) {
        tied = true;
      } else if (mass > best_mass) {
        best = &value, best_mass = mass, tied = false;
      }
    }
    if (best && !tied && *best != kUnknownValue) out[role] = *best;
  }
  return out;
}

double RoleCounts::F1() const {
  double p = Precision(), r = Recall();
  return p + r > 0 ? 2 * p * r / (p + r) : 0;
}

void RoleCounts::Add(const TaskValues& truth, const TaskValues& predicted) {
  // The action is scored apart (action_right); a walk(x) guess must not earn a role for "walk".
  gold += static_cast<int>(truth.size() - truth.count(Role::kAction));
  this->predicted += static_cast<int>(predicted.size() - predicted.count(Role::kAction));
  for (const auto& [role, value] : predicted) {
    if (role == Role::kAction) continue;
    auto it = truth.find(role);
    if (it != truth.end() && it->second == value) ++correct;
  }
}

nlohmann::json Tally::ToJson(bool command) const {
  auto rate = [&](int k) { return n ? static_cast<double>(k) / n : 0.0; };
  nlohmann::json j = {{"n", n},
                      {"exact", rate(exact)},
                      {"coverage", rate(parsed)},
                      {"no_parse", n ? 1.0 - rate(parsed) : 0.0},
                      {"role_precision", roles.Precision()},
                      {"role_recall", roles.Recall()},
                      {"role_f1", roles.F1()}};
  if (command) {
    j["belief_exact"] = rate(belief_exact);
    j["action"] = rate(action_right);
  }
  return j;
}

void CommandEvaluation::AddCommand(const TaskValues& task, const TaskValues& top, const TaskValues& belief,
                                   bool parsed) {
  const bool belief_right = belief == task;  // every role of the task and no other
  for (const std::string& group : {task.at(Role::kAction), std::string("all")}) {
    Tally& t = commands_[group];
    ++t.n;
    t.parsed += parsed;
    t.exact += top == task;
    t.belief_exact += belief_right;
    auto action = top.find(Role::kAction);
    t.action_right += action != top.end() && action->second == task.at(Role::kAction);
    t.roles.Add(task, top);
  }
}

void CommandEvaluation::AddAnswer(Role role, const std::string& truth, const std::string& answer, bool parsed) {
  TaskValues t{{role, truth}}, a;
  if (!answer.empty()) a[role] = answer;
  for (const std::string& group : {std::string(RoleName(role)), std::string("all")}) {
    Tally& tally = answers_[group];
    ++tally.n;
    tally.parsed += parsed;
    tally.exact += answer == truth;
    tally.roles.Add(t, a);
  }
}

const Tally& CommandEvaluation::Commands(const std::string& action) const {
  static const Tally kEmpty;
  auto it = commands_.find(action);
  return it == commands_.end() ? kEmpty : it->second;
}

const Tally& CommandEvaluation::Answers(const std::string& role) const {
  static const Tally kEmpty;
  auto it = answers_.find(role);
  return it == answers_.end() ? kEmpty : it->second;
}

double CommandEvaluation::LatencyPercentile(double p) const {
  if (latencies_ms_.empty()) return 0;
  std::vector<double> sorted = latencies_ms_;
  std::sort(sorted.begin(), sorted.end());
  // Nearest rank: the smallest value with at least p of the values at or below it.
  size_t rank = static_cast<size_t>(std::ceil(p * sorted.size()));
  return sorted[std::min(sorted.size() - 1, rank == 0 ? 0 : rank - 1)];
}

std::string CommandEvaluation::Report() const {
  std::ostringstream out;
  out << "commands (top grounded action vs task)\n";
  for (const char* a : kActions) out << "  " << TallyLine(a, Commands(a), true) << "\n";
  out << "  " << TallyLine("all", Commands("all"), true) << "\n";
  out << "role answers (top atom fitting the role vs task)\n";
  for (Role r : kAllRoles)
    if (Answers(RoleName(r)).n) out << "  " << TallyLine(RoleName(r), Answers(RoleName(r)), false) << "\n";
  out << "  " << TallyLine("all", Answers("all"), false) << "\n";
  char buf[128];
  std::snprintf(buf, sizeof buf, "latency (parse + ground per command): p50=%.2f ms p99=%.2f ms n=%zu\n",
                LatencyPercentile(0.5), LatencyPercentile(0.99), latencies_ms_.size());
  out << buf;
  return out.str();
}

nlohmann::json CommandEvaluation::ToJson() const {
  nlohmann::json commands = nlohmann::json::object(), answers = nlohmann::json::object();
  for (const char* a : kActions) commands[a] = Commands(a).ToJson(true);
  commands["all"] = Commands("all").ToJson(true);
  for (Role r : kAllRoles)
    if (Answers(RoleName(r)).n) answers[RoleName(r)] = Answers(RoleName(r)).ToJson(false);
  answers["all"] = Answers("all").ToJson(false);
  return {{"commands", commands},
          {"answers", answers},
          {"latency_ms", {{"p50", LatencyPercentile(0.5)}, {"p99", LatencyPercentile(0.99)}, {"n", latencies_ms_.size()}}}};
}

}  // namespace gda::dialog
