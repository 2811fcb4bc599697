#include "agent/dialog/agent_config.h"

namespace gda::dialog {

nlohmann::json AgentConfig::ToJson() const {
  nlohmann::json j = {{"unknown_prior", belief.unknown_prior},
                       {"action_unknown_prior", belief.action_unknown_prior},
                       {"rho", belief.rho},
                       {"rho_first", belief.rho_first},
                       {"denial_keep", belief.denial_keep},
                       {"name_share", belief.name_share},
                       {"confirm_threshold", policy.confirm_threshold},
                       {"open_asks_before_choice", policy.open_asks_before_choice},
                       {"max_choice_options", policy.max_choice_options},
                       {"short_list_size", policy.short_list_size},
                       {"short_list_ratio", policy.short_list_ratio},
                       {"whole_list_after_none", policy.whole_list_after_none},
                       {"implicit_action", policy.implicit_action},
                       {"parse_k", parse_k},
                       {"max_concept_questions", max_concept_questions},
                       {"off_topic_questions", off_topic_questions},
                       {"max_new_word_neighbours", max_new_word_neighbours},
                       {"new_word_min_similarity", new_word_min_similarity},
                       {"max_new_words", max_new_words},
                       {"items", items}};
  if (!not_property_words.empty()) j["not_property_words"] = not_property_words;  // older snapshots' files unchanged
  return j;
}

Result<AgentConfig> AgentConfig::FromJson(const nlohmann::json& j) {
  AgentConfig c;
  if (!j.is_object()) return Status::InvalidArgument("agent config must be a JSON object");
  try {
    c.belief.unknown_prior = j.value("unknown_prior", c.belief.unknown_prior);
    c.belief.action_unknown_prior = j.value("action_unknown_prior", c.belief.action_unknown_prior);
    c.belief.rho = j.value("rho", c.belief.rho);
    c.belief.rho_first = j.value("rho_first", c.belief.rho_first);
    c.belief.denial_keep = j.value("denial_keep", c.belief.denial_keep);
    c.belief.name_share = j.value("name_share", c.belief.name_share);
    c.policy.confirm_threshold = j.value("confirm_threshold", c.policy.confirm_threshold);
    c.policy.open_asks_before_choice = j.value("open_asks_before_choice", c.policy.open_asks_before_choice);
    c.policy.max_choice_options = j.value("max_choice_options", c.policy.max_choice_options);
    c.policy.short_list_size = j.value("short_list_size", c.policy.short_list_size);
    c.policy.short_list_ratio = j.value("short_list_ratio", c.policy.short_list_ratio);
    c.policy.whole_list_after_none = j.value("whole_list_after_none", c.policy.whole_list_after_none);
    c.policy.implicit_action = j.value("implicit_action", c.policy.implicit_action);
    c.parse_k = j.value("parse_k", c.parse_k);
    c.max_concept_questions = j.value("max_concept_questions", c.max_concept_questions);
    c.off_topic_questions = j.value("off_topic_questions", c.off_topic_questions);
    c.max_new_word_neighbours = j.value("max_new_word_neighbours", c.max_new_word_neighbours);
    c.new_word_min_similarity = j.value("new_word_min_similarity", c.new_word_min_similarity);
    c.max_new_words = j.value("max_new_words", c.max_new_words);
    c.items = j.value("items", c.items);
    c.not_property_words = j.value("not_property_words", c.not_property_words);
  } catch (const nlohmann::json::exception& e) {
    return Status::InvalidArgument(std::string("agent config: ") + e.what());
  }
  for (double p : {c.belief.unknown_prior, c.belief.action_unknown_prior, c.belief.rho, c.belief.rho_first,
                   c.belief.denial_keep, c.belief.name_share, c.policy.confirm_threshold})
    if (p < 0 || p > 1) return Status::InvalidArgument("agent config: probabilities and rates must be in [0, 1]");
  return c;
}

}  // namespace gda::dialog
