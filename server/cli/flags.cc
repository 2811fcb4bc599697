#include "server/cli/flags.h"

#include <cstdlib>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "agent/util/strings.h"

namespace gda::cli {
namespace {

std::string DefaultText(const std::string* v) { return v->empty() ? "" : "\"" + *v + "\""; }
std::string DefaultText(const int* v) { return std::to_string(*v); }
std::string DefaultText(const double* v) {
  std::ostringstream s;
  s << *v;
  return s.str();
}
std::string DefaultText(const bool* v) { return *v ? "true" : "false"; }
std::string DefaultText(const std::vector<std::string>*) { return ""; }

}  // namespace

FlagSet::FlagSet(std::string usage, std::string summary) : usage_(std::move(usage)), summary_(std::move(summary)) {
  const char* env = std::getenv("GDA_LOG_LEVEL");
  log_level_ = env ? env : "info";
  Add("config", &config_path_, "read flag values from a JSON object in FILE (command-line flags win)");
  Add("log-level", &log_level_, "trace, debug, info, warn, error or off (env GDA_LOG_LEVEL)");
}

void FlagSet::Add(const std::string& name, std::string* v, const std::string& help) {
  flags_.push_back({name, v, help, DefaultText(v)});
}
void FlagSet::Add(const std::string& name, int* v, const std::string& help) { flags_.push_back({name, v, help, DefaultText(v)}); }
void FlagSet::Add(const std::string& name, double* v, const std::string& help) {
  flags_.push_back({name, v, help, DefaultText(v)});
}
void FlagSet::Add(const std::string& name, bool* v, const std::string& help) { flags_.push_back({name, v, help, DefaultText(v)}); }
void FlagSet::Add(const std::string& name, std::vector<std::string>* v, const std::string& help) {
  flags_.push_back({name, v, help, DefaultText(v)});
}
void FlagSet::AddPositional(const std::string& name, std::string* value, const std::string& help, bool required) {
  positionals_.push_back({name, value, help, required});
}

FlagSet::Flag* FlagSet::Find(const std::string& name) {
  for (Flag& f : flags_)
    if (f.name == name) return &f;
  return nullptr;
}

Status FlagSet::Set(Flag& flag, const std::string& text) {
  if (auto* s = std::get_if<std::string*>(&flag.target)) {
    **s = text;
  } else if (auto* i = std::get_if<int*>(&flag.target)) {
    auto v = ParseInt(text);
    if (!v) return Status::InvalidArgument("--" + flag.name + " expects an integer, not '" + text + "'");
    **i = *v;
  } else if (auto* d = std::get_if<double*>(&flag.target)) {
    auto v = ParseDouble(text);
    if (!v) return Status::InvalidArgument("--" + flag.name + " expects a number, not '" + text + "'");
    **d = *v;
  } else if (auto* b = std::get_if<bool*>(&flag.target)) {
    if (text == "true" || text == "1") **b = true;
    else if (text == "false" || text == "0") **b = false;
    else return Status::InvalidArgument("--" + flag.name + " expects true or false, not '" + text + "'");
  } else if (auto* list = std::get_if<std::vector<std::string>*>(&flag.target)) {
    (*list)->push_back(text);
  }
  return Status::Ok();
}

Status FlagSet::ApplyConfig(const std::string& path) {
  std::ifstream in(path);
  if (!in) return Status::IoError(path + ": cannot open config file");
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(in);
  } catch (const nlohmann::json::exception& e) {  // cut off, or edited by hand: say where
    return Status::InvalidArgument(path + ": not valid JSON: " + e.what());
  }
  if (!j.is_object()) return Status::InvalidArgument(path + ": config must be a JSON object");
  for (auto it = j.begin(); it != j.end(); ++it) {
    Flag* flag = Find(it.key());
    if (!flag || flag->name == "config") return Status::InvalidArgument(path + ": unknown flag '" + it.key() + "'");
    std::vector<nlohmann::json> values = it->is_array() ? it->get<std::vector<nlohmann::json>>() : std::vector{*it};
    for (const nlohmann::json& v : values) {
      GDA_RETURN_IF_ERROR(Set(*flag, v.is_string() ? v.get<std::string>() : v.dump()));
    }
  }
  return Status::Ok();
}

Status FlagSet::Parse(const std::vector<std::string>& args) {
  // The config file is applied first so that the command line overrides it.
  for (size_t i = 0; i < args.size(); ++i) {
    if (args[i] == "--config" && i + 1 < args.size()) GDA_RETURN_IF_ERROR(ApplyConfig(args[i + 1]));
    if (StartsWith(args[i], "--config=")) GDA_RETURN_IF_ERROR(ApplyConfig(args[i].substr(9)));
  }
  size_t next_positional = 0;
  for (size_t i = 0; i < args.size(); ++i) {
    const std::string& arg = args[i];
    if (arg == "--help" || arg == "-h") {
      help_requested_ = true;
      return Status::Ok();
    }
    if (StartsWith(arg, "--") && arg.size() > 2) {
      std::string name = arg.substr(2), value;
      bool has_value = false;
      if (size_t eq = name.find('='); eq != std::string::npos) {
        value = name.substr(eq + 1);
        name = name.substr(0, eq);
        has_value = true;
      }
      Flag* flag = Find(name);
      if (!flag && StartsWith(name, "no-") && !has_value) {
        flag = Find(name.substr(3));
        if (flag && std::holds_alternative<bool*>(flag->target)) {
          *std::get<bool*>(flag->target) = false;
          continue;
        }
        flag = nullptr;
      }
      if (!flag) return Status::InvalidArgument("unknown flag --" + name + " (see --help)");
      if (!has_value && std::holds_alternative<bool*>(flag->target)) {
        *std::get<bool*>(flag->target) = true;
        continue;
      }
      if (!has_value) {
        if (i + 1 >= args.size()) return Status::InvalidArgument("--" + name + " needs a value");
        value = args[++i];
      }
      GDA_RETURN_IF_ERROR(Set(*flag, value));
      continue;
    }
    if (next_positional >= positionals_.size()) return Status::InvalidArgument("unexpected argument '" + arg + "'");
    *positionals_[next_positional++].value = arg;
  }
  for (size_t p = next_positional; p < positionals_.size(); ++p)
    if (positionals_[p].required) return Status::InvalidArgument("missing argument " + positionals_[p].name);
  return Status::Ok();
}

std::string FlagSet::Help() const {
  std::ostringstream out;
  out << "usage: " << usage_ << "\n\n" << summary_ << "\n";
  if (!positionals_.empty()) {
    out << "\narguments:\n";
    for (const Positional& p : positionals_) out << "  " << p.name << (p.required ? "" : " (optional)") << "\n      " << p.help << "\n";
  }
  out << "\nflags:\n";
  for (const Flag& f : flags_) {
    std::string kind = std::holds_alternative<bool*>(f.target) ? ""
                       : std::holds_alternative<int*>(f.target)    ? " N"
                       : std::holds_alternative<double*>(f.target) ? " X"
                       : std::holds_alternative<std::vector<std::string>*>(f.target) ? " VALUE (repeatable)"
                                                                    : " VALUE";
    out << "  --" << f.name << kind;
    if (!f.default_text.empty()) out << "  (default " << f.default_text << ")";
    out << "\n      " << f.help << "\n";
  }
  out << "  --help\n      print this help\n";
  return out.str();
}

}  // namespace gda::cli
