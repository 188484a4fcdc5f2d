// The dive codes of the two sports salto designs for, parsed into what they mean: the World
// Aquatics dive numbers of springboard and platform diving (107B, 5253B, 6243D) and the FIG
// numerical notation of trampoline elements (41/, 822/, 12001o). docs/dive-codes.md gives the
// digit tables, the sources, and every convention decided here.
//
// A DiveCode says how many somersaults and twists a code names, in which direction the body
// somersaults (the sign of the take-off angular momentum along body y in the designer's frames,
// designer.hpp: L_B(0) = (0, l, 0) with l > 0 is a forward somersault), in which position, and
// how the body ends: feet or head first, facing which way. ParseDiveCode throws DiveCodeError
// with a message that names the wrong character and what it should be.
#pragma once

#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace salto::design {

/// Which rules a code follows.
enum class Notation {
  kWorldAquatics,  ///< diving: 3 or 4 digits and a position letter A-D (formerly FINA)
  kFig,            ///< trampoline (Fédération Internationale de Gymnastique): digits and / < o
};

/// The direction of the dive. World Aquatics names four (its groups 1-4, and the second digit
/// of groups 5 and 6); FIG numbers name none, and salto gives them kForward or kBack.
enum class Direction {
  kForward,  ///< somersaulting forward (L_B . y > 0); diving: facing the water at take-off
  kBack,     ///< somersaulting backward (L_B . y < 0); diving: back to the water
  kReverse,  ///< diving: facing the water, somersaulting backward (L_B . y < 0)
  kInward,   ///< diving: back to the water, somersaulting forward (L_B . y > 0)
};

/// The body position of the somersault.
enum class Position {
  kStraight,  ///< World Aquatics A, FIG /
  kPike,      ///< World Aquatics B, FIG <
  kTuck,      ///< World Aquatics C, FIG o
  kFree,      ///< World Aquatics D: any combination, twisting dives only
};

/// How the body ends the code's rotation, from an upright take-off (from a handstand for an
/// armstand dive).
enum class Entry {
  kFeetFirst,  ///< upright: a whole number of somersaults (from a handstand: an odd number of
               ///< half somersaults)
  kHeadFirst,  ///< inverted: an odd number of half somersaults (from a handstand: even)
  kLying,      ///< horizontal, on the back or the front: FIG codes with an odd quarter count
};

/// Which way the chest faces, horizontally. Diving: kFront is towards the water, away from the
/// board or platform. Trampoline: kFront is the way the gymnast faces at take-off.
enum class Facing {
  kFront,  ///< diving: towards the water; trampoline: the way the gymnast faced at take-off
  kBack,   ///< the other way; diving: towards the board or platform
};

/// What a dive code means. Counts are exact integers; somersaults() and twists() give turns.
struct DiveCode {
  Notation notation = Notation::kWorldAquatics;  ///< the notation the code was read in
  std::string text;  ///< the code as given (a valid code is its own canonical form)
  /// The direction: World Aquatics from the code; FIG kForward or kBack, from
  /// DiveCodeOptions::fig_direction or else salto's convention (direction_assumed).
  Direction direction = Direction::kForward;
  /// True for a FIG code whose direction came from salto's convention (an odd number of half
  /// twists in the first somersault: forward, otherwise back) rather than from the options.
  bool direction_assumed = false;
  /// Quarter somersaults, >= 1: World Aquatics 2 x its half-somersault digit; FIG its first
  /// one or two digits.
  int quarter_somersaults = 0;
  int half_twists = 0;  ///< total half twists (180 degrees each about the long axis), >= 0
  /// FIG only: the half twists in each somersault, first to last, one per started somersault
  /// (822/: {2, 2}). Empty for World Aquatics, whose numbers leave the distribution to the
  /// diver (for salto: to the designer).
  std::vector<int> half_twists_per_somersault;
  Position position = Position::kStraight;  ///< from the letter (A-D) or the symbol (/ < o)
  bool armstand = false;  ///< World Aquatics group 6: the take-off is from a handstand
  bool flying = false;    ///< World Aquatics second digit 1: the first half somersault straight
  Facing takeoff_facing = Facing::kFront;  ///< FIG: kFront by definition
  Facing entry_facing = Facing::kFront;    ///< see docs/dive-codes.md, "How the dive ends"
  /// How the body ends: from the quarter somersaults (odd: kLying) and, for World Aquatics,
  /// armstand (docs/dive-codes.md, "How the dive ends").
  Entry entry = Entry::kFeetFirst;

  /// Somersaults in turns (quarter_somersaults / 4).
  double somersaults() const { return quarter_somersaults / 4.0; }
  /// Twists in turns (half_twists / 2).
  double twists() const { return half_twists / 2.0; }
  /// +1 when the body somersaults forward (forward, inward: L_B(0) = (0, l, 0) with l > 0 in
  /// the designer's frames), -1 when it somersaults backward (back, reverse: l < 0).
  int SomersaultSign() const;
  /// The code written from the fields: digits and position letter (World Aquatics) or symbol
  /// (FIG). Equals `text` for every parsed code.
  std::string Canonical() const;
  /// The dive in words, with the common trampoline name where there is one: "forward 2½
  /// somersaults with 2 twists, pike", "back 2 somersaults with 2 twists (1 + 1), straight: full
  /// in full out". UTF-8 (½, ¼, ¾).
  std::string Describe() const;
};

/// How to read a code.
struct DiveCodeOptions {
  /// The notation; empty: from the last character (A-D World Aquatics, / < o FIG).
  std::optional<Notation> notation;
  /// FIG codes only: the direction, kForward or kBack. Empty: salto's convention (see
  /// DiveCode::direction_assumed). Ignored for World Aquatics numbers, which name theirs.
  std::optional<Direction> fig_direction;

  /// True when the options are in range; otherwise false with a reason in *error.
  bool IsValid(std::string* error) const;
};

/// A code that is not a valid dive code, or invalid options. what() begins with the code (in
/// quotes, with `\xNN` escapes, when it has spaces or bytes that are not printable ASCII), names
/// the wrong character and what it should be, and ends with "; did you mean X?" when a
/// near form (without spaces, with the letter upper case, with the FIG symbol) is valid.
class DiveCodeError : public std::invalid_argument {
 public:
  /// An error at byte `index` of the code (0-based; -1 for the code as a whole or the options)
  /// with the message `what`.
  DiveCodeError(int index, const std::string& what) : std::invalid_argument(what), index_(index) {}
  /// 0-based byte index of the character the message names, or -1 for the code as a whole.
  int index() const { return index_; }

 private:
  int index_;
};

/// The longest code read, in bytes: more is refused before the characters are looked at.
inline constexpr int kMaxDiveCodeLength = 32;

/// Parses a World Aquatics dive number or a FIG trampoline code. Throws DiveCodeError.
DiveCode ParseDiveCode(std::string_view code, const DiveCodeOptions& options = {});

/// Lower-case English names for messages: "forward", "back", "reverse", "inward".
std::string_view DirectionName(Direction direction);
/// "straight", "pike", "tuck", "free".
std::string_view PositionName(Position position);
/// k >= 1 as an English ordinal numeral for messages: "1st", "2nd", "3rd", "4th", "11th",
/// "12th", "13th", "21st", ... (the somersault a code's twist lies in, a technique's place in a
/// list).
std::string Ordinal(int k);

}  // namespace salto::design
