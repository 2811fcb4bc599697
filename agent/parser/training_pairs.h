// Reading and writing utterance / logical-form pair files in the format of
// parser_init_commands.txt: an utterance line, then a "Category : form" line,
// pairs separated by blank lines.
#ifndef GDA_AGENT_PARSER_TRAINING_PAIRS_H_
#define GDA_AGENT_PARSER_TRAINING_PAIRS_H_

#include <string>
#include <string_view>
#include <vector>

#include "agent/parser/perceptron_trainer.h"
#include "agent/util/status.h"

namespace gda::parser {

// Errors read "path:line: what is wrong". Forms are not type-checked here.
Result<std::vector<TrainingPair>> ParseTrainingPairs(std::string_view text, const std::string& source);
Result<std::vector<TrainingPair>> LoadTrainingPairs(const std::string& path);
std::string FormatTrainingPairs(const std::vector<TrainingPair>& pairs);

}  // namespace gda::parser

#endif  // GDA_AGENT_PARSER_TRAINING_PAIRS_H_
