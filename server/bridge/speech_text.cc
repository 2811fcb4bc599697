#include "server/bridge/speech_text.h"

#include <algorithm>
#include <cctype>

namespace gda::bridge {
namespace {

constexpr const char* kOnes[] = {"zero",    "one",     "two",       "three",    "four",    "five",   "six",
                                 "seven",   "eight",   "nine",      "ten",      "eleven",  "twelve", "thirteen",
                                 "fourteen", "fifteen", "sixteen", "seventeen", "eighteen", "nineteen"};
constexpr const char* kTens[] = {"", "", "twenty", "thirty", "forty", "fifty", "sixty", "seventy", "eighty", "ninety"};
constexpr const char* kOrdinals[] = {"first", "second", "third",  "fourth", "fifth",
                                     "sixth", "seventh", "eighth", "ninth",  "tenth"};

bool AllDigits(const std::string& s) {
  return !s.empty() && std::all_of(s.begin(), s.end(), [](char c) { return std::isdigit(static_cast<unsigned char>(c)); });
}

// The second half of a room number: "10" ten, "06" oh six, "00" hundred.
std::string PairInWords(int n, bool leading_zero) {
  if (n == 0) return "hundred";
  if (leading_zero) return std::string("oh ") + kOnes[n];
  return NumberInWords(n);
}

// The object's place among the table's objects.
std::string ObjectPhrase(const std::string& constant, const std::vector<int>& table) {
  if (constant.rfind("oidx_", 0) != 0 || !AllDigits(constant.substr(5))) return "the object";
  const int oidx = std::stoi(constant.substr(5));
  auto it = std::find(table.begin(), table.end(), oidx);
  if (it == table.end()) return "object " + NumberInWords(oidx);  // not in view: its number tells it apart
  return "the " + OrdinalWord(static_cast<int>(it - table.begin()) + 1) + " object on the table";
}

// Drops markup the page would render (<tags>), the quotes around words and
// parentheses, so TTS does not read them out; collapses spaces.
std::string StripMarkup(const std::string& s) {
  std::string out;
  bool in_tag = false;
  for (size_t i = 0; i < s.size(); ++i) {
    char c = s[i];
    if (c == '<') in_tag = true;
    if (in_tag) {
      if (c == '>') in_tag = false;
      continue;
    }
    const bool word_quote = c == '\'' && (i == 0 || i + 1 == s.size() || !std::isalpha(static_cast<unsigned char>(s[i - 1])) ||
                                          !std::isalpha(static_cast<unsigned char>(s[i + 1])));
    if (c == '(') {  // "here (not manipulate ...)" reads "here, not manipulate ..."
      while (!out.empty() && out.back() == ' ') out.pop_back();
      out += ',';
      c = ' ';
    }
    if (c == '"' || c == ')' || c == '*' || c == '_' || word_quote) c = ' ';
    if (c == ' ' && (out.empty() || out.back() == ' ')) continue;
    if ((c == ',' || c == '?' || c == '.') && !out.empty() && out.back() == ' ') out.pop_back();
    out += c;
  }
  while (!out.empty() && out.back() == ' ') out.pop_back();
  // "(not give it to someone)?" leaves ", not give it to someone ?"-like seams: tidy ",?" and ", ,".
  for (size_t p; (p = out.find(",?")) != std::string::npos;) out.erase(p, 1);
  for (size_t p; (p = out.find(",,")) != std::string::npos;) out.erase(p, 1);
  return out;
}

bool Contains(const std::string& hay, const std::string& needle) { return hay.find(needle) != std::string::npos; }

}  // namespace

std::string NumberInWords(int n) {
  if (n < 0 || n > 99) return std::to_string(n);
  if (n < 20) return kOnes[n];
  return std::string(kTens[n / 10]) + (n % 10 ? std::string("-") + kOnes[n % 10] : "");
}

std::string OrdinalWord(int n) { return n >= 1 && n <= 10 ? kOrdinals[n - 1] : "number " + std::to_string(n); }

std::string RoomInWords(const std::string& room) {
  std::string digits = room, suffix;
  while (!digits.empty() && std::isalpha(static_cast<unsigned char>(digits.back()))) {
    suffix = std::string(1, static_cast<char>(std::toupper(static_cast<unsigned char>(digits.back())))) + suffix;
    digits.pop_back();
  }
  if (!AllDigits(digits) || digits.size() != 4 || suffix.size() > 1) return room;
  std::string words = NumberInWords(std::stoi(digits.substr(0, 2))) + " " +
                      PairInWords(std::stoi(digits.substr(2)), digits[2] == '0');
  return suffix.empty() ? words : words + " " + suffix;
}

std::string SpokenReferent(const std::string& constant, const Directory& directory, const std::vector<int>& table) {
  if (const Person* p = directory.FindPerson(constant)) return p->spoken;
  if (directory.HasRoom(constant)) {
    const std::string room = "room " + RoomInWords(constant);
    const Person* owner = directory.OwnerOf(constant);
    return owner ? owner->spoken + "'s office, " + room : room;
  }
  return ObjectPhrase(constant, table);
}

std::string SpeakableText(const AgentTurn& turn, const Directory& directory, const std::vector<int>& table) {
  // Spans replaced from the back so earlier offsets stay valid.
  std::vector<RoleSpan> spans = turn.spans;
  std::sort(spans.begin(), spans.end(), [](const RoleSpan& a, const RoleSpan& b) { return a.begin > b.begin; });
  std::string text = turn.text;
  for (const RoleSpan& s : spans) {
    if (s.referent.empty()) continue;
    // "this object" becomes "the second object on the table", not "... table object".
    const std::string phrase = SpokenReferent(s.referent, directory, table);
    size_t end = s.end;
    if (s.referent.rfind("oidx_", 0) == 0 && text.compare(end, 7, " object") == 0) end += 7;
    text.replace(s.begin, end - s.begin, phrase);
  }
  text = StripMarkup(text);
  if (turn.expects == "choice" && !turn.options.empty()) {
    text += " The choices are:";
    for (size_t i = 0; i < turn.options.size(); ++i)
      text += " " + OrdinalWord(static_cast<int>(i) + 1) + ", " + SpokenReferent(turn.options[i], directory, table) +
              (i + 1 == turn.options.size() ? "." : ";");
    text += " Say which one, or say none of them.";
  } else if (turn.expects == "object") {
    const size_t n = table.empty() ? turn.objects.size() : table.size();
    if (n > 0) text += " There are " + NumberInWords(static_cast<int>(n)) + " objects on the table.";
    text += " Point at one and say this one, or say which one, like the second one";
    text += Contains(text, "none of them") ? "." : ", or say none of them.";
  }
  return text;
}

}  // namespace gda::bridge
