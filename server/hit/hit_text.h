// HitText is the HIT's words and limits as hits/hit_text.json gives them:
// the instructions and survey the page renders (served whole at /api/hit) and
// the input limits that both the page's fields and the server's checks use.
// Immutable after loading; safe to share between threads.
#ifndef GDA_SERVER_HIT_HIT_TEXT_H_
#define GDA_SERVER_HIT_HIT_TEXT_H_

#include <string>

#include <nlohmann/json.hpp>

#include "agent/util/status.h"

namespace gda::hit {

struct HitText {
  // Characters (Unicode code points) in one typed message: a say's text, the
  // init phase's command and rephrasing. 0: no limit of its own (the socket's
  // message size still applies); only HitServices built by hand in tests.
  int max_input_chars = 0;
  int max_comment_chars = 0;  // the survey's comment, as above
  nlohmann::json page;        // the whole file, what GET /api/hit returns
};

// The default file: hit_text.json in the default hits dir (GDA_HITS_DIR or this tree's hits/).
std::string DefaultHitTextPath();

// Parses and checks a HIT text (`name` prefixes every error: "name: what").
// The survey's keys must be store::kSurveyItems in order (the surveys table's
// columns) and its scale 1..7 (stored 0..6); a newer version is refused.
Result<HitText> ParseHitText(const std::string& text, const std::string& name);
// Reads `path` and parses it; "path: what" on error.
Result<HitText> LoadHitText(const std::string& path);

// Code points in UTF-8 `s` (what a limit counts; a browser's maxlength counts
// UTF-16 units, never fewer).
size_t CountChars(const std::string& s);

}  // namespace gda::hit

#endif  // GDA_SERVER_HIT_HIT_TEXT_H_
