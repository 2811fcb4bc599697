// Synthetic utterance / form pairs for the parser benchmarks, generated from
// templates over the seed vocabulary plus synonyms the seed lexicon lacks
// (so training must induce entries for them). Deterministic for a seed.
#ifndef GDA_BENCH_PARSER_SYNTHETIC_PAIRS_H_
#define GDA_BENCH_PARSER_SYNTHETIC_PAIRS_H_

#include <cstdint>
#include <string>
#include <vector>

#include "agent/parser/perceptron_trainer.h"

namespace gda::bench {

std::vector<parser::TrainingPair> SyntheticPairs(size_t count, uint64_t seed);
// Commands of exactly `tokens` tokens (padded with fillers such as "please").
std::vector<std::string> SyntheticCommands(size_t count, int tokens, uint64_t seed);

}  // namespace gda::bench

#endif  // GDA_BENCH_PARSER_SYNTHETIC_PAIRS_H_
