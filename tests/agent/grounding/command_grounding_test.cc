// Real worker commands parsed and grounded end to end by the Initial agent
// (seed lexicon, parser trained on the 44 seed pairs, no concept labels).
#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>
#include <set>

#include "agent/dialog/command_eval.h"
#include "agent/dialog/understanding.h"
#include "agent/parser/tokenizer.h"
#include "tests/agent/dialog/seed_agent.h"

namespace gda::dialog {
namespace {

struct Agent {
  AgentModel& model = SeedAgent();
  grounding::Grounder grounder{&model.kb(), &model.lexicon().ontology(), grounding::GroundingOptions{model.config().items},
                               [this](const std::string& p, int o) { return model.concepts().Confidence(p, o); }};
  Understanding Read(const std::string& utterance, std::optional<Role> asked = std::nullopt) const {
    UnderstandingOptions options;
    options.asked_role = asked;
    return Understand(model.parser(), grounder, model.kb(), utterance, options);
  }
};

const Agent& TheAgent() {
  static Agent* a = new Agent;
  return *a;
}

// The top denotation of the best reading, "" with none.
std::string Top(const Understanding& u) {
  return u.readings.empty() || u.readings[0].groundings.empty() ? "" : u.readings[0].groundings[0].first;
}

std::set<std::string> RoomsOfType(const std::string& type) {
  std::set<std::string> rooms;
  std::ifstream in(std::string(GDA_TEST_DATA_DIR) + "/office/static_facts.txt");
  std::string prefix = type + "(";
  for (std::string line; std::getline(in, line);)
    if (line.rfind(prefix, 0) == 0) rooms.insert(line.substr(prefix.size(), line.size() - prefix.size() - 1));
  return rooms;
}

TEST(CommandGrounding, WaltersOfficeIs3422) {
  Understanding u = TheAgent().Read("go to walter 's office");
  ASSERT_FALSE(u.readings.empty());
  EXPECT_EQ(Top(u), "walk(3422)");
  EXPECT_NEAR(u.readings[0].groundings[0].second, 1.0, 1e-9);
  EXPECT_EQ(TopAction(u), (TaskValues{{Role::kAction, "walk"}, {Role::kGoal, "3422"}}));
  EXPECT_GT(u.bx.at(Role::kGoal).at("3422"), 0.9);
}

TEST(CommandGrounding, LabByTheKitchenIs3414) {
  Understanding u = TheAgent().Read("the lab by the kitchen");
  EXPECT_EQ(Top(u), "3414");
  EXPECT_EQ(TopAnswer(u, Role::kGoal, TheAgent().model.lexicon().ontology()), "3414");
  EXPECT_EQ(TopAction(TheAgent().Read("go to the lab by the kitchen")),
            (TaskValues{{Role::kAction, "walk"}, {Role::kGoal, "3414"}}));
}

TEST(CommandGrounding, TheOfficeSpreadsOverTheElevenOffices) {
  std::set<std::string> offices = RoomsOfType("office");
  ASSERT_EQ(offices.size(), 11u);
  Understanding u = TheAgent().Read("go to the office");
  ASSERT_FALSE(u.readings.empty());
  std::set<std::string> got;
  for (const auto& [d, c] : u.readings[0].groundings) {
    EXPECT_NEAR(c, 1.0 / 11, 1e-9) << d;
    got.insert(d);
  }
  std::set<std::string> want;
  for (const std::string& o : offices) want.insert("walk(" + o + ")");
  EXPECT_EQ(got, want);
  // Ambiguous: the walk is certain, the goal is not named.
  EXPECT_EQ(TopAction(u), (TaskValues{{Role::kAction, "walk"}}));
  for (const std::string& o : offices) EXPECT_NEAR(u.bx.at(Role::kGoal).at(o), 1.0 / 11, 1e-6);
}

TEST(CommandGrounding, PeopleAndRoomsOfOtherRealCommands) {
  const Agent& a = TheAgent();
  const semantics::Ontology& ont = a.model.lexicon().ontology();
  EXPECT_EQ(TopAction(a.Read("give the yellow can to peggy")),
            (TaskValues{{Role::kAction, "bring"}, {Role::kRecipient, "p"}}));  // no labels: no object picked
  EXPECT_EQ(TopAnswer(a.Read("walter 's office", Role::kGoal), Role::kGoal, ont), "3422");
  EXPECT_EQ(TopAnswer(a.Read("peggy", Role::kRecipient), Role::kRecipient, ont), "p");
  EXPECT_EQ(TopAnswer(a.Read("go to the lab by the kitchen", Role::kGoal), Role::kGoal, ont), "3414");
}

// What workers of the studies typed (icra2019 and v2 logs) that the paper's
// seed lexicon cannot read: the world's names (nicknames, last names, the
// letter on a person's picture, possessives without an apostrophe), room
// numbers after "office", plurals and one-letter typos.
TEST(CommandGrounding, TheWorldsNamesAndWorkersSpelling) {
  const Agent& a = TheAgent();
  auto walk = [](const std::string& room) { return TaskValues{{Role::kAction, "walk"}, {Role::kGoal, room}}; };
  EXPECT_EQ(TopAction(a.Read("Go to Robert Office")), walk("3510"));
  EXPECT_EQ(TopAction(a.Read("Travel to Robert Bob brown office.")), walk("3510"));
  EXPECT_EQ(TopAction(a.Read("go to daves office")), walk("3420"));
  EXPECT_EQ(TopAction(a.Read("go to dr hughes office")), walk("3402"));
  EXPECT_EQ(TopAction(a.Read("go to office 3420")), walk("3420"));
  EXPECT_EQ(TopAction(a.Read("walk to room 3420")), walk("3420"));
  EXPECT_EQ(TopAction(a.Read("Go to the lounge by the kitche")), walk("3514"));
  // An owner's name for their office.
  EXPECT_EQ(TopAction(a.Read("Go to S")), walk("3430"));
  EXPECT_EQ(TopAction(a.Read("Go to the loung next to richard rogue")), walk("3514"));
  EXPECT_EQ(TopAction(a.Read("Go to the office between Richard Rogue and Peggy Parker")), walk("3510"));
  EXPECT_EQ(TopAnswer(a.Read("bob", Role::kRecipient), Role::kRecipient, a.model.lexicon().ontology()), "b");
  EXPECT_EQ(TopAnswer(a.Read("bob", Role::kGoal), Role::kGoal, a.model.lexicon().ontology()), "3510");
  const semantics::Ontology& ont = a.model.lexicon().ontology();
  EXPECT_EQ(TopAnswer(a.Read("walters ofice", Role::kGoal), Role::kGoal, ont), "3422");
  EXPECT_EQ(TopAnswer(a.Read("mal", Role::kRecipient), Role::kRecipient, ont), "m");
  EXPECT_EQ(TopAnswer(a.Read("B", Role::kRecipient), Role::kRecipient, ont), "b");
  EXPECT_EQ(TopAction(a.Read("bring the cans to smalt")),
            (TaskValues{{Role::kAction, "bring"}, {Role::kRecipient, "s"}}));  // no labels: no object picked
}

// Where a room is, as the studies' workers described it on the map
// (data/parsing/lex_initial.txt): corners, "across from", "beside", "closest
// to", "located", the owner's letter after "office", "be in".
TEST(CommandGrounding, WhereARoomIsAsWorkersSayIt) {
  const Agent& a = TheAgent();
  auto walk = [](const std::string& room) { return TaskValues{{Role::kAction, "walk"}, {Role::kGoal, room}}; };
  EXPECT_EQ(TopAction(a.Read("go to the bottom right pod")), walk("3518"));  // south and east
  EXPECT_EQ(TopAction(a.Read("go to the top left pod")), walk("3408"));
  EXPECT_EQ(TopAction(a.Read("go to the lab across from dr sybil smalt 's office")), walk("3414b"));
  EXPECT_EQ(TopAction(a.Read("go to the lab closest to the printer")), walk("3414a"));
  EXPECT_EQ(TopAction(a.Read("go to the lounge located beside richard rogue 's office")), walk("3514"));
  EXPECT_EQ(TopAction(a.Read("go to the pod near the printer")), (TaskValues{{Role::kAction, "walk"}}));  // two pods
  EXPECT_EQ(TopAction(a.Read("go to office m")), walk("3502"));
  // the letter before "office", or after "marked" / "labeled", as the map shows it
  EXPECT_EQ(TopAction(a.Read("go to the N office")), walk("3404"));
  EXPECT_EQ(TopAction(a.Read("go to the office marked N")), walk("3404"));
  EXPECT_EQ(TopAction(a.Read("go to the office labeled S")), walk("3430"));
  EXPECT_EQ(TopAction(a.Read("Robot should be in Dr. Heidi Hughes's office.")), walk("3402"));
  EXPECT_EQ(TopAction(a.Read("Go inside Dr. Sybil Smalt's office")), walk("3430"));
  EXPECT_EQ(TopAction(a.Read("goto David \"Dave\" Daniel's office")), walk("3420"));
  EXPECT_EQ(TopAction(a.Read("Go to D office.")), walk("3420"));
  EXPECT_EQ(TopAction(a.Read("You should be at Richard Rogue's office")), walk("3512"));
}

// One room from another: the neighbour that way ("the lab above the kitchen" is
// the small lab over it, not every lab in the map's northern half), and a
// relative clause that adds nothing ("the pod which is next to the lounge").
TEST(CommandGrounding, WhereARoomIsFromAnother) {
  const Agent& a = TheAgent();
  auto walk = [](const std::string& room) { return TaskValues{{Role::kAction, "walk"}, {Role::kGoal, room}}; };
  EXPECT_EQ(TopAction(a.Read("Go to the office to the right of Dr. Sybil Smalt's office.")), walk("3432"));  // v2
  EXPECT_EQ(TopAction(a.Read("go to the lab above the kitchen")), walk("3414"));
  EXPECT_EQ(TopAction(a.Read("go to the lab north of the kitchen")), walk("3414"));  // not the north half's 3436
  EXPECT_EQ(TopAction(a.Read("go to the pod to the right of the lounge")), walk("3410"));
  EXPECT_EQ(TopAction(a.Read("go to the office to the west of dave 's office")), walk("3418"));
  // v2 answers: "west of" as "to the west of", not dave's own office (in the west half)
  EXPECT_EQ(TopAction(a.Read("go to the office west of dave 's office")), walk("3418"));
  EXPECT_EQ(Top(a.Read("the office west of dave 's office", Role::kGoal)), "3418");
  EXPECT_EQ(TopAction(a.Read("go to the pod which is next to the lounge")), walk("3410"));
  EXPECT_EQ(TopAction(a.Read("go to the lab in the middle of the building")), walk("3414"));
  // a room by who is in it (v2 commands)
  EXPECT_EQ(TopAction(a.Read("You should go to the office where Bob works")), walk("3510"));
  EXPECT_EQ(TopAction(a.Read("Go to the Office that Mallory \"Mal\" Maroon is in.")), walk("3502"));
  EXPECT_EQ(TopAction(a.Read("go find walter ward")), walk("3422"));
  EXPECT_EQ(TopAction(a.Read("Go to the office on the right of Dr. Sybil Smalt's office")), walk("3432"));  // ICRA
  EXPECT_EQ(TopAction(a.Read("go to the office next to the conference room with nobody in it")), walk("3418"));
  EXPECT_EQ(TopAction(a.Read("find the can and bring it to bob")).at(Role::kAction), "bring");
}

// "Between the other two" of one kind is the middle one (a training worker's
// command for 3414); between two of another kind it is not, and the seed's
// "between A and B" still reads two named rooms. "over" as "above".
TEST(CommandGrounding, TheOneBetweenTheOtherTwoIsTheMiddleOne) {
  const Agent& a = TheAgent();
  auto walk = [](const std::string& room) { return TaskValues{{Role::kAction, "walk"}, {Role::kGoal, room}}; };
  EXPECT_EQ(Top(a.Read("the lab between the other two labs", Role::kGoal)), "3414");
  EXPECT_EQ(TopAction(a.Read("go to the pod between the two pods")), walk("3410"));
  EXPECT_EQ(TopAction(a.Read("go to the pod in between the other two pods")), walk("3410"));
  EXPECT_EQ(TopAction(a.Read("go to the lab between the other labs")), walk("3414"));
  const Understanding offices = a.Read("go to the pod between the two offices");
  ASSERT_FALSE(offices.readings.empty());
  EXPECT_EQ(offices.readings.front().form.find("middle("), std::string::npos) << offices.readings.front().form;
  EXPECT_EQ(TopAction(a.Read("go to the pod between mal and peggy 's offices")), walk("3504"));  // ICRA
  EXPECT_EQ(TopAction(a.Read("go to the lab over the kitchen")), walk("3414"));
  EXPECT_EQ(Top(a.Read("the northeastern pod", Role::kGoal)), "3424");  // ICRA
}

// The task's map marks the goal with a red X (its caption: "the room marked
// X"): the mark is the room the agent must ask about, not a room it guesses.
// "go to the x" went to Dave's office ("x" borrowed a person's letter) and
// "the lounge marked with an x in the diagram" to the middle lab (an ICRA command).
TEST(CommandGrounding, TheMapsMarkIsTheRoomToAskAbout) {
  const Agent& a = TheAgent();
  const TaskValues walk_somewhere = {{Role::kAction, "walk"}};
  EXPECT_EQ(TopAction(a.Read("go to the x")), walk_somewhere);
  EXPECT_EQ(TopAction(a.Read("go to the red x")), walk_somewhere);
  EXPECT_EQ(TopAction(a.Read("go to the room marked x")), walk_somewhere);
  EXPECT_EQ(TopAction(a.Read("go to the room with the red x")), walk_somewhere);
  const Understanding lounge = a.Read("Please go to the lounge marked with an X in the diagram with green border");
  std::set<std::string> rooms;
  for (const auto& [room, p] : lounge.bx.at(Role::kGoal))
    if (p > 0.2) rooms.insert(room);
  EXPECT_EQ(rooms, (std::set<std::string>{"3406", "3514"}));  // the two lounges
}

// "the room <relation> X" is the room the relation picks out, not X (the
// reading used to keep the landmark: Peggy's office, Dave's office, the
// kitchen). "room" means any location and is never lent to an unknown word:
// "the table" stays an unknown word, not a room.
TEST(CommandGrounding, TheRoomARelationPicksOut) {
  const Agent& a = TheAgent();
  auto walk = [](const std::string& room) { return TaskValues{{Role::kAction, "walk"}, {Role::kGoal, room}}; };
  EXPECT_EQ(TopAction(a.Read("be in the room between peggy parker and mallory maroon")), walk("3504"));  // ICRA
  std::set<std::string> west;
  const Understanding west_of_dave = a.Read("enter the room to the west of dave 's office");  // ICRA
  for (const auto& [room, p] : west_of_dave.bx.at(Role::kGoal))
    if (p > 0.2) west.insert(room);
  EXPECT_EQ(west, (std::set<std::string>{"3414a", "3418"}));
  // four rooms are next to the kitchen: a walk whose goal the dialog asks for, not the kitchen
  EXPECT_EQ(TopAction(a.Read("go to the room next to the kitchen")), (TaskValues{{Role::kAction, "walk"}}));
  const TaskValues table = TopAction(a.Read("can you take the red can that is on the table to walter ward"));
  EXPECT_EQ(table.at(Role::kAction), "bring");
  EXPECT_EQ(table.at(Role::kRecipient), "w");
}

// The farthest room of its kind that way, the corner rooms, the largest and
// smallest and the tallest of a kind, and where on the map as a property of the room ("in the
// ... corner" keeps the noun).
TEST(CommandGrounding, TheFarthestRoomOfItsKindAndTheCorners) {
  const Agent& a = TheAgent();
  auto walk = [](const std::string& room) { return TaskValues{{Role::kAction, "walk"}, {Role::kGoal, room}}; };
  EXPECT_EQ(TopAction(a.Read("go to the lab on the far right")), walk("3436"));
  EXPECT_EQ(TopAction(a.Read("go to the rightmost lab")), walk("3436"));
  EXPECT_EQ(TopAction(a.Read("go to the conference room on the far left")), walk("3416"));
  EXPECT_EQ(TopAction(a.Read("go to the lab in the top right corner")), walk("3436"));
  EXPECT_EQ(TopAction(a.Read("go to the corner pod room")), walk("3518"));  // v2
  EXPECT_EQ(TopAction(a.Read("go to the pod in the bottom right corner")), walk("3518"));
  // The east half holds three labs; "the lab on the east side" prefers the one farthest east.
  EXPECT_EQ(TopAction(a.Read("go to the lab on the east side")), walk("3436"));
  // "eastern" is the east half too: the three eastern labs, not all four, the farthest first.
  std::set<std::string> eastern;
  const Understanding eastern_lab = a.Read("go to the eastern lab");  // (a temporary would die before the loop)
  for (const auto& [room, p] : eastern_lab.bx.at(Role::kGoal))
    if (p > 0.1) eastern.insert(room);
  EXPECT_EQ(eastern, (std::set<std::string>{"3414", "3414b", "3436"}));
  EXPECT_EQ(TopAction(eastern_lab), walk("3436"));
  EXPECT_EQ(TopAction(a.Read("Go to the large lounge.")), walk("3406"));  // v2
  EXPECT_EQ(TopAction(a.Read("go to the small lab")), walk("3414"));
  EXPECT_EQ(TopAction(a.Read("go to the big pod")), walk("3410"));
  // The tallest of its kind: the lab down the right edge, not the other large one (3414b).
  EXPECT_EQ(TopAction(a.Read("go to the tall lab")), walk("3436"));
  EXPECT_EQ(TopAction(a.Read("go to the vertical lab")), walk("3436"));
  EXPECT_EQ(TopAction(a.Read("go to the lab furthest to the right")), walk("3436"));
  EXPECT_EQ(TopAction(a.Read("go to the pod farthest to the left")), (TaskValues{{Role::kAction, "walk"}}));  // 3 at the left edge
  // The object sense of "tall" is kept.
  const Understanding tall_can = a.Read("bring the tall can to bob");
  ASSERT_FALSE(tall_can.readings.empty());
  EXPECT_NE(tall_can.readings.front().form.find("tall("), std::string::npos);
}

// A bare "move" says go or move something: both actions stay open, at one
// score, for the dialog to ask (the verb's entries were weighted by commands
// with their arguments).
TEST(CommandGrounding, ABareVerbWithTwoActionsLeavesTheActionOpen) {
  const Agent& a = TheAgent();
  UnderstandingOptions command;
  command.command = true;
  auto read = [&](const std::string& text) { return Understand(a.model.parser(), a.grounder, a.model.kb(), text, command); };
  Understanding u = read("move");
  ASSERT_EQ(u.readings.size(), 2u);
  EXPECT_EQ(u.readings[0].score, u.readings[1].score);
  EXPECT_NEAR(u.bx.at(Role::kAction).at("walk"), u.bx.at(Role::kAction).at("move"), 1e-9);
  EXPECT_EQ(read("deliver").readings.size(), 1u);
}

// The world's perceptual words (data/ispy32/predicates.txt) are the agent's
// own: "the red can" is red and can, not blue and can borrowed from the nearest
// seed word; the paper's seed lexicon (--paper) still lacks them.
TEST(CommandGrounding, TheWorldsPerceptualWordsAreNotBorrowed) {
  const Agent& a = TheAgent();
  Understanding u = a.Read("give the red can to mallory");
  ASSERT_FALSE(u.readings.empty());
  EXPECT_EQ(u.readings[0].form, "bring(a_i(lambda x:i.(and(red(x), can(x)))), m)");
  EXPECT_TRUE(u.unknown_words.empty());
  EXPECT_NE(a.Read("bring the green bottle to bob").readings.at(0).form.find("green(x)"), std::string::npos);
  EXPECT_TRUE(a.model.concepts().Has("red"));
  EXPECT_FALSE(a.model.concepts().Find("red")->trained());  // nobody has labelled anything red yet
  // A word the seed has only for rooms ("top :- N : north") gets the object sense as well.
  EXPECT_EQ(a.Read("bring the container with the red top to bob").readings.at(0).form,
            "bring(a_i(lambda x:i.(and(and(red(x), top(x)), container(x)))), b)");
  EXPECT_EQ(TopAction(a.Read("go to the top left pod")),
            (TaskValues{{Role::kAction, "walk"}, {Role::kGoal, "3408"}}));
}

// A relocation that leaves its source unsaid (held-out ICRA commands: "take the
// coke to the pod", "Take the red lid to the Lounge") is a move from some
// location: the goal and the object are read, the source stays open for the
// dialog to ask, spread over every room rather than the first few groundings'.
TEST(CommandGrounding, ARelocationWithoutItsSourceLeavesTheSourceOpen) {
  const Agent& a = TheAgent();
  Understanding u = a.Read("move the pringles can to the kitchen");
  ASSERT_FALSE(u.readings.empty());
  EXPECT_EQ(u.readings[0].form,
            "move(a_i(lambda x:i.(and(pringles(x), can(x)))), a_l(lambda y:l.(location(y))), a_l(lambda z:l.(kitchen(z))))");
  EXPECT_EQ(TopAction(u), (TaskValues{{Role::kAction, "move"}, {Role::kGoal, "3520"}}));
  ASSERT_TRUE(u.bx.count(Role::kSource));
  double most = 0;
  int rooms = 0;
  for (const auto& [room, mass] : u.bx.at(Role::kSource)) {
    if (room == kUnknownValue) continue;  // the share of readings silent on the source
    most = std::max(most, mass);
    ++rooms;
  }
  EXPECT_EQ(rooms, 26);
  EXPECT_LT(most, 0.05) << "no room is the source more than another";
  // To a person it is a delivery, as with "bring" and "give".
  EXPECT_EQ(TopAction(a.Read("take the pringles can to walter")).at(Role::kAction), "bring");
  EXPECT_EQ(TopAction(a.Read("take the red lid to the lounge")).at(Role::kAction), "move");
}

// A hurried worker's first command is sometimes the verb alone (held-out ICRA
// commands: "deliver", "DELIVER", "Go", "move"): its action is read, its roles
// stay open for the dialog to ask; words that are no verb ("YES", "good") are
// no command.
TEST(CommandGrounding, ABareVerbIsItsActionWithTheRolesOpen) {
  const Agent& a = TheAgent();
  auto command = [&](const std::string& text) {
    UnderstandingOptions options;
    options.command = true;
    return Understand(a.model.parser(), a.grounder, a.model.kb(), text, options);
  };
  Understanding deliver = command("deliver");
  ASSERT_FALSE(deliver.readings.empty());
  EXPECT_EQ(TopAction(deliver), (TaskValues{{Role::kAction, "bring"}}));
  EXPECT_EQ(deliver.bx.size(), 1u) << "only the action is spoken of";
  EXPECT_GT(deliver.bx.at(Role::kAction).at("bring"), 0.9);
  EXPECT_EQ(TopAction(command("Go")), (TaskValues{{Role::kAction, "walk"}}));
  EXPECT_TRUE(TopAction(command("good")).empty());
  EXPECT_TRUE(command("good").bx.empty());
  EXPECT_EQ(TopAction(command("go to walter 's office")),
            (TaskValues{{Role::kAction, "walk"}, {Role::kGoal, "3422"}})) << "a whole command is read as before";
  EXPECT_TRUE(TopAction(a.Read("deliver")).empty()) << "only a command (the opening's answer) reads a bare verb";
}

// Every reading of every fixture command (and role answer) is normalised, and
// every B_x sums to one; nothing crashes on what workers typed.
// KeepGroundings sums each role's mass by constant index; the same sums, in the
// same order, as adding every grounding's confidence to the role maps one by
// one, down to the last bit (the belief and its stored text depend on it).
// "move the object" has one grounding per object and pair of rooms.
TEST(CommandGrounding, RoleMassesAreTheGroundingsSummedInOrder) {
  const Agent& a = TheAgent();
  const semantics::Ontology& ontology = a.model.lexicon().ontology();
  auto role_of_type = [](const std::string& t, std::optional<Role> asked) -> std::optional<Role> {
    std::optional<Role> r = t == "i" ? Role::kPatient : t == "p" ? Role::kRecipient : t == "l" ? Role::kGoal
                           : t == "a" ? std::optional<Role>(Role::kAction) : std::nullopt;
    if (!asked) return r == Role::kAction ? std::nullopt : r;
    if (t == "l" && (*asked == Role::kSource || *asked == Role::kGoal)) return asked;
    return r == asked ? r : std::nullopt;
  };
  int readings = 0, big = 0;
  const std::vector<std::pair<std::string, std::optional<Role>>> said = {
      {"move the object", std::nullopt}, {"take the coke to the pod", std::nullopt},
      {"bring bob a red can", std::nullopt}, {"the lab", Role::kSource}, {"bob", Role::kRecipient},
      {"go to the office", std::nullopt}, {"the lounge", std::nullopt}, {"the can", Role::kPatient}};
  for (const auto& [text, asked] : said) {
    parser::ParseOptions options;
    options.k = 5;
    auto result = a.model.parser().ParseTokens(parser::Tokenize(text), options);
    ASSERT_TRUE(result.ok()) << text;
    for (const parser::Parse& p : (*result)->parses()) {
      auto groundings = a.grounder.Ground(&(*result)->pool(), p.term);
      if (!groundings.ok() || groundings->empty()) continue;
      RoleDistributions want;
      for (const grounding::Grounding& g : *groundings) {
        const grounding::Denotation& d = g.denotation;
        if (d.kind == grounding::Denotation::Kind::kTruth || d.head < 0) continue;
        const semantics::Constant& head = ontology.constant(d.head);
        const std::vector<Role>& roles = RolesOfAction(head.name);
        if (!roles.empty()) {
          want[Role::kAction][head.name] += g.confidence;
          for (size_t i = 0; i < d.args.size() && i < roles.size(); ++i)
            want[roles[i]][ontology.constant(d.args[i]).name] += g.confidence;
        } else if (auto role = role_of_type(ontology.types().ToString(head.type), asked)) {
          want[*role][head.name] += g.confidence;
        }
      }
      Reading r;
      KeepGroundings(*groundings, ontology, asked, &r);
      ASSERT_EQ(r.roles.size(), want.size()) << text;
      for (const auto& [role, dist] : want) {
        ASSERT_EQ(r.roles[role].size(), dist.size()) << text << " " << RoleName(role);
        for (const auto& [v, m] : dist) EXPECT_EQ(r.roles[role][v], m) << text << " " << RoleName(role) << " " << v;
      }
      EXPECT_EQ(r.groundings.size(), std::min<size_t>(groundings->size(), kGroundingsKept));
      ++readings;
      big += groundings->size() > 1000;
    }
  }
  EXPECT_GE(readings, 8);
  EXPECT_GE(big, 1);  // "move the object" over every object and pair of rooms
}

TEST(CommandGrounding, FixtureCommandsGroundNormalised) {
  auto pairs = LoadCommandPairs(std::string(GDA_TEST_FIXTURES_DIR) + "/study/commands-sample.jsonl");
  ASSERT_TRUE(pairs.ok()) << pairs.status().message();
  ASSERT_EQ(pairs->size(), 60u);
  const Agent& a = TheAgent();
  CommandEvaluation eval;
  auto check = [](const Understanding& u, const std::string& what) {
    for (const Reading& r : u.readings) {
      double sum = 0;
      for (const auto& [d, c] : r.groundings) {
        EXPECT_GE(c, 0) << what;
        sum += c;
      }
      if (r.groundings.size() < static_cast<size_t>(kGroundingsKept)) EXPECT_NEAR(sum, 1, 1e-6) << what << " " << r.form;
      else EXPECT_LE(sum, 1 + 1e-6) << what;
    }
    for (const auto& [role, dist] : u.bx) {
      double sum = 0;
      for (const auto& [v, m] : dist) sum += m;
      EXPECT_NEAR(sum, 1, 1e-6) << what << " role " << RoleName(role);
    }
  };
  for (const CommandPair& p : *pairs) {
    Understanding u = a.Read(p.command);
    check(u, p.command);
    eval.AddCommand(p.task, TopAction(u), BeliefArgmax(u), !u.readings.empty());
    for (const RoleAnswer& ans : p.role_answers) {
      Understanding ua = a.Read(ans.utterance, ans.role);
      check(ua, ans.utterance);
      if (p.task.count(ans.role))
        eval.AddAnswer(ans.role, p.task.at(ans.role), TopAnswer(ua, ans.role, a.model.lexicon().ontology()),
                       !ua.readings.empty());
    }
  }
  std::printf("%s", eval.Report().c_str());
  const Tally& all = eval.Commands("all");
  EXPECT_EQ(all.n, 60);
  // Floors a little under what the Initial agent does today (see the printed
  // report), so a regression in parsing or grounding shows here.
  // Today: 44 of 60 ground, 3 of 20 walks exact (0 deliveries and relocations:
  // with no concept labels every object ties), action 37%, role F1 0.18 (the
  // action is not a role), 19 of 182 answers.
  EXPECT_GE(all.parsed, 43);
  EXPECT_GE(eval.Commands("walk").exact, 3);
  EXPECT_GE(all.roles.F1(), 0.16);
  EXPECT_GE(eval.Answers("all").exact, 13);
}

}  // namespace
}  // namespace gda::dialog
