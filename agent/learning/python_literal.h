// Reads the Python 2 literals the original agent printed into its logs (repr of
// str, unicode, int, float, None, True/False, list, tuple, dict) into JSON
// values: None is null, tuples are arrays, dict keys become strings. Byte
// escapes (\xNN) are kept as bytes. Pure functions; thread-safe.
#ifndef GDA_AGENT_LEARNING_PYTHON_LITERAL_H_
#define GDA_AGENT_LEARNING_PYTHON_LITERAL_H_

#include <nlohmann/json.hpp>
#include <string_view>

#include "agent/util/status.h"

namespace gda::learning {

// Parses one literal at the start of `text` (leading spaces skipped) and sets
// *consumed to the bytes read. InvalidArgument says what is wrong and at which
// byte offset; nesting deeper than 64 is refused.
Result<nlohmann::json> ParsePythonLiteral(std::string_view text, size_t* consumed);

// The whole of `text` (surrounding spaces allowed) as one literal.
Result<nlohmann::json> ParseWholePythonLiteral(std::string_view text);

}  // namespace gda::learning

#endif  // GDA_AGENT_LEARNING_PYTHON_LITERAL_H_
