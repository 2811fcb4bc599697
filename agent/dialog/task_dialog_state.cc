// TaskDialog: saving the whole dialog state to JSON and restoring it exactly.
#include <spdlog/spdlog.h>

#include <optional>
#include <sstream>

#include "agent/dialog/task_dialog.h"
#include "agent/util/strings.h"

namespace gda::dialog {
namespace {

constexpr int kStateVersion = 1;

// The random source is saved as the number of draws since its seed when that
// is small (a few per concept question), 20 bytes instead of its 6 KB text;
// past this many draws, as the text.
constexpr int kMaxCountedDraws = 1024;

// The draws `rng` has made since `seed`, if at most kMaxCountedDraws.
std::optional<int> DrawsSinceSeed(const std::mt19937_64& rng, uint64_t seed) {
  std::mt19937_64 probe(seed);
  for (int n = 0; n <= kMaxCountedDraws; ++n, probe.discard(1))
    if (probe == rng) return n;
  return std::nullopt;
}

nlohmann::json ReadingsToJson(const std::vector<Reading>& readings) {
  nlohmann::json out = nlohmann::json::array();
  for (const Reading& r : readings) {
    nlohmann::json g = nlohmann::json::array();
    for (const auto& [d, c] : r.groundings) g.push_back({d, c});
    out.push_back({{"category", r.category}, {"form", r.form}, {"score", r.score}, {"weight", r.weight}, {"groundings", g}});
  }
  return out;
}

std::vector<Reading> ReadingsFromJson(const nlohmann::json& j) {
  std::vector<Reading> out;
  for (const auto& r : j) {
    Reading reading{r.at("category").get<std::string>(), r.at("form").get<std::string>(), r.at("score").get<double>(),
                    r.at("weight").get<double>(), {}, {}, {}};
    for (const auto& g : r.at("groundings")) reading.groundings.push_back({g[0].get<std::string>(), g[1].get<double>()});
    out.push_back(std::move(reading));
  }
  return out;
}

}  // namespace

nlohmann::json TaskDialog::SaveState() const {
  // Fresh from Open(): what opened it is the whole state (the dialog is a
  // function of the agent and its context), a few hundred bytes instead of
  // the full belief, and a twentieth of the cost (every dialog saves this).
  if (only_opened_)
    return {{"version", kStateVersion},
            {"snapshot", model_->id()},
            {"opening",
             {{"nearby", context_.nearby},
              {"seed", context_.seed},
              {"asked_before", context_.asked_before},
              {"asked_of_worker", context_.asked_of_worker}}}};
  nlohmann::json rng;
  if (std::optional<int> draws = DrawsSinceSeed(rng_, context_.seed)) {
    rng = *draws;
  } else {
    std::ostringstream text;
    text << rng_;
    rng = text.str();
  }
  nlohmann::json events = nlohmann::json::array();
  for (const BeliefEvent& e : events_) {
    events.push_back({{"kind", static_cast<int>(e.kind)},
                      {"role", RoleName(e.role)},
                      {"value", e.value},
                      {"rho", e.rho},
                      {"asked_role", e.asked_role ? RoleName(*e.asked_role) : ""},
                      {"readings", ReadingsToJson(e.readings)}});
  }
  nlohmann::json labels = nlohmann::json::array(), synonymy = nlohmann::json::array(), words = nlohmann::json::array();
  for (const auto& [w, o, a] : labels_) labels.push_back({w, o, a});
  for (const auto& [w, n, a] : synonymy_) synonymy.push_back({w, n, a});
  for (const auto& [w, of] : learned_words_) words.push_back({w, of});
  nlohmann::json denied_tasks = nlohmann::json::array();
  for (const auto& task : denied_tasks_) {
    nlohmann::json t = nlohmann::json::object();
    for (const auto& [r, v] : task) t[RoleName(r)] = v;
    denied_tasks.push_back(t);
  }
  return {{"version", kStateVersion},
          {"denied_tasks", denied_tasks},
          {"snapshot", model_->id()},
          {"nearby", context_.nearby},
          {"seed", context_.seed},
          {"rng", rng},
          {"belief", belief_.ToJson()},
          {"memory", memory_.ToJson()},
          {"events", events},
          {"pending", pending_.ToJson()},
          {"last_key", last_key_},
          {"asked", OwnKeys()},
          {"inherited", std::vector<std::string>(inherited_.begin(), inherited_.end())},
          {"turns", turns_},
          {"opening_answered", opening_answered_},
          {"preface", preface_},
          {"new_word", new_word_ ? nlohmann::json{{"word", new_word_->word}, {"neighbours", new_word_->neighbours}}
                                 : nlohmann::json(nullptr)},
          {"neighbour_index", neighbour_index_},
          {"stashed_text", stashed_text_},
          {"stashed_question", stashed_question_.ToJson()},
          {"words_seen", std::vector<std::string>(words_seen_.begin(), words_seen_.end())},
          {"new_words_asked", new_words_asked_},
          {"learned_lines", learned_lines_},
          {"learned_words", words},
          {"in_concept_questions", in_concept_questions_},
          {"concept_questions", concept_questions_},
          {"concept_framing_said", concept_framing_said_},
          {"task_questions", task_questions_},
          {"framed_before", framed_before_},
          {"on_topic", on_topic_},
          {"labels", labels},
          {"synonymy", synonymy}};  // no "record": the last turn's is stored with the turn
}

std::vector<std::string> TaskDialog::OwnKeys() const {
  std::vector<std::string> own;
  for (const std::string& k : asked_)
    if (!inherited_.count(k)) own.push_back(k);
  return own;
}

nlohmann::json TaskDialog::ClosedState() const {
  std::vector<std::string> concept;
  for (std::string& k : OwnKeys())
    if (StartsWith(k, "concept_")) concept.push_back(std::move(k));
  return {{"version", kStateVersion}, {"closed", true}, {"asked", concept}};
}

Result<std::unique_ptr<TaskDialog>> TaskDialog::Restore(const AgentModel* model, const nlohmann::json& s) {
  if (!s.is_object() || s.value("version", 0) != kStateVersion)
    return Status::InvalidArgument("dialog state: missing or unsupported version");
  if (IsClosedState(s)) return Status::InvalidArgument("dialog state: the dialog is closed (finished) and cannot go on");
  try {
    if (auto opening = s.find("opening"); opening != s.end()) {
      DialogContext context{opening->at("nearby").get<std::vector<int>>(), opening->at("seed").get<uint64_t>(),
                            opening->at("asked_before").get<std::vector<std::string>>(),
                            opening->at("asked_of_worker").get<std::vector<std::string>>()};
      auto d = std::make_unique<TaskDialog>(model, std::move(context));
      d->Open();  // the same opening question and random draws as when it was saved
      d->record_ = nlohmann::json::object();  // (a restored dialog has no last turn to record)
      return d;
    }
    DialogContext context{s.at("nearby").get<std::vector<int>>(), s.at("seed").get<uint64_t>(), {}, {}};
    auto d = std::make_unique<TaskDialog>(model, context);
    if (const nlohmann::json& rng = s.at("rng"); rng.is_number_integer()) {
      d->rng_.discard(rng.get<unsigned long long>());  // draws since the seed the constructor gave it
    } else {
      std::istringstream text(rng.get<std::string>());
      text >> d->rng_;
    }
    auto belief = BeliefState::FromJson(s.at("belief"), model->config().belief);
    if (!belief.ok()) return belief.status();
    d->memory_ = PolicyMemory::FromJson(s.at("memory"));
    for (const auto& t : s.at("denied_tasks")) {
      std::map<Role, std::string> task;
      for (const auto& [r, v] : t.items())
        if (auto role = RoleFromName(r)) task[*role] = v.get<std::string>();
      d->denied_tasks_.push_back(task);
    }
    for (const auto& e : s.at("events")) {
      BeliefEvent event;
      event.kind = static_cast<BeliefEvent::Kind>(e.at("kind").get<int>());
      event.role = RoleFromName(e.at("role").get<std::string>()).value_or(Role::kAction);
      event.value = e.at("value").get<std::string>();
      event.rho = e.at("rho").get<double>();
      event.asked_role = RoleFromName(e.at("asked_role").get<std::string>());
      event.readings = ReadingsFromJson(e.at("readings"));
      d->events_.push_back(std::move(event));
    }
    auto pending = Question::FromJson(s.at("pending"));
    auto stashed = Question::FromJson(s.at("stashed_question"));
    if (!pending.ok()) return pending.status();
    if (!stashed.ok()) return stashed.status();
    d->pending_ = *pending;
    d->stashed_question_ = *stashed;
    d->last_key_ = s.at("last_key").get<std::string>();
    for (const auto& k : s.at("asked")) d->asked_.insert(k.get<std::string>());
    // States saved before "inherited" listed every key under "asked".
    for (const auto& k : s.value("inherited", nlohmann::json::array())) d->inherited_.insert(k.get<std::string>());
    d->asked_.insert(d->inherited_.begin(), d->inherited_.end());
    d->turns_ = s.at("turns").get<int>();
    d->opening_answered_ = s.at("opening_answered").get<bool>();
    d->preface_ = s.at("preface").get<std::string>();
    if (!s.at("new_word").is_null())
      d->new_word_ = NewWord{s["new_word"].at("word").get<std::string>(),
                             s["new_word"].at("neighbours").get<std::vector<std::string>>()};
    d->neighbour_index_ = s.at("neighbour_index").get<size_t>();
    d->stashed_text_ = s.at("stashed_text").get<std::string>();
    for (const auto& w : s.at("words_seen")) d->words_seen_.insert(w.get<std::string>());
    d->new_words_asked_ = s.at("new_words_asked").get<int>();
    d->in_concept_questions_ = s.at("in_concept_questions").get<bool>();
    d->concept_questions_ = s.at("concept_questions").get<int>();
    d->concept_framing_said_ = s.at("concept_framing_said").get<bool>();
    // States saved before the count existed: past the opening, the command has been tried.
    d->task_questions_ = s.value("task_questions", d->turns_ > 0 ? 2 : 1);
    d->framed_before_ = s.value("framed_before", false);
    d->on_topic_ = s.at("on_topic").get<std::vector<std::string>>();
    for (const auto& sy : s.at("synonymy")) d->synonymy_.push_back({sy[0], sy[1], sy[2]});
    d->record_ = s.value("record", nlohmann::json::object());  // states saved before kept the last turn's
    // Re-learn what the dialog learnt: new words' entries and concepts, then labels.
    {
      std::lock_guard<std::mutex> lock(model->parse_mutex());
      semantics::Ontology& ontology = model->lexicon().ontology();
      auto type = ontology.types().Parse("<i,t>");
      for (const auto& w : s.at("learned_words")) {
        if (!w[1].get<std::string>().empty() || !type.ok()) continue;
        // As when the dialog learnt it (task_dialog_learning.cc): a clash is logged, not fatal.
        if (auto added = ontology.Add(w[0].get<std::string>(), *type, false); !added.ok())
          spdlog::warn("restoring new concept '{}': {}", w[0].get<std::string>(), added.status().message());
      }
    }
    GDA_RETURN_IF_ERROR(d->AddEntries(s.at("learned_lines").get<std::vector<std::string>>()));
    for (const auto& w : s.at("learned_words")) {
      const std::string word = w[0], of = w[1];
      d->learned_words_.push_back({word, of});
      // A failure is logged and the restore goes on, as when the dialog learnt the word.
      Status relearnt;
      if (of.empty()) {
        if (!d->concepts_.Has(word)) relearnt = d->concepts_.AddPredicate(word);
      } else if (std::string canonical = d->concepts_.Canonical(of); !canonical.empty()) {
        relearnt = d->concepts_.AddSynonym(word, canonical);
      }
      if (!relearnt.ok()) spdlog::warn("restoring learnt word '{}': {}", word, relearnt.message());
    }
    std::set<std::string> touched;
    for (const auto& l : s.at("labels")) {
      d->LearnLabel(l[0].get<std::string>(), l[1].get<int>(), l[2].get<bool>());
      touched.insert(l[0].get<std::string>());
    }
    for (const std::string& w : touched)
      if (Status trained = d->concepts_.Train(w); !trained.ok())
        spdlog::warn("restoring concept '{}': {}", w, trained.message());
    d->belief_ = std::move(*belief);
    return d;
  } catch (const nlohmann::json::exception& e) {
    return Status::InvalidArgument(std::string("dialog state: ") + e.what());
  }
}

}  // namespace gda::dialog
