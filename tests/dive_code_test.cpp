// The dive codes: every example of docs/dive-codes.md, a table of competition dives read to
// their meaning, round trips to the canonical text, the two notations of the same motion
// against each other, and every malformed form with the character its message names.
#include "salto/design/dive_code.hpp"

#include <gtest/gtest.h>

#include <string>
#include <vector>

namespace salto::design {
namespace {

using D = Direction;
using P = Position;

// the meaning of one code, as a row of a table
struct Meaning {
  const char* code;
  Direction direction;
  int quarter_somersaults;
  int half_twists;
  Position position;
  Entry entry;
  Facing takeoff, entry_facing;
};

constexpr Facing kFront = Facing::kFront, kBack = Facing::kBack;
constexpr Entry kHead = Entry::kHeadFirst, kFeet = Entry::kFeetFirst;

void ExpectMeaning(const Meaning& m) {
  SCOPED_TRACE(m.code);
  const DiveCode d = ParseDiveCode(m.code);
  EXPECT_EQ(d.text, m.code);
  EXPECT_EQ(d.direction, m.direction);
  EXPECT_EQ(d.quarter_somersaults, m.quarter_somersaults);
  EXPECT_EQ(d.half_twists, m.half_twists);
  EXPECT_EQ(d.position, m.position);
  EXPECT_EQ(d.entry, m.entry);
  EXPECT_EQ(d.takeoff_facing, m.takeoff);
  EXPECT_EQ(d.entry_facing, m.entry_facing);
  EXPECT_EQ(d.Canonical(), m.code);
}

// dives of the World Aquatics tables (springboard and platform), read by hand from the rules
// of D 1.5: the group, the flying digit or direction, the half somersaults, the half twists
TEST(DiveCodeWorldAquatics, CompetitionDives) {
  const std::vector<Meaning> table = {
      {"101A", D::kForward, 2, 0, P::kStraight, kHead, kFront, kBack},
      {"103B", D::kForward, 6, 0, P::kPike, kHead, kFront, kBack},
      {"105B", D::kForward, 10, 0, P::kPike, kHead, kFront, kBack},
      {"107B", D::kForward, 14, 0, P::kPike, kHead, kFront, kBack},
      {"109C", D::kForward, 18, 0, P::kTuck, kHead, kFront, kBack},
      {"112B", D::kForward, 4, 0, P::kPike, kFeet, kFront, kFront},
      {"201A", D::kBack, 2, 0, P::kStraight, kHead, kBack, kFront},
      {"202C", D::kBack, 4, 0, P::kTuck, kFeet, kBack, kBack},
      {"205C", D::kBack, 10, 0, P::kTuck, kHead, kBack, kFront},
      {"207B", D::kBack, 14, 0, P::kPike, kHead, kBack, kFront},
      {"305C", D::kReverse, 10, 0, P::kTuck, kHead, kFront, kBack},
      {"307C", D::kReverse, 14, 0, P::kTuck, kHead, kFront, kBack},
      {"403B", D::kInward, 6, 0, P::kPike, kHead, kBack, kFront},
      {"407C", D::kInward, 14, 0, P::kTuck, kHead, kBack, kFront},
      {"409C", D::kInward, 18, 0, P::kTuck, kHead, kBack, kFront},
      {"5132D", D::kForward, 6, 2, P::kFree, kHead, kFront, kBack},
      {"5136D", D::kForward, 6, 6, P::kFree, kHead, kFront, kBack},
      {"5154B", D::kForward, 10, 4, P::kPike, kHead, kFront, kBack},
      {"5211A", D::kBack, 2, 1, P::kStraight, kHead, kBack, kBack},
      {"5235D", D::kBack, 6, 5, P::kFree, kHead, kBack, kBack},
      {"5253B", D::kBack, 10, 3, P::kPike, kHead, kBack, kBack},
      {"5337D", D::kReverse, 6, 7, P::kFree, kHead, kFront, kFront},
      {"5371D", D::kReverse, 14, 1, P::kFree, kHead, kFront, kFront},
      {"5434D", D::kInward, 6, 4, P::kFree, kHead, kBack, kFront},
      {"612B", D::kForward, 4, 0, P::kPike, kHead, kBack, kBack},
      {"614C", D::kForward, 8, 0, P::kTuck, kHead, kBack, kBack},
      {"626C", D::kBack, 12, 0, P::kTuck, kHead, kFront, kFront},
      {"636C", D::kReverse, 12, 0, P::kTuck, kHead, kBack, kBack},
      {"611A", D::kForward, 2, 0, P::kStraight, kFeet, kBack, kFront},
      {"6243D", D::kBack, 8, 3, P::kFree, kHead, kFront, kBack},
  };
  for (const Meaning& m : table) ExpectMeaning(m);
}

TEST(DiveCodeWorldAquatics, FieldsOfTheNamedCodes) {
  const DiveCode d = ParseDiveCode("107B");
  EXPECT_EQ(d.notation, Notation::kWorldAquatics);
  EXPECT_DOUBLE_EQ(d.somersaults(), 3.5);
  EXPECT_DOUBLE_EQ(d.twists(), 0);
  EXPECT_EQ(d.SomersaultSign(), 1);
  EXPECT_FALSE(d.flying);
  EXPECT_FALSE(d.armstand);
  EXPECT_TRUE(d.half_twists_per_somersault.empty());  // the diver's (the designer's) choice
  EXPECT_FALSE(d.direction_assumed);

  EXPECT_TRUE(ParseDiveCode("112B").flying);
  EXPECT_TRUE(ParseDiveCode("6243D").armstand);
  EXPECT_DOUBLE_EQ(ParseDiveCode("6243D").twists(), 1.5);
  EXPECT_DOUBLE_EQ(ParseDiveCode("5154B").somersaults(), 2.5);
  EXPECT_DOUBLE_EQ(ParseDiveCode("5154B").twists(), 2);
  // back and reverse somersault backward: L_B(0) = (0, l, 0) with l < 0
  EXPECT_EQ(ParseDiveCode("205C").SomersaultSign(), -1);
  EXPECT_EQ(ParseDiveCode("305C").SomersaultSign(), -1);
  EXPECT_EQ(ParseDiveCode("403B").SomersaultSign(), 1);
  EXPECT_EQ(ParseDiveCode("626C").SomersaultSign(), -1);
}

TEST(DiveCodeWorldAquatics, Describe) {
  EXPECT_EQ(ParseDiveCode("5154B").Describe(), "forward 2½ somersaults with 2 twists, pike");
  EXPECT_EQ(ParseDiveCode("107B").Describe(), "forward 3½ somersaults, pike");
  EXPECT_EQ(ParseDiveCode("101A").Describe(), "forward dive, straight");
  EXPECT_EQ(ParseDiveCode("202C").Describe(), "back somersault, tuck");
  EXPECT_EQ(ParseDiveCode("112B").Describe(), "flying forward somersault, pike");
  EXPECT_EQ(ParseDiveCode("5211A").Describe(), "back dive with ½ twist, straight");
  EXPECT_EQ(ParseDiveCode("5337D").Describe(), "reverse 1½ somersaults with 3½ twists, free");
  EXPECT_EQ(ParseDiveCode("6243D").Describe(), "armstand back 2 somersaults with 1½ twists, free");
}

// trampoline elements: the quarter somersaults, the half twists in each somersault, the shape
TEST(DiveCodeFig, Elements) {
  const std::vector<Meaning> table = {
      {"40o", D::kBack, 4, 0, P::kTuck, kFeet, kFront, kFront},
      {"41/", D::kForward, 4, 1, P::kStraight, kFeet, kFront, kBack},
      {"42/", D::kBack, 4, 2, P::kStraight, kFeet, kFront, kFront},
      {"43/", D::kForward, 4, 3, P::kStraight, kFeet, kFront, kBack},
      {"800<", D::kBack, 8, 0, P::kPike, kFeet, kFront, kFront},
      {"801<", D::kBack, 8, 1, P::kPike, kFeet, kFront, kBack},
      {"803<", D::kBack, 8, 3, P::kPike, kFeet, kFront, kBack},
      {"811/", D::kForward, 8, 2, P::kStraight, kFeet, kFront, kFront},
      {"822/", D::kBack, 8, 4, P::kStraight, kFeet, kFront, kFront},
      {"12001o", D::kBack, 12, 1, P::kTuck, kFeet, kFront, kBack},
      {"160000o", D::kBack, 16, 0, P::kTuck, kFeet, kFront, kFront},
      {"10o", D::kBack, 1, 0, P::kTuck, Entry::kLying, kFront, kFront},
      {"30o", D::kBack, 3, 0, P::kTuck, Entry::kLying, kFront, kBack},
      {"510<", D::kForward, 5, 1, P::kPike, Entry::kLying, kFront, kBack},
      {"20/", D::kBack, 2, 0, P::kStraight, kHead, kFront, kBack},
      {"9321/", D::kForward, 9, 6, P::kStraight, Entry::kLying, kFront, kFront},
  };
  for (const Meaning& m : table) ExpectMeaning(m);
}

TEST(DiveCodeFig, TwistsPerSomersaultAndConvention) {
  const DiveCode d = ParseDiveCode("822/");
  EXPECT_EQ(d.notation, Notation::kFig);
  EXPECT_EQ(d.half_twists_per_somersault, (std::vector<int>{2, 2}));
  EXPECT_DOUBLE_EQ(d.somersaults(), 2);
  EXPECT_DOUBLE_EQ(d.twists(), 2);
  EXPECT_TRUE(d.direction_assumed);
  EXPECT_EQ(d.SomersaultSign(), -1);
  EXPECT_EQ(ParseDiveCode("803<").half_twists_per_somersault, (std::vector<int>{0, 3}));
  EXPECT_EQ(ParseDiveCode("12001o").half_twists_per_somersault, (std::vector<int>{0, 0, 1}));
  EXPECT_EQ(ParseDiveCode("41/").SomersaultSign(), 1);

  // the options override the convention
  DiveCodeOptions forward;
  forward.fig_direction = Direction::kForward;
  const DiveCode front_double = ParseDiveCode("800<", forward);
  EXPECT_EQ(front_double.direction, Direction::kForward);
  EXPECT_FALSE(front_double.direction_assumed);
  EXPECT_EQ(front_double.SomersaultSign(), 1);
  EXPECT_EQ(front_double.Canonical(), "800<");
  DiveCodeOptions back;
  back.fig_direction = Direction::kBack;
  EXPECT_EQ(ParseDiveCode("41/", back).direction, Direction::kBack);
  // World Aquatics numbers name their direction; the FIG option leaves them alone
  EXPECT_EQ(ParseDiveCode("107B", back).direction, Direction::kForward);
}

TEST(DiveCodeFig, DescribeWithNames) {
  EXPECT_EQ(ParseDiveCode("41/").Describe(), "forward somersault with ½ twist, straight: barani");
  EXPECT_EQ(ParseDiveCode("42/").Describe(), "back somersault with 1 twist, straight: full");
  EXPECT_EQ(ParseDiveCode("43/").Describe(), "forward somersault with 1½ twists, straight: rudi");
  EXPECT_EQ(ParseDiveCode("45/").Describe(), "forward somersault with 2½ twists, straight: randy");
  EXPECT_EQ(ParseDiveCode("47/").Describe(), "forward somersault with 3½ twists, straight: adolph");
  EXPECT_EQ(ParseDiveCode("822/").Describe(),
            "back 2 somersaults with 2 twists (1 + 1), straight: full in full out");
  EXPECT_EQ(ParseDiveCode("803<").Describe(),
            "back 2 somersaults with 1½ twists (0 + 1½), pike: rudi out");
  EXPECT_EQ(ParseDiveCode("801<").Describe(),
            "back 2 somersaults with ½ twist (0 + ½), pike: half out");
  EXPECT_EQ(ParseDiveCode("810<").Describe(),
            "forward 2 somersaults with ½ twist (½ + 0), pike: barani in");
  EXPECT_EQ(ParseDiveCode("811/").Describe(),
            "forward 2 somersaults with 1 twist (½ + ½), straight: half in half out");
  EXPECT_EQ(ParseDiveCode("821<").Describe(),
            "back 2 somersaults with 1½ twists (1 + ½), pike: full in half out");
  EXPECT_EQ(ParseDiveCode("800<").Describe(), "back 2 somersaults, pike: double back");
  EXPECT_EQ(ParseDiveCode("12001o").Describe(),
            "back 3 somersaults with ½ twist (0 + 0 + ½), tuck: half out triffis");
  EXPECT_EQ(ParseDiveCode("12000o").Describe(), "back 3 somersaults, tuck: triple back");
  EXPECT_EQ(ParseDiveCode("30o").Describe(), "back ¾ somersault, tuck");
  EXPECT_EQ(ParseDiveCode("510<").Describe(), "forward 1¼ somersaults with ½ twist (½ + 0), pike");
  // a name belongs to its direction: a barani done backward is not a barani
  DiveCodeOptions back;
  back.fig_direction = Direction::kBack;
  EXPECT_EQ(ParseDiveCode("41/", back).Describe(), "back somersault with ½ twist, straight");
}

// the same motion in both notations: the World Aquatics number and the FIG code agree on
// every field of the motion (direction, rotation, twist, how it ends)
TEST(DiveCode, BothNotationsOfOneMotionAgree) {
  struct Pair {
    const char* world_aquatics;
    const char* fig;
    std::optional<Direction> fig_direction;
  };
  const std::vector<Pair> pairs = {
      {"5121A", "41/", std::nullopt},         // forward somersault with ½ twist: barani
      {"5122A", "42/", Direction::kForward},  // forward somersault with 1 twist
      {"5221A", "41/", Direction::kBack},     // back somersault with ½ twist
      {"5222A", "42/", std::nullopt},         // back somersault with 1 twist: full
      {"5223A", "43/", Direction::kBack},     // back somersault with 1½ twists
      {"5126A", "46/", Direction::kForward},  // forward somersault with 3 twists
      {"204B", "800<", std::nullopt},         // back double somersault: double back
      {"104C", "800o", Direction::kForward},  // forward double somersault
      {"206C", "12000o", std::nullopt},       // triple back
      {"5244A", "822/", std::nullopt},        // back double with 2 twists: full in full out
  };
  for (const Pair& p : pairs) {
    SCOPED_TRACE(std::string(p.world_aquatics) + " vs " + p.fig);
    DiveCodeOptions options;
    options.fig_direction = p.fig_direction;
    const DiveCode a = ParseDiveCode(p.world_aquatics);
    const DiveCode b = ParseDiveCode(p.fig, options);
    EXPECT_EQ(a.notation, Notation::kWorldAquatics);
    EXPECT_EQ(b.notation, Notation::kFig);
    EXPECT_EQ(a.direction, b.direction);
    EXPECT_EQ(a.SomersaultSign(), b.SomersaultSign());
    EXPECT_EQ(a.quarter_somersaults, b.quarter_somersaults);
    EXPECT_EQ(a.half_twists, b.half_twists);
    EXPECT_EQ(a.position, b.position);
    EXPECT_EQ(a.entry, b.entry);
    // diving's front is the water, the trampoline's the take-off facing: compare the turn
    EXPECT_EQ(a.takeoff_facing == a.entry_facing, b.takeoff_facing == b.entry_facing);
  }
}

// every valid code of both notations reads back to its own text, and from its fields
TEST(DiveCode, RoundTripOverAllShortCodes) {
  int valid = 0;
  const std::string letters = "ABCD/<o";
  for (int number = 0; number < 100000; ++number) {
    for (int width = 2; width <= 5; ++width) {
      std::string digits = std::to_string(number);
      if (static_cast<int>(digits.size()) > width) continue;
      digits = std::string(width - digits.size(), '0') + digits;
      for (char letter : letters) {
        const std::string code = digits + letter;
        DiveCode d;
        try {
          d = ParseDiveCode(code);
        } catch (const DiveCodeError&) {
          continue;
        }
        ++valid;
        ASSERT_EQ(d.Canonical(), code);
        ASSERT_EQ(d.text, code);
        if (d.notation == Notation::kWorldAquatics) {
          ASSERT_EQ(d.quarter_somersaults % 2, 0);
        }
        ASSERT_EQ(d.SomersaultSign() * d.SomersaultSign(), 1);
        ASSERT_FALSE(d.Describe().empty());
      }
    }
  }
  // counted from the rules instead. World Aquatics: groups 1-4 with 9 half somersaults in A, B,
  // C (4 x 27) and flying with 2-9 in B, C (4 x 16); group 5: 4 directions x 9 x 9 in A-D;
  // group 6: 3 directions x 9 in A-C, and x 9 twists in A-D. FIG, 3 shapes: 1-4 quarters with
  // 1 twist digit (4 x 10), 5-8 with 2 (4 x 100), 9 with 3 (1000), and in 5 digits 10-12
  // quarters with 3 (3 x 1000).
  const int world_aquatics = 4 * 27 + 4 * 16 + 4 * 9 * 9 * 4 + 3 * 9 * 3 + 3 * 9 * 9 * 4;
  const int fig = 3 * (4 * 10 + 4 * 100 + 1000 + 3 * 1000);
  EXPECT_EQ(valid, world_aquatics + fig);
}

// the message of a refused code: its index and words in it
struct Refused {
  const char* code;
  int index;
  std::vector<const char*> words;
  std::vector<const char*> absent = {};  ///< words the message must not have
};

void ExpectRefused(const Refused& r, const DiveCodeOptions& options = {}) {
  SCOPED_TRACE(r.code);
  try {
    ParseDiveCode(r.code, options);
    ADD_FAILURE() << "accepted";
  } catch (const DiveCodeError& e) {
    EXPECT_EQ(e.index(), r.index) << e.what();
    for (const char* w : r.words)
      EXPECT_NE(std::string(e.what()).find(w), std::string::npos) << e.what() << "\nlacks: " << w;
    for (const char* w : r.absent)
      EXPECT_EQ(std::string(e.what()).find(w), std::string::npos) << e.what() << "\nhas: " << w;
  }
}

TEST(DiveCodeErrors, Malformed) {
  const std::vector<Refused> table = {
      {"", -1, {"empty dive code", "107B", "41/"}},
      {"1234567890123456789012345678901234B", -1, {"too long: 35 bytes", "at most 32"}},
      {"5X36D",
       1,
       {"5X36D: the second character must be the direction, 1 forward, 2 back, 3 reverse or 4 "
        "inward; got 'X'"}},
      {"7036B", 0, {"the first character must be the group", "got '7'"}},
      {"X07B", 0, {"the first character must be the group", "got 'X'"}},
      {"0036B", 0, {"got '0'"}},
      {"403", -1, {"403: the position is missing", "did you mean 403A, 403B or 403C?"}},
      {"5132", -1, {"did you mean 5132A, 5132B, 5132C or 5132D?"}},
      {"41", -1, {"did you mean 41/, 41< or 41o?"}},
      {"107b", 3, {"the last character must be the position", "got 'b'", "did you mean 107B?"}},
      {"5253 B", 4, {"'5253 B': the fifth character is a space", "did you mean 5253B?"}},
      {" 107B", 0, {"the first character is a space", "did you mean 107B?"}},
      {"107B\xC3\xA9", 4, {"'107B\\xC3\\xA9': the fifth character is byte 0xC3", "ASCII"}},
      {"\xE2\x80\x8B"
       "107B",
       0,
       {"byte 0xE2"}},
      {"107E", 3, {"the last character must be the position, A-D (World Aquatics) or / < o"}},
      {"107", -1, {"the position is missing"}},
      {"1070B", -1, {"group 1 (forward) has 3 digits", "got 4 characters"}},
      {"1032B", -1, {"a twisting dive is group 5: 5132B"}},
      {"513B", -1, {"a twisting dive (group 5) has 4 digits", "got 3 characters"}},
      {"62B", -1, {"an armstand dive (group 6) has 3 digits"}},
      {"127B", 1, {"the second character must be 0, or 1 for a flying dive; got '2'"}},
      {"100A", 2, {"the third character must be the half somersaults, 1 to 9 (0 would be no"}},
      {"5130B",
       3,
       {"the fourth character must be the half twists", "without twist the dive is 103B"}},
      {"5536D", 1, {"got '5'"}},
      {"5036D", 1, {"got '0'"}},
      {"642B", 1, {"no inward armstand dives"}},
      {"600A", 1, {"without rotation is no somersault"}},
      {"107D", 3, {"D (free) is for twisting dives only"}},
      {"614D", 3, {"D (free) is for twisting dives only"}},
      {"111B", 2, {"a flying dive has at least 2 half somersaults"}},
      {"113A", 3, {"a flying dive is B pike or C tuck"}},
      {"10X3B", -1, {"has 3 digits"}},
      {"5x36D", 1, {"got 'x'"}},
      // FIG
      {"1200o",
       -1,
       {"1 quarter somersault takes 1 digit; got 3",
        "read as 12 quarter somersaults, 3 would be needed and 2 follow"}},
      {"12345678/", -1, {"12 quarter somersaults take 3 digits; got 6"}},
      {"8223/", -1, {"8 quarter somersaults take 2 digits; got 3"}, {"read as"}},
      {"123456789", -1, {"the position is missing"}},
      {"8/", -1, {"a FIG code has the quarter somersaults", "got 1 digit"}},
      {"/", -1, {"got no digits"}},
      {"01/", 0, {"0 quarter somersaults is a jump"}},
      {"080000o", 0, {"the quarter somersaults are the first two, 10 or more; got '08'"}},
      {"8x2/", 1, {"the second character must be a digit", "got 'x'"}},
      {"800O",
       3,
       {"the last character must be the shape, / straight, < pike or o tuck; got 'O'",
        "did you mean 800o?"}},
      {"8000", -1, {"the position is missing", "did you mean 800o?"}},
      {"822S", 3, {"did you mean 822/?"}},
      {"822P", 3, {"did you mean 822<?"}},
      {"822T", 3, {"did you mean 822o?"}},
      {"8 22/", 1, {"did you mean 822/?"}},
  };
  for (const Refused& r : table) ExpectRefused(r);
}

TEST(DiveCodeErrors, ForcedNotationAndOptions) {
  DiveCodeOptions world_aquatics;
  world_aquatics.notation = Notation::kWorldAquatics;
  ExpectRefused({"822/", 0, {"the first character must be the group"}}, world_aquatics);
  ExpectRefused({"107/", 3, {"the last character must be the position, A straight"}},
                world_aquatics);
  DiveCodeOptions fig;
  fig.notation = Notation::kFig;
  ExpectRefused({"107B", 3, {"the last character must be the shape"}}, fig);

  DiveCodeOptions reverse;
  reverse.fig_direction = Direction::kReverse;
  std::string why;
  EXPECT_FALSE(reverse.IsValid(&why));
  EXPECT_NE(why.find("fig_direction must be forward or back; got reverse"), std::string::npos);
  ExpectRefused({"41/", -1, {"fig_direction must be forward or back"}}, reverse);
  EXPECT_TRUE(DiveCodeOptions{}.IsValid(&why));
}

// junk of every byte in every place is refused with an index inside the code, never accepted
// as something else and never read past its end
TEST(DiveCodeErrors, EveryByteInEveryPlace) {
  const std::vector<std::string> bases = {"5253B", "822/", "107B", "12001o"};
  for (const std::string& base : bases) {
    for (size_t place = 0; place < base.size(); ++place) {
      for (int byte = 0; byte < 256; ++byte) {
        std::string code = base;
        code[place] = static_cast<char>(byte);
        try {
          const DiveCode d = ParseDiveCode(code);
          ASSERT_EQ(d.Canonical(), code);
        } catch (const DiveCodeError& e) {
          ASSERT_GE(e.index(), -1);
          ASSERT_LT(e.index(), static_cast<int>(code.size()));
          ASSERT_GT(std::string(e.what()).size(), 10u);
        }
      }
    }
  }
}

// The ordinals of the messages: 11th, 12th, 13th (and 111th ..) take "th" whatever their last
// digit; every other number takes its last digit's suffix.
TEST(DiveCodeMessages, Ordinal) {
  EXPECT_EQ(Ordinal(1), "1st");
  EXPECT_EQ(Ordinal(2), "2nd");
  EXPECT_EQ(Ordinal(3), "3rd");
  EXPECT_EQ(Ordinal(4), "4th");
  EXPECT_EQ(Ordinal(11), "11th");
  EXPECT_EQ(Ordinal(12), "12th");
  EXPECT_EQ(Ordinal(13), "13th");
  EXPECT_EQ(Ordinal(21), "21st");
  EXPECT_EQ(Ordinal(22), "22nd");
  EXPECT_EQ(Ordinal(112), "112th");
  EXPECT_EQ(Ordinal(123), "123rd");
}

}  // namespace
}  // namespace salto::design
