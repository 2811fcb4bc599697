// libFuzzer target: lexicon lines and logical forms from arbitrary bytes must
// give an entry or a clear error, never a crash, hang or unbounded recursion.
#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>

#include "agent/parser/lexicon.h"
#include "agent/semantics/term_reader.h"
#include "agent/semantics/term_writer.h"

namespace {
// ParseLine interns what each input names into the base, so the base grows
// with every input read; a fresh one every 10,000 inputs keeps a long run's
// memory bounded (an hour's run otherwise passes -rss_limit_mb on the growth).
gda::parser::Lexicon* Base() {
  static std::unique_ptr<gda::parser::Lexicon> lex;
  static int reads = 0;
  if (!lex || ++reads % 10000 == 0) {
    auto ont = gda::semantics::Ontology::Load(GDA_SOURCE_DIR "/data/parsing/ont.lex");
    lex = std::make_unique<gda::parser::Lexicon>(std::move(*ont));
  }
  return lex.get();
}
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  std::string text(reinterpret_cast<const char*>(data), size);
  gda::parser::Lexicon* lex = Base();
  // A term read into an overlay must write back to text that reads to the same term.
  gda::semantics::TermPool overlay(&lex->pool());
  auto t = gda::semantics::ReadTerm(&overlay, text);
  if (t.ok()) {
    std::string written = gda::semantics::WriteTerm(overlay, *t);
    auto again = gda::semantics::ReadTerm(&overlay, written);
    if (!again.ok() || *again != *t) __builtin_trap();
    (void)overlay.Canonical(*t);
  }
  // Whether the bytes read is up to the input; an error must say what is wrong.
  auto ont = gda::semantics::Ontology::Parse(text, "fuzz");
  if (!ont.ok() && ont.status().message().empty()) __builtin_trap();
  auto e = lex->ParseLine(text);  // may intern categories and terms in the base
  if (!e.ok() && e.status().message().empty()) __builtin_trap();
  return 0;
}
