#include "agent/learning/descriptions.h"

#include <set>

#include "agent/dialog/understanding.h"
#include "agent/grounding/knowledge_base.h"
#include "agent/parser/cky_parser.h"

namespace gda::learning {

int DescribedObject(const GroundedPair& pair) {
  std::string atom;
  if (pair.role == dialog::Role::kPatient) {
    atom = pair.denotation;
  } else if (pair.role == dialog::Role::kAction) {
    auto [head, args] = dialog::SplitDenotation(pair.denotation);
    if ((head == "bring" || head == "move") && !args.empty()) atom = args.front();
  }
  if (atom.rfind("oidx_", 0) != 0) return -1;
  try {
    return std::stoi(atom.substr(5));
  } catch (const std::exception&) {
    return -1;
  }
}

Descriptions CollectDescriptions(const parser::Lexicon& lexicon, const parser::Weights& weights,
                                 const parser::SimilarityIndex* similarity, const world::Office& office,
                                 const std::vector<int>& items, const perception::ConceptStore& concepts,
                                 const std::vector<GroundedPair>& pairs, DescriptionStats* stats) {
  DescriptionStats local;
  DescriptionStats& s = stats ? *stats : local;
  std::map<std::string, std::map<int, std::set<std::string>>> workers;
  std::map<int, std::set<std::string>> describers;
  // The parser interns categories; the lexicon is logically const here.
  parser::CkyParser parser(&const_cast<parser::Lexicon&>(lexicon), &weights, similarity);
  auto kb = grounding::KnowledgeBase::Build(office, lexicon.ontology());
  if (!kb.ok()) return {};
  grounding::Grounder grounder(&*kb, &lexicon.ontology(), grounding::GroundingOptions{items},
                               [&concepts](const std::string& p, int o) { return concepts.Confidence(p, o); });
  for (const GroundedPair& pair : pairs) {
    const int oidx = DescribedObject(pair);
    if (oidx < 0) continue;
    ++s.utterances;
    dialog::UnderstandingOptions options;
    options.command = pair.role == dialog::Role::kAction;
    if (!options.command) options.asked_role = dialog::Role::kPatient;
    dialog::Understanding u = dialog::Understand(parser, grounder, *kb, pair.utterance, options);
    bool any = false;
    for (const std::string& p : u.perceptual_predicates) {
      if (!concepts.Has(p)) continue;
      workers[concepts.Canonical(p)][oidx].insert(pair.worker);
      any = true;
    }
    if (any) describers[oidx].insert(pair.worker);
    s.described += any;
  }
  Descriptions out;
  for (const auto& [p, objects] : workers)
    for (const auto& [oidx, who] : objects) out.words[p][oidx] = static_cast<int>(who.size());
  for (const auto& [oidx, who] : describers) out.describers[oidx] = static_cast<int>(who.size());
  s.pairs = 0;
  for (const auto& [p, objects] : out.words) s.pairs += static_cast<int>(objects.size());
  return out;
}

Status AddDescriptions(const Descriptions& added, perception::ConceptStore* concepts) {
  std::map<std::string, std::map<int, int>> all;
  for (const std::string& p : concepts->Predicates())
    if (const perception::ConceptModel* m = concepts->Find(p); m && !m->descriptions().empty())
      all[p] = m->descriptions();
  for (const auto& [p, objects] : added.words)
    for (const auto& [oidx, n] : objects) all[p][oidx] += n;
  std::map<int, int> describers = concepts->describers();
  for (const auto& [oidx, n] : added.describers) describers[oidx] += n;
  return concepts->SetDescriptions(all, describers);
}

}  // namespace gda::learning
