#include "agent/learning/python_literal.h"

#include <cctype>
#include <string>

namespace gda::learning {
namespace {

class LiteralReader {
 public:
  explicit LiteralReader(std::string_view text) : s_(text) {}

  Result<nlohmann::json> Value(int depth) {
    SkipSpace();
    if (depth > 64) return Fail("literal nested too deeply");
    if (pos_ >= s_.size()) return Fail("expected a value, found the end of the line");
    char c = s_[pos_];
    if (c == '\'' || c == '"') return String();
    if ((c == 'u' || c == 'U' || c == 'b' || c == 'B') && pos_ + 1 < s_.size() && (s_[pos_ + 1] == '\'' || s_[pos_ + 1] == '"')) {
      ++pos_;
      return String();
    }
    if (c == '[') return Sequence(']', depth);
    if (c == '(') return Sequence(')', depth);
    if (c == '{') return Dict(depth);
    if (c == '-' || c == '+' || std::isdigit(static_cast<unsigned char>(c))) return Number();
    if (Word("None")) return nlohmann::json(nullptr);
    if (Word("True")) return nlohmann::json(true);
    if (Word("False")) return nlohmann::json(false);
    return Fail(std::string("unexpected '") + c + "'");
  }
  void SkipSpace() {
    while (pos_ < s_.size() && (s_[pos_] == ' ' || s_[pos_] == '\t')) ++pos_;
  }
  size_t pos() const { return pos_; }

 private:
  Status Fail(const std::string& what) const {
    return Status::InvalidArgument(what + " at byte " + std::to_string(pos_) + " of the literal");
  }
  bool Word(std::string_view w) {
    if (s_.substr(pos_, w.size()) != w) return false;
    size_t end = pos_ + w.size();
    if (end < s_.size() && (std::isalnum(static_cast<unsigned char>(s_[end])) || s_[end] == '_')) return false;
    pos_ = end;
    return true;
  }
  static int Hex(char c) {
    if (c >= '0' && c <= '9') return c - '0';
    if (c >= 'a' && c <= 'f') return c - 'a' + 10;
    if (c >= 'A' && c <= 'F') return c - 'A' + 10;
    return -1;
  }
  static void AppendUtf8(std::string& out, uint32_t cp) {
    if (cp < 0x80) {
      out += static_cast<char>(cp);
    } else if (cp < 0x800) {
      out += static_cast<char>(0xC0 | (cp >> 6));
      out += static_cast<char>(0x80 | (cp & 0x3F));
    } else if (cp < 0x10000) {
      out += static_cast<char>(0xE0 | (cp >> 12));
      out += static_cast<char>(0x80 | ((cp >> 6) & 0x3F));
      out += static_cast<char>(0x80 | (cp & 0x3F));
    } else {
      out += static_cast<char>(0xF0 | (cp >> 18));
      out += static_cast<char>(0x80 | ((cp >> 12) & 0x3F));
      out += static_cast<char>(0x80 | ((cp >> 6) & 0x3F));
      out += static_cast<char>(0x80 | (cp & 0x3F));
    }
  }
  // Reads `digits` hex digits after an escape letter.
  bool HexDigits(int digits, uint32_t* value) {
    if (pos_ + digits > s_.size()) return false;
    uint32_t v = 0;
    for (int i = 0; i < digits; ++i) {
      int h = Hex(s_[pos_ + i]);
      if (h < 0) return false;
      v = v * 16 + static_cast<uint32_t>(h);
    }
    pos_ += digits;
    *value = v;
    return true;
  }
  Result<nlohmann::json> String() {
    const char quote = s_[pos_++];
    std::string out;
    while (true) {
      if (pos_ >= s_.size()) return Fail("unterminated string");
      char c = s_[pos_++];
      if (c == quote) break;
      if (c != '\\') {
        out += c;
        continue;
      }
      if (pos_ >= s_.size()) return Fail("unterminated string");
      char e = s_[pos_++];
      uint32_t v = 0;
      switch (e) {
        case '\\': out += '\\'; break;
        case '\'': out += '\''; break;
        case '"': out += '"'; break;
        case 'n': out += '\n'; break;
        case 't': out += '\t'; break;
        case 'r': out += '\r'; break;
        case 'a': out += '\a'; break;
        case 'b': out += '\b'; break;
        case 'f': out += '\f'; break;
        case 'v': out += '\v'; break;
        case '0': out += '\0'; break;
        case 'x':
          if (!HexDigits(2, &v)) return Fail("bad \\x escape");
          out += static_cast<char>(v);
          break;
        case 'u':
          if (!HexDigits(4, &v)) return Fail("bad \\u escape");
          AppendUtf8(out, v);
          break;
        case 'U':
          if (!HexDigits(8, &v) || v > 0x10FFFF) return Fail("bad \\U escape");
          AppendUtf8(out, v);
          break;
        default:
          return Fail(std::string("unknown escape \\") + e);
      }
    }
    return nlohmann::json(std::move(out));
  }
  Result<nlohmann::json> Number() {
    size_t start = pos_;
    if (s_[pos_] == '-' || s_[pos_] == '+') ++pos_;
    bool real = false;
    while (pos_ < s_.size()) {
      char c = s_[pos_];
      if (std::isdigit(static_cast<unsigned char>(c))) {
        ++pos_;
      } else if (c == '.' || c == 'e' || c == 'E' || ((c == '-' || c == '+') && real && (s_[pos_ - 1] == 'e' || s_[pos_ - 1] == 'E'))) {
        real = true;
        ++pos_;
      } else {
        break;
      }
    }
    if (pos_ < s_.size() && (s_[pos_] == 'L' || s_[pos_] == 'l')) ++pos_;  // Python 2 long
    std::string text(s_.substr(start, pos_ - start));
    if (!text.empty() && (text.back() == 'L' || text.back() == 'l')) text.pop_back();
    try {
      size_t used = 0;
      if (!real) {
        long long v = std::stoll(text, &used);
        if (used == text.size()) return nlohmann::json(v);
      } else {
        double v = std::stod(text, &used);
        if (used == text.size()) return nlohmann::json(v);
      }
    } catch (const std::exception&) {
    }
    pos_ = start;
    return Fail("bad number '" + text + "'");
  }
  Result<nlohmann::json> Sequence(char close, int depth) {
    ++pos_;
    nlohmann::json out = nlohmann::json::array();
    while (true) {
      SkipSpace();
      if (pos_ < s_.size() && s_[pos_] == close) {
        ++pos_;
        return out;
      }
      auto v = Value(depth + 1);
      if (!v.ok()) return v.status();
      out.push_back(std::move(*v));
      SkipSpace();
      if (pos_ < s_.size() && s_[pos_] == ',') {
        ++pos_;
      } else if (pos_ < s_.size() && s_[pos_] == close) {
        ++pos_;
        return out;
      } else {
        return Fail(std::string("expected ',' or '") + close + "'");
      }
    }
  }
  Result<nlohmann::json> Dict(int depth) {
    ++pos_;
    nlohmann::json out = nlohmann::json::object();
    while (true) {
      SkipSpace();
      if (pos_ < s_.size() && s_[pos_] == '}') {
        ++pos_;
        return out;
      }
      auto k = Value(depth + 1);
      if (!k.ok()) return k.status();
      SkipSpace();
      if (pos_ >= s_.size() || s_[pos_] != ':') return Fail("expected ':' in a dict");
      ++pos_;
      auto v = Value(depth + 1);
      if (!v.ok()) return v.status();
      std::string key = k->is_string() ? k->get<std::string>()
                                       : k->dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
      out[key] = std::move(*v);
      SkipSpace();
      if (pos_ < s_.size() && s_[pos_] == ',') {
        ++pos_;
      } else if (pos_ < s_.size() && s_[pos_] == '}') {
        ++pos_;
        return out;
      } else {
        return Fail("expected ',' or '}' in a dict");
      }
    }
  }

  std::string_view s_;
  size_t pos_ = 0;
};

}  // namespace

Result<nlohmann::json> ParsePythonLiteral(std::string_view text, size_t* consumed) {
  LiteralReader r(text);
  auto v = r.Value(0);
  if (!v.ok()) return v.status();
  if (consumed) *consumed = r.pos();
  return v;
}

Result<nlohmann::json> ParseWholePythonLiteral(std::string_view text) {
  LiteralReader r(text);
  auto v = r.Value(0);
  if (!v.ok()) return v.status();
  r.SkipSpace();
  if (r.pos() != text.size()) return Status::InvalidArgument("unexpected text after the literal at byte " + std::to_string(r.pos()));
  return v;
}

}  // namespace gda::learning
