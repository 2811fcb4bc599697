#include "agent/learning/validation.h"

#include <spdlog/spdlog.h>

#include <algorithm>
#include <cmath>
#include <map>

#include "agent/dialog/command_eval.h"
#include "agent/dialog/understanding.h"
#include "agent/grounding/knowledge_base.h"
#include "agent/parser/cky_parser.h"

namespace gda::learning {
namespace {

uint64_t Fnv1a(const std::string& s, uint64_t seed) {
  uint64_t h = 1469598103934665603ull ^ (seed * 0x9e3779b97f4a7c15ull);
  for (unsigned char c : s) h = (h ^ c) * 1099511628211ull;
  return h;
}

// ROC-AUC of scores against 0/1 labels (ties count half); 0.5 without both classes.
double Auc(const std::vector<std::pair<double, int>>& scored) {
  double pos = 0, neg = 0, wins = 0;
  for (const auto& [s, y] : scored) (y ? pos : neg) += 1;
  if (pos == 0 || neg == 0) return 0.5;
  for (const auto& [sp, yp] : scored) {
    if (!yp) continue;
    for (const auto& [sn, yn] : scored) {
      if (yn) continue;
      wins += sp > sn ? 1.0 : sp == sn ? 0.5 : 0.0;
    }
  }
  return wins / (pos * neg);
}

}  // namespace

nlohmann::json ValidationFigures::ToJson() const {
  return {{"commands", commands},         {"full_task", full_task},   {"action", action},
          {"parsed", parsed},             {"role_f1", role_f1},       {"score", Score()},
          {"concept_auc", concept_auc},   {"concept_predicates", concept_predicates},
          {"full_task_by_action", full_task_by_action}, {"answers", answers},
          {"answer_accuracy", answer_accuracy}};
}

bool ValidationFigures::NoWorseThan(const ValidationFigures& other) const {
  constexpr double kEps = 1e-9;
  if (commands > 0 && other.commands > 0) {
    if (full_task + kEps < other.full_task || action + kEps < other.action) return false;
  }
  if (concept_predicates > 0 && other.concept_predicates > 0 && concept_auc + kEps < other.concept_auc) return false;
  return true;
}

SignTest PairedSignTest(const ValidationFigures& a, const ValidationFigures& b) {
  SignTest t;
  if (a.items.size() != b.items.size()) return t;
  for (size_t i = 0; i < a.items.size(); ++i) t.better += a.items[i] > b.items[i], t.worse += a.items[i] < b.items[i];
  const int n = t.better + t.worse;
  if (n == 0) return t;
  t.p = BinomialUpperTail(t.better, n, 0.5);
  return t;
}

double BinomialUpperTail(int k, int n, double p) {
  if (k <= 0 || p >= 1) return 1;
  if (k > n || p <= 0) return 0;
  double tail = 0;  // summed in logs
  for (int i = k; i <= n; ++i)
    tail += std::exp(std::lgamma(n + 1.0) - std::lgamma(i + 1.0) - std::lgamma(n - i + 1.0) + i * std::log(p) +
                     (n - i) * std::log1p(-p));
  return std::min(1.0, tail);
}

bool IsValidationWorker(const std::string& worker, double share, uint64_t seed) {
  if (share <= 0) return false;
  return static_cast<double>(Fnv1a(worker, seed) % 10000) < share * 10000;
}

void SplitByWorker(const Conversations& all, double share, uint64_t seed, Conversations* train,
                   Conversations* validation) {
  *train = Conversations();
  *validation = Conversations();
  for (const FinishedDialog& d : all.dialogs)
    (IsValidationWorker(d.worker, share, seed) ? validation : train)->dialogs.push_back(d);
  for (const ConceptVote& v : all.labels)
    (IsValidationWorker(v.worker, share, seed) ? validation : train)->labels.push_back(v);
  for (const SynonymyVote& v : all.synonymy)
    (IsValidationWorker(v.worker, share, seed) ? validation : train)->synonymy.push_back(v);
}

void ScoreCommands(const parser::Lexicon& lexicon, const parser::Weights& weights,
                   const parser::SimilarityIndex* similarity, const world::Office& office,
                   const std::vector<int>& items, const perception::ConceptStore& concepts,
                   const std::vector<FinishedDialog>& dialogs, ValidationFigures* out) {
  // The parser interns categories; the lexicon is logically const here.
  parser::Lexicon& lex = const_cast<parser::Lexicon&>(lexicon);
  parser::CkyParser parser(&lex, &weights, similarity);
  auto kb = grounding::KnowledgeBase::Build(office, lexicon.ontology());
  if (!kb.ok()) return;
  grounding::Grounder grounder(&*kb, &lexicon.ontology(), grounding::GroundingOptions{items},
                               [&concepts](const std::string& p, int o) { return concepts.Confidence(p, o); });
  dialog::CommandEvaluation eval;
  for (const FinishedDialog& d : dialogs) {
    if (!d.performed || d.commands.empty()) continue;
    dialog::UnderstandingOptions options;
    options.command = true;
    dialog::Understanding u = dialog::Understand(parser, grounder, *kb, d.commands.front(), options);
    const dialog::TaskValues top = dialog::TopAction(u);
    eval.AddCommand(d.drawn, top, dialog::BeliefArgmax(u), !u.readings.empty());
    {
      dialog::RoleCounts roles;
      roles.Add(d.drawn, top);
      auto action = top.find(dialog::Role::kAction);
      out->items.push_back((top == d.drawn ? 1.0 : 0.0) +
                           (action != top.end() && action->second == d.drawn.at(dialog::Role::kAction) ? 1.0 : 0.0) +
                           roles.F1());
    }
    if (spdlog::should_log(spdlog::level::trace)) {  // what a round changed, command by command
      std::string got;
      for (const auto& [role, value] : top) got += std::string(got.empty() ? "" : " ") + dialog::RoleName(role) + "=" + value;
      spdlog::trace("validation: {} => {}", d.commands.front(), got);
    }
    for (const dialog::RoleAnswer& a : d.role_answers) {
      auto truth = d.drawn.find(a.role);
      if (truth == d.drawn.end()) continue;  // asked about a role the task does not have
      options.command = false;
      options.asked_role = a.role;
      dialog::Understanding ua = dialog::Understand(parser, grounder, *kb, a.utterance, options);
      const std::string answer = dialog::TopAnswer(ua, a.role, lexicon.ontology());
      eval.AddAnswer(a.role, truth->second, answer, !ua.readings.empty());
      out->items.push_back(answer == truth->second ? 1.0 : 0.0);
    }
  }
  const dialog::Tally& all = eval.Commands("all");
  out->commands = all.n;
  auto rate = [&](int k) { return all.n ? static_cast<double>(k) / all.n : 0.0; };
  out->full_task = rate(all.exact);
  out->action = rate(all.action_right);
  out->parsed = rate(all.parsed);
  out->role_f1 = all.roles.F1();
  const dialog::Tally& answers = eval.Answers("all");
  out->answers = answers.n;
  out->answer_accuracy = answers.n ? static_cast<double>(answers.exact) / answers.n : 0.0;
  for (const char* action : {"walk", "bring", "move"}) {
    const dialog::Tally& t = eval.Commands(action);
    out->full_task_by_action[action] = t.n ? static_cast<double>(t.exact) / t.n : 0.0;
  }
}

void ScoreConcepts(const perception::ConceptStore& concepts, const std::vector<ConceptVote>& votes,
                   ValidationFigures* out) {
  std::map<std::string, std::map<int, int>> margin;  // predicate -> oidx -> yes minus no
  for (const ConceptVote& v : votes) margin[v.predicate][v.oidx] += v.applies ? 1 : -1;
  double total = 0;
  int n = 0;
  for (const auto& [predicate, objects] : margin) {
    std::vector<std::pair<double, int>> scored;
    for (const auto& [oidx, m] : objects)
      if (m != 0) scored.push_back({concepts.Confidence(predicate, oidx), m > 0});
    int pos = 0;
    for (const auto& s : scored) pos += s.second;
    if (pos == 0 || pos == static_cast<int>(scored.size())) continue;
    total += Auc(scored);
    ++n;
  }
  out->concept_predicates = n;
  out->concept_auc = n ? total / n : 0.5;
}

ValidationFigures Validate(const dialog::AgentModel& model, const Conversations& validation) {
  ValidationFigures f;
  std::lock_guard<std::mutex> lock(model.parse_mutex());
  ScoreCommands(model.lexicon(), model.weights(), model.similarity(), model.world().office(), model.config().items,
                model.concepts(), validation.dialogs, &f);
  ScoreConcepts(model.concepts(), validation.labels, &f);
  return f;
}

}  // namespace gda::learning
