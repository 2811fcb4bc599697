#include "server/bridge/spoken_input.h"

#include <algorithm>
#include <cctype>

#include "server/bridge/speech_text.h"

namespace gda::bridge {
namespace {

using Json = nlohmann::json;

// Lower-case words without punctuation; digits stay ("3510").
std::vector<std::string> Words(const std::string& text) {
  std::vector<std::string> words;
  std::string w;
  for (char c : text + " ") {
    unsigned char u = static_cast<unsigned char>(c);
    if (std::isalnum(u) || c == '\'') w += static_cast<char>(std::tolower(u));
    else if (!w.empty()) words.push_back(w), w.clear();
  }
  return words;
}

std::string Joined(const std::vector<std::string>& words) {
  std::string s;
  for (const std::string& w : words) s += (s.empty() ? "" : " ") + w;
  return " " + s + " ";
}

bool Has(const std::string& padded, const std::string& phrase) { return padded.find(" " + phrase + " ") != std::string::npos; }

bool SaysNone(const std::string& p) {
  return Has(p, "none") || Has(p, "neither") || Has(p, "none of them") || Has(p, "none of these") ||
         Has(p, "nothing");
}

std::optional<bool> YesOrNo(const std::string& p) {
  for (const char* no : {"no", "nope", "not", "wrong", "incorrect", "nah", "negative"})
    if (Has(p, no)) return false;
  for (const char* yes : {"yes", "yeah", "yep", "yup", "correct", "right", "sure", "affirmative", "ok", "okay"})
    if (Has(p, yes)) return true;
  return std::nullopt;
}

bool SaysThisOne(const std::string& p) {
  return Has(p, "this") || Has(p, "that") || Has(p, "this one") || Has(p, "that one") || Has(p, "here");
}

// The option a name or room number picks: "bob", "3510", "thirty five ten".
std::optional<std::string> NamedOption(const std::string& p, const AgentTurn& turn, const Directory& directory) {
  for (const std::string& option : turn.options) {
    if (const Person* person = directory.FindPerson(option)) {
      std::vector<std::string> names = person->words;
      names.push_back(Joined(Words(person->spoken)).substr(1));
      for (std::string n : names) {
        while (!n.empty() && n.back() == ' ') n.pop_back();
        if (!n.empty() && Has(p, n)) return option;
      }
      continue;
    }
    std::string lower = option;
    for (char& c : lower) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    std::string spoken = Joined(Words(RoomInWords(option)));
    spoken = spoken.substr(1, spoken.size() - 2);
    if (Has(p, lower) || Has(p, spoken)) return option;
    if (const Person* owner = directory.OwnerOf(option))
      for (const std::string& n : owner->words)
        if (Has(p, n + "'s") || Has(p, n + "s")) return option;
  }
  return std::nullopt;
}

}  // namespace

Heard ParseTranscript(const std::string& message) {
  Heard heard{message, 1.0};
  if (message.empty() || message.front() != '{') return heard;
  Json j = Json::parse(message, nullptr, /*allow_exceptions=*/false);
  if (j.is_object() && j.contains("text") && j["text"].is_string()) {
    heard.text = j["text"].get<std::string>();
    if (j.contains("confidence") && j["confidence"].is_number()) heard.confidence = j["confidence"].get<double>();
  }
  return heard;
}

int OrdinalIn(const std::string& p, int count) {
  constexpr const char* kWords[][3] = {{"first", "one", "1"},   {"second", "two", "2"},   {"third", "three", "3"},
                                       {"fourth", "four", "4"}, {"fifth", "five", "5"},   {"sixth", "six", "6"},
                                       {"seventh", "seven", "7"}, {"eighth", "eight", "8"}, {"ninth", "nine", "9"},
                                       {"tenth", "ten", "10"}};
  if (Has(p, "last") || Has(p, "last one")) return count;
  for (int i = 0; i < 10; ++i) {
    if (Has(p, kWords[i][0])) return i + 1;
    if (Has(p, std::string("number ") + kWords[i][1]) || Has(p, std::string("number ") + kWords[i][2]) ||
        Has(p, std::string("object ") + kWords[i][1]) || Has(p, std::string("option ") + kWords[i][1]))
      return i + 1;
  }
  return 0;
}

Understood Interpret(const Heard& heard, const ListenContext& c) {
  const std::vector<std::string> words = Words(heard.text);
  if (words.empty() || heard.confidence < c.min_confidence) return {std::nullopt, "Sorry, I did not catch that."};
  const std::string p = Joined(words);
  const AgentTurn& turn = c.turn;
  if (turn.expects == "yes_no") {
    std::optional<bool> yes = YesOrNo(p);
    if (!yes) return {std::nullopt, "Please answer yes or no."};
    return {Json{{"kind", *yes ? "yes" : "no"}}, ""};
  }
  if (turn.expects == "object") {
    if (SaysNone(p)) return {Json{{"kind", "none"}}, ""};
    const std::vector<int>& list = c.table.empty() ? turn.objects : c.table;
    std::optional<int> oidx;
    if (int k = OrdinalIn(p, static_cast<int>(list.size())); k > 0) {
      if (k > static_cast<int>(list.size()))
        return {std::nullopt, "There are only " + NumberInWords(static_cast<int>(list.size())) + " objects."};
      oidx = list[k - 1];
    } else if (SaysThisOne(p)) {
      if (!c.pointed) return {std::nullopt, "Please point at the object while you say this one."};
      oidx = *c.pointed;
    }
    if (!oidx) return {std::nullopt, "Please show me one of the objects, or say none of them."};
    if (!turn.objects.empty() && std::find(turn.objects.begin(), turn.objects.end(), *oidx) == turn.objects.end())
      return {std::nullopt, "That object is not one of those I asked about."};
    return {Json{{"kind", "object"}, {"oidx", *oidx}}, ""};
  }
  if (turn.expects == "choice") {
    if (SaysNone(p)) return {Json{{"kind", "none"}}, ""};
    if (auto named = NamedOption(p, turn, c.directory)) return {Json{{"kind", "choice"}, {"choice", *named}}, ""};
    const int k = OrdinalIn(p, static_cast<int>(turn.options.size()));
    if (k > 0 && k <= static_cast<int>(turn.options.size()))
      return {Json{{"kind", "choice"}, {"choice", turn.options[k - 1]}}, ""};
    return {std::nullopt, "Please say which one, like the first one, or say none of them."};
  }
  if (turn.expects == "text") {
    if (heard.text.size() > c.max_chars) return {std::nullopt, "That was too long for me. Please say it in fewer words."};
    std::string text = heard.text;
    while (!text.empty() && std::isspace(static_cast<unsigned char>(text.back()))) text.pop_back();
    return {Json{{"kind", "text"}, {"text", text.substr(text.find_first_not_of(" \t\n"))}}, ""};
  }
  return {std::nullopt, "I am not waiting for an answer right now."};
}

}  // namespace gda::bridge
