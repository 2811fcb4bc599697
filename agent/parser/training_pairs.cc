#include "agent/parser/training_pairs.h"

#include <fstream>
#include <sstream>

#include "agent/util/strings.h"

namespace gda::parser {

Result<std::vector<TrainingPair>> ParseTrainingPairs(std::string_view text, const std::string& source) {
  std::vector<TrainingPair> out;
  std::vector<std::string> lines = Split(text, '\n');
  bool have_utterance = false;
  TrainingPair cur;
  for (size_t i = 0; i < lines.size(); ++i) {
    std::string_view line = Trim(lines[i]);
    if (line.empty() || line[0] == '#') {
      if (have_utterance) return Status::AtLine(source, static_cast<int>(i + 1), "expected 'Category : form'");
      continue;
    }
    if (!have_utterance) {
      cur = TrainingPair();
      cur.utterance = std::string(line);
      have_utterance = true;
      continue;
    }
    size_t sep = line.find(" : ");
    if (sep == std::string_view::npos) {
      return Status::AtLine(source, static_cast<int>(i + 1), "expected 'Category : form', got '" + std::string(line) + "'");
    }
    cur.category = std::string(Trim(line.substr(0, sep)));
    cur.form = std::string(Trim(line.substr(sep + 3)));
    cur.line = static_cast<int>(i + 1);
    out.push_back(cur);
    have_utterance = false;
  }
  if (have_utterance) return Status::AtLine(source, static_cast<int>(lines.size()), "utterance without a form");
  return out;
}

Result<std::vector<TrainingPair>> LoadTrainingPairs(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return Status::IoError("cannot open pairs file " + path);
  std::stringstream ss;
  ss << in.rdbuf();
  return ParseTrainingPairs(ss.str(), path);
}

std::string FormatTrainingPairs(const std::vector<TrainingPair>& pairs) {
  std::string out;
  for (const TrainingPair& p : pairs) out += p.utterance + "\n" + p.category + " : " + p.form + "\n\n";
  return out;
}

}  // namespace gda::parser
