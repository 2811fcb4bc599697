// TaskDialog: the new-word and active-learning sub-dialogs and re-grounding.
#include <spdlog/spdlog.h>

#include <algorithm>

#include "agent/dialog/task_dialog.h"
#include "agent/semantics/term_reader.h"

namespace gda::dialog {

Status TaskDialog::AddEntries(const std::vector<std::string>& lines) {
  std::lock_guard<std::mutex> lock(model_->parse_mutex());
  for (const std::string& line : lines) {
    auto entry = model_->lexicon().ParseLine(line);
    if (!entry.ok()) return entry.status();
    extra_entries_.push_back(std::move(*entry));
    learned_lines_.push_back(line);
  }
  return Status::Ok();
}

void TaskDialog::HandleNewWordAnswer(bool yes) {
  const std::string word = new_word_->word;
  auto resume = [&] {
    new_word_.reset();
    FinishTaskText(UnderstandText(stashed_text_,
                                  stashed_question_.kind == QuestionKind::kOpenRole
                                      ? std::optional<Role>(stashed_question_.role)
                                      : std::nullopt,
                                  IsTaskQuestion(stashed_question_.kind)),
                   stashed_question_);
  };
  auto ask_neighbour = [&] {
    Question q{QuestionKind::kNewWordSynonym};
    q.word = word;
    q.neighbour = new_word_->neighbours[neighbour_index_];
    reply_ = Ask(q, "");
  };
  auto learn_new_concept = [&] {
    // None of the neighbours (or none to ask: its near words were all siblings
    // or antonyms): a new concept with its own (untrained) model.
    {
      std::lock_guard<std::mutex> lock(model_->parse_mutex());
      semantics::Ontology& ontology = model_->lexicon().ontology();
      auto type = ontology.types().Parse("<i,t>");
      if (type.ok()) {
        // A name the ontology has with another type keeps it; the concept model is still made.
        if (auto added = ontology.Add(word, *type, false); !added.ok())
          spdlog::warn("new concept '{}': {}", word, added.status().message());
      }
    }
    // The lines are built here from a plain word: they always read.
    if (Status added = AddEntries(NewConceptEntryLines(word)); !added.ok())
      spdlog::warn("new concept '{}': {}", word, added.message());
    // Fails only for a word that is not lower-case letters, '_' or '-': logged, the dialog goes on.
    if (Status made = concepts_.Has(word) ? Status::Ok() : concepts_.AddPredicate(word); !made.ok())
      spdlog::warn("new concept '{}': {}", word, made.message());
    learned_words_.push_back({word, ""});
    resume();
  };
  if (pending_.kind == QuestionKind::kNewWordIsPerceptual) {
    if (!yes) return resume();  // not a property of things: leave it to similar-word borrowing
    if (new_word_->neighbours.empty()) return learn_new_concept();
    return ask_neighbour();
  }
  const std::string neighbour = pending_.neighbour;
  synonymy_.push_back({word, neighbour, yes});
  if (yes) {
    std::vector<std::string> lines;
    {
      std::lock_guard<std::mutex> lock(model_->parse_mutex());
      lines = SynonymEntryLines(word, neighbour, model_->lexicon(), model_->kb());
    }
    if (Status added = AddEntries(lines); !added.ok()) spdlog::warn("synonym '{}': {}", word, added.message());
    std::string of = concepts_.Canonical(neighbour);
    if (Status linked = of.empty() ? Status::Ok() : concepts_.AddSynonym(word, of); !linked.ok())
      spdlog::warn("synonym '{}' of '{}': {}", word, of, linked.message());
    learned_words_.push_back({word, neighbour});
    return resume();
  }
  if (++neighbour_index_ < new_word_->neighbours.size()) return ask_neighbour();
  learn_new_concept();
}

void TaskDialog::LearnLabel(const std::string& word, int oidx, bool applies) {
  if (concepts_.AddLabel(word, oidx, applies, /*retrain=*/false).ok()) labels_.push_back({word, oidx, applies});
  // The worker has told us about (word, object): a yes/no about it later in the
  // HIT would ask the same thing again (the HIT's next dialogs start from the
  // snapshot's labels, so only this key remembers it).
  Question same(QuestionKind::kConceptYesNo);
  same.word = word;
  same.oidx = oidx;
  asked_.insert(same.Key());
}

void TaskDialog::HandleConceptAnswer(const DialogInput& input) {
  const std::string word = pending_.word;
  if (pending_.kind == QuestionKind::kConceptShow) {
    if (input.kind == InputKind::kObject) {
      LearnLabel(word, input.oidx, true);
    } else {
      // None of them: the word applies to none of the nearby objects.
      for (int o : context_.nearby) LearnLabel(word, o, false);
    }
  } else {
    Understanding u;
    std::optional<bool> yes = YesNo(input, &u);
    if (!yes) return ReAsk();
    LearnLabel(word, pending_.oidx, *yes);
  }
  ++concept_questions_;
  // The label is kept either way; a predicate that cannot train keeps the model it had.
  if (Status trained = concepts_.Train(word); !trained.ok())
    spdlog::warn("concept '{}': {}", word, trained.message());
  Reground();
}

void TaskDialog::Reground() { Replay(/*events_changed=*/false); }

void TaskDialog::Replay(bool events_changed) {
  std::lock_guard<std::mutex> lock(model_->parse_mutex());
  Reading::GroundedFrom from;  // what the grounder asks while it grounds one reading
  grounding::Grounder grounder = MakeGrounder(&from);
  const semantics::Ontology& ontology = model_->lexicon().ontology();
  // The grounder would give the groundings the reading has: the same ontology, role and answers.
  auto same_as_before = [&](const Reading& r, std::optional<Role> asked_role) {
    const Reading::GroundedFrom& g = r.grounded_from;
    if (!g.valid || g.ontology_size != ontology.size() || g.asked_role != asked_role) return false;
    for (size_t i = 0; i < g.asked.size(); ++i)
      if (concepts_.Confidence(g.asked[i].first, g.asked[i].second) != g.answers[i]) return false;
    return true;
  };
  // The concept answer changed nothing any reading asked (most do not: a walk,
  // or another word): the events give the belief held now.
  if (!events_changed && std::all_of(events_.begin(), events_.end(), [&](const BeliefEvent& e) {
        return std::all_of(e.readings.begin(), e.readings.end(),
                           [&](const Reading& r) { return same_as_before(r, e.asked_role); });
      }))
    return;
  BeliefState belief = initial_belief_;  // a copy shares its value lists: no sort, no strings copied
  for (BeliefEvent& e : events_) {
    if (e.kind == BeliefEvent::Kind::kConfirm) {
      belief.Confirm(e.role, e.value);
      continue;
    }
    if (e.kind == BeliefEvent::Kind::kDeny) {
      belief.Deny(e.role, e.value);
      continue;
    }
    std::optional<semantics::TermPool> pool;
    for (Reading& r : e.readings) {
      if (same_as_before(r, e.asked_role)) continue;
      r.grounded_from.valid = false;
      if (!pool) pool.emplace(&model_->lexicon().pool());
      auto term = semantics::ReadTerm(&*pool, r.form);
      if (!term.ok()) continue;  // keeps the groundings it had
      from = Reading::GroundedFrom();
      auto groundings = grounder.Ground(&*pool, *term);
      if (!groundings.ok()) continue;
      KeepGroundings(*groundings, ontology, e.asked_role, &r);
      from.valid = true;
      from.ontology_size = ontology.size();
      from.asked_role = e.asked_role;
      r.grounded_from = std::move(from);
    }
    belief.Update(RoleDistributionsOf(e.readings, ontology, e.asked_role), e.rho);
  }
  belief_ = std::move(belief);
}

}  // namespace gda::dialog
