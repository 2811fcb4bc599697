// Prints grounding latency over the gold logical forms of the 44 seed pairs
// (parser_init_commands.txt): p50, p99 and max per form, each form grounded
// from a fresh overlay pool as a dialog turn would.
// usage: gda_bench_grounding [DATA_DIR] [--repeat N]
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <fstream>
#include <string>
#include <vector>

#include "agent/grounding/grounder.h"
#include "agent/semantics/term_reader.h"
#include "agent/util/strings.h"

using namespace gda;

int main(int argc, char** argv) {
  std::string data = std::string(GDA_SOURCE_DIR) + "/data";
  int repeat = 200;
  for (int i = 1; i < argc; ++i) {
    std::string a = argv[i];
    if (a == "--repeat" && i + 1 < argc) repeat = std::stoi(argv[++i]);
    else data = a;
  }
  auto ontology = semantics::Ontology::Load(data + "/parsing/ont.lex");
  auto office = world::Office::Load(data + "/office");
  if (!ontology.ok() || !office.ok()) {
    std::fprintf(stderr, "cannot load: %s %s\n", ontology.status().message().c_str(), office.status().message().c_str());
    return 1;
  }
  auto kb = grounding::KnowledgeBase::Build(*office, *ontology);
  if (!kb.ok()) return 1;
  grounding::Grounder grounder(&*kb, &*ontology, {}, [](const std::string&, int oidx) { return 0.3 + 0.05 * (oidx % 8); });

  // The forms: every line "M : <form>" of the seed pairs file.
  std::vector<std::string> forms;
  std::ifstream in(data + "/parsing/parser_init_commands.txt");
  for (std::string line; std::getline(in, line);)
    if (StartsWith(line, "M : ")) forms.push_back(line.substr(4));
  semantics::TermPool base(&*ontology);
  std::vector<double> micros;
  size_t groundings = 0;
  for (int r = 0; r < repeat; ++r) {
    for (const std::string& form : forms) {
      semantics::TermPool pool(&base);
      auto term = semantics::ReadTerm(&pool, form);
      if (!term.ok()) {
        std::fprintf(stderr, "bad form %s: %s\n", form.c_str(), term.status().message().c_str());
        return 1;
      }
      auto start = std::chrono::steady_clock::now();
      auto g = grounder.Ground(&pool, *term);
      auto end = std::chrono::steady_clock::now();
      if (!g.ok()) {
        std::fprintf(stderr, "cannot ground %s: %s\n", form.c_str(), g.status().message().c_str());
        return 1;
      }
      groundings += g->size();
      micros.push_back(std::chrono::duration<double, std::micro>(end - start).count());
    }
  }
  std::sort(micros.begin(), micros.end());
  auto pct = [&](double p) { return micros[std::min(micros.size() - 1, static_cast<size_t>(p * micros.size()))]; };
  std::printf("grounding %zu seed forms x %d: p50=%.1fus p90=%.1fus p99=%.1fus max=%.1fus (mean %.1f groundings per form)\n",
              forms.size(), repeat, pct(0.5), pct(0.9), pct(0.99), micros.back(),
              static_cast<double>(groundings) / static_cast<double>(micros.size()));
  return 0;
}
