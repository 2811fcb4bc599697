// libFuzzer target: the worker's side of the protocol. Each line of the input
// is one WebSocket message body as a worker (or an attacker) could send it;
// it is read as the server reads it (nlohmann, every exception caught, numbers
// out of range included), turned into a DialogInput where it is one, and
// answered by a real dialog of the Initial agent; every few messages the
// dialog is saved and restored as after a reconnect. Nothing may crash, hang
// or throw past the dialog: bad input is an error value.
#include <cstddef>
#include <cstdint>
#include <memory>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

#include "agent/dialog/dialog_agent.h"

namespace {

const gda::dialog::DialogAgent& Agent() {
  static const gda::dialog::DialogAgent* agent = [] {
    auto world = gda::world::World::Load({GDA_SOURCE_DIR "/data", GDA_SOURCE_DIR "/hits"});
    if (!world.ok()) std::abort();
    auto shared = std::make_shared<const gda::world::World>(std::move(*world));
    auto model = gda::dialog::AgentModel::BuildSeed(shared, gda::dialog::SeedOptions::WithVectors(false));
    if (!model.ok()) std::abort();
    return new gda::dialog::DialogAgent(std::move(*model), "seed");
  }();
  return *agent;
}

}  // namespace

// The Initial agent trains its parser on the seed pairs once (seconds under
// ASan): done here, before fuzzing starts, so that it does not count against
// the first input's -timeout.
extern "C" int LLVMFuzzerInitialize(int*, char***) {
  Agent();
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  if (size > 4096) return 0;  // the server refuses bigger messages long before this
  const gda::dialog::DialogAgent& agent = Agent();
  gda::dialog::DialogContext context;
  context.nearby = {10, 3, 27, 7, 18, 2, 20, 17};
  context.seed = 7;
  auto dialog = agent.StartDialog(context);
  if (!dialog.ok()) std::abort();
  std::unique_ptr<gda::dialog::Dialog> d = std::move(*dialog);
  (void)d->Open();
  std::istringstream in(std::string(reinterpret_cast<const char*>(data), size));
  int n = 0;
  for (std::string line; std::getline(in, line) && n < 12; ++n) {
    nlohmann::json msg;
    try {
      msg = nlohmann::json::parse(line);
    } catch (const nlohmann::json::exception&) {
      continue;  // the server answers malformed_json
    }
    const nlohmann::json input = msg.is_object() && msg.contains("input") ? msg["input"] : msg;
    auto parsed = gda::dialog::InputFromJson(input);
    if (!parsed.ok()) continue;  // bad_input
    if (d->done()) break;
    // A refused input is the worker's error (bad_input, with words for the page);
    // the dialog goes on as the server's does.
    auto reply = d->Respond(*parsed);
    if (!reply.ok() && reply.status().message().empty()) __builtin_trap();
    if (n % 4 == 3) {
      auto restored = agent.RestoreDialog(d->SaveState());
      if (!restored.ok()) std::abort();  // a state the agent saved must load
      d = std::move(*restored);
    }
  }
  return 0;
}
