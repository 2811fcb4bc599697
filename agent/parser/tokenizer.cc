#include "agent/parser/tokenizer.h"

namespace gda::parser {

namespace {

bool IsWordByte(unsigned char c) {
  return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c >= 0x80;
}

bool IsApostrophe(std::string_view s, size_t i, size_t* width) {
  if (s[i] == '\'' || s[i] == '`') {
    *width = 1;
    return true;
  }
  // U+2019 RIGHT SINGLE QUOTATION MARK, as typed by phones and word processors.
  if (i + 2 < s.size() + 0 && static_cast<unsigned char>(s[i]) == 0xE2 &&
      static_cast<unsigned char>(s[i + 1]) == 0x80 && static_cast<unsigned char>(s[i + 2]) == 0x99) {
    *width = 3;
    return true;
  }
  return false;
}

}  // namespace

std::vector<std::string> Tokenize(std::string_view s) {
  std::vector<std::string> tokens;
  std::string cur;
  auto flush = [&] {
    if (!cur.empty()) tokens.push_back(std::move(cur));
    cur.clear();
  };
  for (size_t i = 0; i < s.size();) {
    unsigned char c = static_cast<unsigned char>(s[i]);
    size_t width = 0;
    if (IsApostrophe(s, i, &width)) {
      size_t j = i + width;
      bool s_follows = j < s.size() && (s[j] == 's' || s[j] == 'S') &&
                       (j + 1 == s.size() || !IsWordByte(static_cast<unsigned char>(s[j + 1])));
      if (s_follows) {
        flush();
        tokens.push_back("'s");
        i = j + 1;
        continue;
      }
      i = j;  // other apostrophes join the word: "dont", "robots"
      continue;
    }
    if (c >= 0x80 && c < 0xC0 && cur.empty()) {
      ++i;  // a stray continuation byte cannot start a word
      continue;
    }
    if (IsWordByte(c)) {
      cur += (c >= 'A' && c <= 'Z') ? static_cast<char>(c - 'A' + 'a') : static_cast<char>(c);
      ++i;
      continue;
    }
    flush();
    ++i;
  }
  flush();
  return tokens;
}

}  // namespace gda::parser
