// Small string helpers shared by the loaders and the parser: splitting,
// trimming and strict number parsing (no locale, no partial parses).
#ifndef GDA_AGENT_UTIL_STRINGS_H_
#define GDA_AGENT_UTIL_STRINGS_H_

#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace gda {

std::string_view Trim(std::string_view s);
std::vector<std::string> Split(std::string_view s, char sep);
bool StartsWith(std::string_view s, std::string_view prefix);
bool EndsWith(std::string_view s, std::string_view suffix);
std::string ToLower(std::string_view s);
std::string Join(const std::vector<std::string>& parts, std::string_view sep);
// The whole of `s` as a number, or nullopt ("3x", "", " 3" are rejected).
std::optional<int> ParseInt(std::string_view s);
std::optional<double> ParseDouble(std::string_view s);

}  // namespace gda

#endif  // GDA_AGENT_UTIL_STRINGS_H_
