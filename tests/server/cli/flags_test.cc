#include "server/cli/flags.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

namespace gda::cli {
namespace {

struct Values {
  std::string name = "default";
  int port = 8080;
  double rho = 0.5;
  bool json = false;
  std::string positional;
};

FlagSet Define(Values& v) {
  FlagSet flags("gda test [--port N] WORD", "a test command");
  flags.Add("name", &v.name, "a name");
  flags.Add("port", &v.port, "a port");
  flags.Add("rho", &v.rho, "a rate");
  flags.Add("json", &v.json, "JSON output");
  flags.AddPositional("WORD", &v.positional, "a word", /*required=*/false);
  return flags;
}

TEST(Flags, ParsesEveryForm) {
  Values v;
  FlagSet flags = Define(v);
  ASSERT_TRUE(flags.Parse({"--port", "9000", "--rho=0.25", "--json", "hello", "--name=x"}).ok());
  EXPECT_EQ(v.port, 9000);
  EXPECT_DOUBLE_EQ(v.rho, 0.25);
  EXPECT_TRUE(v.json);
  EXPECT_EQ(v.positional, "hello");
  EXPECT_EQ(v.name, "x");
}

TEST(Flags, ErrorsSayWhatWasWrong) {
  Values v;
  FlagSet flags = Define(v);
  EXPECT_EQ(flags.Parse({"--port", "eighty"}).message(), "--port expects an integer, not 'eighty'");
  Values w;
  FlagSet flags2 = Define(w);
  EXPECT_EQ(flags2.Parse({"--colour", "red"}).message(), "unknown flag --colour (see --help)");
  Values x;
  FlagSet flags3 = Define(x);
  EXPECT_EQ(flags3.Parse({"--name"}).message(), "--name needs a value");
}

TEST(Flags, ConfigFileIsOverriddenByTheCommandLine) {
  std::string path = (std::filesystem::temp_directory_path() / "gda_flags_config.json").string();
  std::ofstream(path) << R"({"port": 7000, "name": "from-config", "json": true})";
  Values v;
  FlagSet flags = Define(v);
  ASSERT_TRUE(flags.Parse({"--config", path, "--port", "7001"}).ok());
  EXPECT_EQ(v.port, 7001);
  EXPECT_EQ(v.name, "from-config");
  EXPECT_TRUE(v.json);
}

TEST(Flags, ConfigFileWithUnknownKeyIsRefused) {
  std::string path = (std::filesystem::temp_directory_path() / "gda_flags_bad.json").string();
  std::ofstream(path) << R"({"prot": 7000})";
  Values v;
  FlagSet flags = Define(v);
  Status s = flags.Parse({"--config", path});
  EXPECT_NE(s.message().find("unknown flag 'prot'"), std::string::npos) << s.message();
}

// A config cut off (or mistyped by hand) says it is not JSON and where, not
// that it is "not an object"; an array is valid JSON but no config.
TEST(Flags, ConfigFileThatIsNotJsonSaysWhere) {
  std::string path = (std::filesystem::temp_directory_path() / "gda_flags_cut.json").string();
  std::ofstream(path) << R"({"port": 7000, "name": )";
  Values v;
  FlagSet flags = Define(v);
  Status s = flags.Parse({"--config", path});
  EXPECT_NE(s.message().find("gda_flags_cut.json: not valid JSON: "), std::string::npos) << s.message();
  EXPECT_NE(s.message().find("line 1, column 24"), std::string::npos) << s.message();
  std::ofstream(path, std::ios::trunc) << "[7000]";
  FlagSet again = Define(v);
  EXPECT_NE(again.Parse({"--config", path}).message().find("config must be a JSON object"), std::string::npos);
}

TEST(Flags, HelpListsEveryFlagWithItsDefault) {
  Values v;
  FlagSet flags = Define(v);
  ASSERT_TRUE(flags.Parse({"--help"}).ok());
  EXPECT_TRUE(flags.help_requested());
  std::string help = flags.Help();
  for (const char* s : {"--port N  (default 8080)", "--rho X  (default 0.5)", "--json", "--config", "--log-level", "WORD"})
    EXPECT_NE(help.find(s), std::string::npos) << s << "\n" << help;
}

}  // namespace
}  // namespace gda::cli
