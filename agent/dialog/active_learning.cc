#include "agent/dialog/active_learning.h"

#include <algorithm>
#include <cmath>

namespace gda::dialog {

double Uncertainty(const perception::ConceptStore& concepts, const std::string& word, const std::vector<int>& items) {
  if (items.empty()) return 0;
  // The model looked up once, not per item (concepts.Confidence's two map walks each).
  const perception::ConceptModel* model = concepts.Find(word);
  if (!model) return 1 - 0.5;  // every item at 0.5, as Confidence() of an unknown word
  return Uncertainty(*model, items);
}

double Uncertainty(const perception::ConceptModel& model, const std::vector<int>& items) {
  if (items.empty()) return 0;
  double sum = 0;
  for (int o : items) {
    double c = model.Confidence(o);
    sum += std::max(c, 1 - c);
  }
  return 1 - sum / static_cast<double>(items.size());
}

namespace {

// The question to ask about `word`, if one not yet asked exists.
std::optional<Question> QuestionFor(const ConceptQuestionContext& ctx, const std::string& word) {
  const perception::ConceptModel* model = ctx.concepts->Find(word);
  bool some_positive = false;
  std::vector<int> unlabelled;
  for (int o : ctx.nearby) {
    bool labelled = false;
    if (model) {
      auto it = model->labels().find(o);
      if (it != model->labels().end() && it->second.total() > 0) {
        labelled = true;
        some_positive = some_positive || it->second.Majority() > 0;
      }
    }
    if (!labelled) unlabelled.push_back(o);
  }
  Question show;
  show.kind = QuestionKind::kConceptShow;
  show.word = word;
  show.objects = ctx.nearby;
  if (!some_positive && !unlabelled.empty() && !ctx.asked->count(show.Key())) return show;
  // Yes/no about the unlabelled nearby object the model is least sure of.
  // concepts->Confidence(word, o), with the model found once above.
  auto confidence = [model](int o) { return model ? model->Confidence(o) : 0.5; };
  std::stable_sort(unlabelled.begin(), unlabelled.end(), [&](int a, int b) {
    return std::abs(confidence(a) - 0.5) < std::abs(confidence(b) - 0.5);
  });
  for (int o : unlabelled) {
    Question q;
    q.kind = QuestionKind::kConceptYesNo;
    q.word = word;
    q.oidx = o;
    q.objects = {o};
    if (!ctx.asked->count(q.Key())) return q;
  }
  return std::nullopt;
}

}  // namespace

std::optional<Question> NextConceptQuestion(const ConceptQuestionContext& ctx, std::mt19937_64* rng) {
  if (!ctx.concepts || ctx.nearby.empty()) return std::nullopt;
  for (const std::string& word : ctx.on_topic) {
    if (!ctx.concepts->Has(word)) continue;
    if (auto q = QuestionFor(ctx, word)) return q;
  }
  if (!ctx.off_topic) return std::nullopt;
  std::vector<std::string> words;
  std::vector<double> weights;
  // Every predicate with its own model, as Predicates() lists them; each model is at hand (no Find per word).
  for (const auto& [word, model] : ctx.concepts->models()) {
    if (std::find(ctx.on_topic.begin(), ctx.on_topic.end(), word) != ctx.on_topic.end()) continue;
    double u = Uncertainty(*model, ctx.items);
    if (u <= 0) continue;
    words.push_back(word);
    weights.push_back(u);
  }
  // Sample without replacement until a word has a question left.
  while (!words.empty()) {
    std::discrete_distribution<size_t> pick(weights.begin(), weights.end());
    size_t i = pick(*rng);
    if (auto q = QuestionFor(ctx, words[i])) return q;
    words.erase(words.begin() + static_cast<long>(i));
    weights.erase(weights.begin() + static_cast<long>(i));
  }
  return std::nullopt;
}

}  // namespace gda::dialog
