// libFuzzer target: the CKY parser on arbitrary text returns parses, an empty
// list or an error promptly, never a crash or a hang.
#include <cstddef>
#include <cstdint>
#include <string>

#include "agent/parser/cky_parser.h"
#include "agent/parser/parser_model.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  static auto* model = new gda::parser::ParserModel(gda::parser::ParserModel::LoadSeed(GDA_SOURCE_DIR "/data").value());
  static auto* parser = new gda::parser::CkyParser(model->lexicon.get(), &model->weights);
  std::string text(reinterpret_cast<const char*>(data), size);
  gda::parser::ParseOptions opt;
  opt.max_millis = 200;
  auto r = parser->Parse(text, opt);
  if (r.ok()) {
    for (const auto& p : (*r)->parses()) (void)(*r)->FormString(p);
  }
  return 0;
}
