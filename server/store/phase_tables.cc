#include "server/store/phase_tables.h"

#include <cctype>

namespace gda::store {

nlohmann::json PhaseRow::ToJson() const {
  nlohmann::json conds = nlohmann::json::array();
  for (const AgentCondition& c : conditions) conds.push_back({{"name", c.name}, {"snapshot", c.snapshot}});
  return {{"name", name},           {"status", status},         {"shape", shape},
          {"split", split},         {"nearby", nearby},         {"conditions", conds},
          {"turn_away_repeat", turn_away_repeat}, {"max_turns", max_turns}, {"created_at", created_at},
          {"opened_at", opened_at}, {"closed_at", closed_at}};
}

namespace {

bool IsName(const std::string& s) {
  if (s.empty() || s.size() > 64) return false;
  for (char c : s)
    if (!std::isalnum(static_cast<unsigned char>(c)) && c != '_' && c != '-' && c != '.') return false;
  return true;
}

PhaseRow ReadPhase(const Statement& st) {
  PhaseRow p;
  p.name = st.ColumnText(0);
  p.status = st.ColumnText(1);
  p.shape = st.ColumnText(2);
  p.split = st.ColumnText(3);
  auto nearby = nlohmann::json::parse(st.ColumnText(4), nullptr, false);
  if (nearby.is_array())
    for (const auto& n : nearby)
      if (n.is_number_integer()) p.nearby.push_back(n.get<int>());
  auto conds = nlohmann::json::parse(st.ColumnText(5), nullptr, false);
  if (conds.is_array())
    for (const auto& c : conds)
      if (c.is_object()) p.conditions.push_back({c.value("name", ""), c.value("snapshot", "")});
  p.turn_away_repeat = st.ColumnInt(6) != 0;
  p.max_turns = static_cast<int>(st.ColumnInt(7));
  p.created_at = st.ColumnText(8);
  p.opened_at = st.ColumnText(9);
  p.closed_at = st.ColumnText(10);
  return p;
}

constexpr const char* kPhaseColumns =
    "SELECT name, status, shape, split, nearby, conditions, turn_away_repeat, max_turns, created_at, "
    "COALESCE(opened_at, ''), COALESCE(closed_at, '') FROM phases";

}  // namespace

Result<PhaseRow> PhaseFromJson(const nlohmann::json& j) {
  if (!j.is_object()) return Status::InvalidArgument("a phase is a JSON object");
  PhaseRow p;
  try {
    p.name = j.at("name").get<std::string>();
    p.shape = j.value("shape", p.shape);
    p.split = j.value("split", p.split);
    p.nearby = j.value("nearby", std::vector<int>());
    for (const auto& c : j.value("conditions", nlohmann::json::array()))
      p.conditions.push_back({c.at("name").get<std::string>(), c.at("snapshot").get<std::string>()});
    p.turn_away_repeat = j.value("turn_away_repeat", true);
    p.max_turns = j.value("max_turns", 30);
  } catch (const nlohmann::json::exception& e) {
    return Status::InvalidArgument(std::string("bad phase: ") + e.what());
  }
  GDA_RETURN_IF_ERROR(ValidatePhase(p));
  return p;
}

Status ValidatePhase(const PhaseRow& p) {
  if (!IsName(p.name)) return Status::InvalidArgument("phase name must be 1-64 letters, digits, '_', '-' or '.'");
  if (p.shape != "paper" && p.shape != "random" && p.shape != "init")
    return Status::InvalidArgument("shape must be paper, random or init, not '" + p.shape + "'");
  if (p.split != "init" && p.split != "train" && p.split != "test")
    return Status::InvalidArgument("split must be init, train or test, not '" + p.split + "'");
  if (p.conditions.empty()) return Status::InvalidArgument("a phase needs at least one agent condition");
  for (const AgentCondition& c : p.conditions)
    if (!IsName(c.name) || !IsName(c.snapshot))
      return Status::InvalidArgument("condition '" + c.name + "' needs a name and a snapshot id (letters, digits, _-.)");
  for (int o : p.nearby)
    if (o < 0 || o > 31) return Status::InvalidArgument("nearby object " + std::to_string(o) + " is not in 0..31");
  if (p.max_turns < 1 || p.max_turns > 200) return Status::InvalidArgument("max_turns must be in 1..200");
  return Status::Ok();
}

Status InsertPhase(Database& db, const PhaseRow& p) {
  GDA_RETURN_IF_ERROR(ValidatePhase(p));
  auto existing = FindPhase(db, p.name);
  if (!existing.ok()) return existing.status();
  if (*existing) return Status::InvalidArgument("phase '" + p.name + "' already exists");
  nlohmann::json conds = p.ToJson()["conditions"];
  auto st = db.Prepare(
      "INSERT INTO phases(name, shape, split, nearby, conditions, turn_away_repeat, max_turns) VALUES (?, ?, ?, ?, ?, ?, ?)");
  if (!st.ok()) return st.status();
  st->Bind(1, p.name).Bind(2, p.shape).Bind(3, p.split).Bind(4, nlohmann::json(p.nearby).dump()).Bind(5, conds.dump());
  GDA_RETURN_IF_ERROR(st->Bind(6, static_cast<int64_t>(p.turn_away_repeat)).Bind(7, static_cast<int64_t>(p.max_turns)).Run());
  for (const AgentCondition& c : p.conditions) {
    auto s = db.Prepare("INSERT OR IGNORE INTO agent_snapshots(id) VALUES (?)");
    if (!s.ok()) return s.status();
    GDA_RETURN_IF_ERROR(s->Bind(1, c.snapshot).Run());
  }
  return Status::Ok();
}

Result<std::optional<PhaseRow>> FindPhase(Database& db, const std::string& name) {
  auto st = db.PrepareCached(std::string(kPhaseColumns) + " WHERE name = ?");
  if (!st.ok()) return st.status();
  st->Bind(1, name);
  if (!st->Step()) {
    if (!st->status().ok()) return st->status();
    return std::optional<PhaseRow>();
  }
  return std::optional<PhaseRow>(ReadPhase(*st));
}

Result<std::vector<PhaseRow>> ListPhases(Database& db) {
  auto st = db.PrepareCached(std::string(kPhaseColumns) + " ORDER BY created_at, name");
  if (!st.ok()) return st.status();
  std::vector<PhaseRow> out;
  while (st->Step()) out.push_back(ReadPhase(*st));
  if (!st->status().ok()) return st->status();
  return out;
}

Status SetPhaseStatus(Database& db, const std::string& name, const std::string& status) {
  if (status != "open" && status != "closed") return Status::InvalidArgument("a phase can only be opened or closed");
  auto found = FindPhase(db, name);
  if (!found.ok()) return found.status();
  if (!*found) return Status::NotFound("no phase named '" + name + "'");
  const char* column = status == "open" ? "opened_at" : "closed_at";
  auto st = db.Prepare(std::string("UPDATE phases SET status = ?, ") + column +
                       " = strftime('%Y-%m-%dT%H:%M:%fZ','now') WHERE name = ?");
  if (!st.ok()) return st.status();
  return st->Bind(1, status).Bind(2, name).Run();
}

Result<nlohmann::json> PhaseProgress(Database& db, const std::string& name) {
  nlohmann::json out = {{"phase", name}, {"assignments", 0}, {"submitted", 0},
                        {"by_condition", nlohmann::json::object()}, {"dialogs", nlohmann::json::object()}};
  auto a = db.Prepare(
      "SELECT condition, COUNT(*), SUM(stage = 'submitted') FROM assignments WHERE phase = ? AND mode <> 'pilot' "
      "GROUP BY condition");
  if (!a.ok()) return a.status();
  a->Bind(1, name);
  int total = 0, submitted = 0;
  while (a->Step()) {
    out["by_condition"][a->ColumnText(0)] = {{"assignments", a->ColumnInt(1)}, {"submitted", a->ColumnInt(2)}};
    total += static_cast<int>(a->ColumnInt(1));
    submitted += static_cast<int>(a->ColumnInt(2));
  }
  if (!a->status().ok()) return a->status();
  out["assignments"] = total;
  out["submitted"] = submitted;
  auto d = db.Prepare(
      "SELECT d.task_type, SUM(d.status <> 'pending'), SUM(d.status IN ('done', 'exited', 'answered')), "
      "SUM(d.status = 'done') FROM dialogs d JOIN assignments a ON a.id = d.assignment WHERE a.phase = ? "
      "AND a.mode <> 'pilot' GROUP BY d.task_type");
  if (!d.ok()) return d.status();
  d->Bind(1, name);
  while (d->Step())
    out["dialogs"][d->ColumnText(0)] = {
        {"started", d->ColumnInt(1)}, {"finished", d->ColumnInt(2)}, {"agent_done", d->ColumnInt(3)}};
  if (!d->status().ok()) return d->status();
  // Pilot rows (gda serve --pilot) are counted apart, never in the progress.
  auto pilot = db.Prepare("SELECT COUNT(*) FROM assignments WHERE phase = ? AND mode = 'pilot'");
  if (!pilot.ok()) return pilot.status();
  pilot->Bind(1, name);
  if (pilot->Step()) out["pilot_assignments"] = pilot->ColumnInt(0);
  if (!pilot->status().ok()) return pilot->status();
  return out;
}

}  // namespace gda::store
