// World Aquatics dive numbers and FIG trampoline codes: a strict reader that names the first
// wrong character, and a second pass that looks for the near form the writer probably meant.
#include "salto/design/dive_code.hpp"

#include <fmt/format.h>

#include <array>

namespace salto::design {
namespace {

// a code the strict reader refuses: the character it names (-1: the whole code) and why
struct Failure {
  int index = -1;
  std::string reason;
};

bool IsDigit(char c) { return c >= '0' && c <= '9'; }
bool IsVisibleAscii(char c) {
  const auto u = static_cast<unsigned char>(c);
  return u >= 0x21 && u <= 0x7e;
}
bool IsWorldAquaticsLetter(char c) { return c >= 'A' && c <= 'D'; }
bool IsFigSymbol(char c) { return c == '/' || c == '<' || c == 'o'; }

// the code as a message shows it: bare when it is visible ASCII, else quoted with \xNN escapes
std::string Shown(std::string_view code) {
  bool bare = !code.empty();
  for (char c : code) bare = bare && IsVisibleAscii(c) && c != '\'';
  if (bare) return std::string(code);
  std::string out = "'";
  for (char c : code) {
    const auto u = static_cast<unsigned char>(c);
    if (u >= 0x20 && u <= 0x7e && c != '\'' && c != '\\') {
      out += c;
    } else {
      out += fmt::format("\\x{:02X}", u);
    }
  }
  return out + "'";
}

// one character as a message names it
std::string Got(char c) {
  if (IsVisibleAscii(c)) return fmt::format("'{}'", c);
  if (c == ' ') return "a space";
  if (c == '\t') return "a tab";
  return fmt::format("byte 0x{:02X}", static_cast<unsigned char>(c));
}

// "first" .. "fifth", then "6th", "21st", ...: index is 0-based
std::string CharacterOrdinal(int index) {
  static constexpr std::array<const char*, 5> kWords = {"first", "second", "third", "fourth",
                                                        "fifth"};
  if (index < static_cast<int>(kWords.size())) return kWords[index];
  return Ordinal(index + 1);
}

std::string Plural(int n, const char* word) {
  return fmt::format("{} {}{}", n, word, n == 1 ? "" : "s");
}

Facing Opposite(Facing f) { return f == Facing::kFront ? Facing::kBack : Facing::kFront; }

// salto's FIG convention: an odd number of half twists in the first somersault makes a forward
// element (barani, rudi, barani in), otherwise a backward one (full, full in, double back)
Direction FigConventionDirection(const std::vector<int>& per_somersault) {
  return per_somersault.front() % 2 == 1 ? Direction::kForward : Direction::kBack;
}

// the facings and the entry of a parsed code (docs/dive-codes.md, "How the dive ends")
void SetEnd(DiveCode* d) {
  if (d->notation == Notation::kFig) {
    d->takeoff_facing = Facing::kFront;
  } else if (!d->armstand) {
    const bool facing_water =
        d->direction == Direction::kForward || d->direction == Direction::kReverse;
    d->takeoff_facing = facing_water ? Facing::kFront : Facing::kBack;
  } else {
    // inverted on the hands, a backward somersault moves the feet towards the chest: the
    // diver falls away from the platform facing the water in an armstand back, with the back
    // to the water in an armstand forward or reverse (the reverse cuts through towards it)
    d->takeoff_facing = d->direction == Direction::kBack ? Facing::kFront : Facing::kBack;
  }
  // each half somersault and each half twist turns the chest to the other side
  const int flips = d->quarter_somersaults / 2 + d->half_twists;
  d->entry_facing = flips % 2 == 0 ? d->takeoff_facing : Opposite(d->takeoff_facing);
  const int q = d->quarter_somersaults;
  if (q % 2 == 1) {
    d->entry = Entry::kLying;
  } else {
    const bool inverted = (q / 2) % 2 == 1;
    d->entry = inverted != d->armstand ? Entry::kHeadFirst : Entry::kFeetFirst;
  }
}

// the World Aquatics groups
constexpr const char* kGroupRole =
    "the group, 1 forward, 2 back, 3 reverse, 4 inward, 5 twisting or 6 armstand";
constexpr const char* kPositionRole =
    "the position, A straight, B pike, C tuck or D free (upper case)";

std::optional<Failure> ReadWorldAquatics(std::string_view code, DiveCode* d) {
  const int n = static_cast<int>(code.size());
  const int digits = n - 1;
  if (!IsDigit(code[0]) || code[0] < '1' || code[0] > '6')
    return Failure{0,
                   fmt::format("the first character must be {}; got {}", kGroupRole, Got(code[0]))};
  const int group = code[0] - '0';
  if (group <= 4 && digits != 3) {
    std::string reason = fmt::format(
        "a dive of group {} ({}) has 3 digits, the group, 0 or 1 (flying) and the half "
        "somersaults, then the position; got {} before the position",
        group, DirectionName(static_cast<Direction>(group - 1)), Plural(digits, "character"));
    if (digits == 4 && code[1] == '0' && code[2] >= '1' && code[2] <= '9' && code[3] >= '1' &&
        code[3] <= '9')
      reason += fmt::format("; a twisting dive is group 5: 5{}{}{}{}", code[0], code[2], code[3],
                            code[4]);
    return Failure{-1, reason};
  }
  if (group == 5 && digits != 4)
    return Failure{-1, fmt::format("a twisting dive (group 5) has 4 digits, 5, the direction, the "
                                   "half somersaults and the half twists, then the position; "
                                   "got {} before the position",
                                   Plural(digits, "character"))};
  if (group == 6 && digits != 3 && digits != 4)
    return Failure{-1, fmt::format("an armstand dive (group 6) has 3 digits, 6, the direction and "
                                   "the half somersaults, or 4 with the half twists, then the "
                                   "position; got {} before the position",
                                   Plural(digits, "character"))};

  // the digits, left to right
  const char c1 = code[1];
  if (group <= 4 && c1 != '0' && c1 != '1')
    return Failure{
        1, fmt::format("the second character must be 0, or 1 for a flying dive; got {}", Got(c1))};
  if (group == 5 && (c1 < '1' || c1 > '4'))
    return Failure{1, fmt::format("the second character must be the direction, 1 forward, 2 back, "
                                  "3 reverse or 4 inward; got {}",
                                  Got(c1))};
  if (group == 6 && c1 == '4')
    return Failure{1,
                   "the second character must be the direction, 1 forward, 2 back or 3 reverse; "
                   "got '4': the rules list no inward armstand dives"};
  if (group == 6 && c1 == '0')
    return Failure{1,
                   "the second character must be the direction, 1 forward, 2 back or 3 reverse; "
                   "got '0': an armstand dive without rotation is no somersault, and salto reads "
                   "somersaulting dives only"};
  if (group == 6 && (c1 < '1' || c1 > '3'))
    return Failure{1, fmt::format("the second character must be the direction, 1 forward, 2 back "
                                  "or 3 reverse; got {}",
                                  Got(c1))};
  const char c2 = code[2];
  if (!IsDigit(c2) || c2 == '0')
    return Failure{2, fmt::format("the third character must be the half somersaults, 1 to 9{}; "
                                  "got {}",
                                  c2 == '0' ? " (0 would be no somersault)" : "", Got(c2))};
  if (digits == 4 && (!IsDigit(code[3]) || code[3] == '0')) {
    std::string why =
        fmt::format("the fourth character must be the half twists, 1 to 9; got {}", Got(code[3]));
    if (code[3] == '0' && group == 5)
      why += fmt::format(": without twist the dive is {}0{}{}", code[1], code[2], code[4]);
    return Failure{3, why};
  }
  const char letter = code[n - 1];
  if (!IsWorldAquaticsLetter(letter))
    return Failure{
        n - 1, fmt::format("the last character must be {}; got {}", kPositionRole, Got(letter))};

  d->notation = Notation::kWorldAquatics;
  d->armstand = group == 6;
  d->flying = group <= 4 && c1 == '1';
  d->direction = static_cast<Direction>((group <= 4 ? group : c1 - '0') - 1);
  d->quarter_somersaults = 2 * (c2 - '0');
  d->half_twists = digits == 4 ? code[3] - '0' : 0;
  d->position = static_cast<Position>(letter - 'A');

  // what the digits allow together
  if (d->position == Position::kFree && d->half_twists == 0)
    return Failure{n - 1,
                   "D (free) is for twisting dives only; a dive without twist is A straight, B "
                   "pike or C tuck"};
  if (d->flying && c2 == '1')
    return Failure{2,
                   "a flying dive has at least 2 half somersaults (the first half straight, then "
                   "the pike or tuck); got '1'"};
  if (d->flying && d->position != Position::kPike && d->position != Position::kTuck)
    return Failure{n - 1, fmt::format("a flying dive is B pike or C tuck after its straight first "
                                      "half somersault; got {}",
                                      Got(letter))};
  return std::nullopt;
}

// the twist digits a FIG code of q quarter somersaults has: one per somersault started
int FigTwistDigits(int q) { return (q + 3) / 4; }

std::optional<Failure> ReadFig(std::string_view code, const DiveCodeOptions& options, DiveCode* d) {
  const int n = static_cast<int>(code.size());
  for (int i = 0; i + 1 < n; ++i) {
    if (!IsDigit(code[i]))
      return Failure{i, fmt::format("the {} character must be a digit (the quarter somersaults, "
                                    "then the half twists in each somersault); got {}",
                                    CharacterOrdinal(i), Got(code[i]))};
  }
  const char symbol = code[n - 1];
  if (!IsFigSymbol(symbol))
    return Failure{n - 1, fmt::format("the last character must be the shape, / straight, < pike "
                                      "or o tuck; got {}",
                                      Got(symbol))};
  const int digits = n - 1;
  if (digits < 2)
    return Failure{-1, fmt::format("a FIG code has the quarter somersaults, one digit of half "
                                   "twists per somersault and the shape; got {}",
                                   digits == 0 ? "no digits" : "1 digit")};
  // the quarter count has 1 digit when the code has at most 4 (9 quarters take 3 twist digits),
  // 2 digits otherwise (10 quarters take 3): the two readings never fit the same length
  const int q_digits = digits <= 4 ? 1 : 2;
  if (q_digits == 2 && code[0] == '0')
    return Failure{0, fmt::format("with {} digits the quarter somersaults are the first two, 10 "
                                  "or more; got '0{}'",
                                  digits, code[1])};
  const int q = q_digits == 1 ? code[0] - '0' : 10 * (code[0] - '0') + (code[1] - '0');
  if (q == 0)
    return Failure{0,
                   "0 quarter somersaults is a jump, not a somersault; salto reads somersaulting "
                   "elements only"};
  const int have = digits - q_digits;
  if (have != FigTwistDigits(q)) {
    std::string reason = fmt::format(
        "after the quarter somersaults come the half twists, one digit per somersault started: {} "
        "{} {}; got {}",
        Plural(q, "quarter somersault"), q == 1 ? "takes" : "take",
        Plural(FigTwistDigits(q), "digit"), have);
    // a two-digit count of 3 to 5 somersaults read as one digit: show what was probably meant
    const int two_digit_q = 10 * (code[0] - '0') + (code[1] - '0');
    if (q_digits == 1 && digits >= 3 && two_digit_q >= 10 && two_digit_q <= 20)
      reason += fmt::format(" (read as {} quarter somersaults, {} would be needed and {} follow)",
                            two_digit_q, FigTwistDigits(two_digit_q), digits - 2);
    return Failure{-1, reason};
  }

  d->notation = Notation::kFig;
  d->quarter_somersaults = q;
  d->half_twists_per_somersault.clear();
  d->half_twists = 0;
  for (int i = q_digits; i < digits; ++i) {
    d->half_twists_per_somersault.push_back(code[i] - '0');
    d->half_twists += code[i] - '0';
  }
  d->position = symbol == '/'   ? Position::kStraight
                : symbol == '<' ? Position::kPike
                                : Position::kTuck;
  d->direction_assumed = !options.fig_direction.has_value();
  d->direction =
      options.fig_direction.value_or(FigConventionDirection(d->half_twists_per_somersault));
  return std::nullopt;
}

// the strict reader: nullopt and *d filled, or why not
std::optional<Failure> Read(std::string_view code, const DiveCodeOptions& options, DiveCode* d) {
  if (code.empty())
    return Failure{-1,
                   "empty dive code: expected a World Aquatics number such as 107B or 5253B, or "
                   "a FIG code such as 41/ or 822/"};
  const int n = static_cast<int>(code.size());
  if (n > kMaxDiveCodeLength)
    return Failure{-1, fmt::format("too long: {} bytes; a dive code has at most {} (World "
                                   "Aquatics numbers have 4 or 5, FIG codes of up to 4 "
                                   "somersaults at most 7)",
                                   n, kMaxDiveCodeLength)};
  for (int i = 0; i < n; ++i) {
    if (code[i] == ' ' || code[i] == '\t')
      return Failure{i, fmt::format("the {} character is {}; dive codes have none",
                                    CharacterOrdinal(i), Got(code[i]))};
    if (!IsVisibleAscii(code[i]))
      return Failure{i, fmt::format("the {} character is {}: dive codes are ASCII digits, a "
                                    "letter A-D or one of / < o",
                                    CharacterOrdinal(i), Got(code[i]))};
  }
  const char last = code[n - 1];
  if (IsDigit(last))
    return Failure{-1,
                   "the position is missing at the end: A straight, B pike, C tuck or D free "
                   "for a World Aquatics number, / straight, < pike or o tuck for a FIG code"};
  Notation notation;
  if (options.notation) {
    notation = *options.notation;
  } else if (IsWorldAquaticsLetter(last) || (last >= 'a' && last <= 'd')) {
    notation = Notation::kWorldAquatics;
  } else if (IsFigSymbol(last) || last == 'O' || last == 'S' || last == 'P' || last == 'T') {
    notation = Notation::kFig;
  } else {
    return Failure{n - 1, fmt::format("the last character must be the position, A-D (World "
                                      "Aquatics) or / < o (FIG); got {}",
                                      Got(last))};
  }
  *d = DiveCode{};
  d->text = std::string(code);
  const std::optional<Failure> failure =
      notation == Notation::kWorldAquatics ? ReadWorldAquatics(code, d) : ReadFig(code, options, d);
  if (failure) return failure;
  SetEnd(d);
  return std::nullopt;
}

// near forms of a refused code, most likely first: without blanks, with the position letter
// upper case or the FIG symbol for a look-alike
std::vector<std::string> NearForms(std::string_view code) {
  std::string bare;
  for (char c : code) {
    if (c != ' ' && c != '\t') bare += c;
  }
  std::vector<std::string> forms;
  if (bare != code) forms.push_back(bare);
  if (!bare.empty()) {
    std::string fixed = bare;
    char& last = fixed.back();
    if (last >= 'a' && last <= 'd') last = static_cast<char>(last - 'a' + 'A');
    if (last == 'O' || last == '0' || last == 'T') last = 'o';
    if (last == 'S') last = '/';
    if (last == 'P') last = '<';
    if (fixed != bare) forms.push_back(fixed);
  }
  return forms;
}

// completions of a code that lacks its position: "403A, 403B or 403C"
std::string Completions(std::string_view code, const DiveCodeOptions& options) {
  std::vector<std::string> valid;
  DiveCode scratch;
  for (char c : std::string_view("ABCD/<o")) {
    std::string candidate = std::string(code) + c;
    if (!Read(candidate, options, &scratch)) valid.push_back(candidate);
  }
  std::string out;
  for (size_t i = 0; i < valid.size(); ++i) {
    if (i > 0) out += i + 1 == valid.size() ? " or " : ", ";
    out += valid[i];
  }
  return out;
}

// the quarter turns as a number of turns: "¾", "1", "2½"
std::string Turns(int quarters) {
  static constexpr std::array<const char*, 4> kFractions = {"", "¼", "½", "¾"};
  const int whole = quarters / 4;
  if (whole == 0) return kFractions[quarters % 4];
  return fmt::format("{}{}", whole, kFractions[quarters % 4]);
}

// "½ twist", "1 twist", "1½ twists"
std::string TwistPhrase(int half_twists) {
  return Turns(2 * half_twists) + (half_twists <= 2 ? " twist" : " twists");
}

// half twists up to which the trampoline names go (adolph: 3½ twists)
constexpr int kNamedTwists = 8;

// the trampoline name of a twist within a multiple somersault: 801< is a "half out"
std::string_view TwistPart(int half_twists) {
  static constexpr std::array<std::string_view, kNamedTwists> kParts = {
      "", "half", "full", "rudi", "double full", "randy", "triple full", "adolph"};
  return kParts[half_twists];
}

// "full in full out", "half out", "barani in": the first and last somersault of a multiple
std::string InOutName(int in, int out) {
  if (in == 0) return fmt::format("{} out", TwistPart(out));
  if (out == 0) return in == 1 ? "barani in" : fmt::format("{} in", TwistPart(in));
  return fmt::format("{} in {} out", TwistPart(in), TwistPart(out));
}

// the common name of a FIG element in its conventional direction, or empty
std::string FigName(const DiveCode& d) {
  const std::vector<int>& t = d.half_twists_per_somersault;
  if (d.quarter_somersaults % 4 != 0 || d.direction != FigConventionDirection(t)) return "";
  for (int x : t) {
    if (x >= kNamedTwists) return "";
  }
  switch (t.size()) {
    case 1: {
      static constexpr std::array<const char*, kNamedTwists> kSingles = {
          "", "barani", "full", "rudi", "double full", "randy", "triple full", "adolph"};
      return kSingles[t[0]];
    }
    case 2:
      return t[0] == 0 && t[1] == 0 ? "double back" : InOutName(t[0], t[1]);
    case 3:
      if (t[1] != 0) return "";
      if (t[0] == 0 && t[2] == 0) return "triple back";
      return t[2] == 0 ? "" : InOutName(t[0], t[2]) + " triffis";
    case 4:
      return t == std::vector<int>{0, 0, 0, 0} ? "quadruple back" : "";
    default:
      return "";
  }
}

}  // namespace

std::string Ordinal(int k) {
  const char* suffix = "th";
  if (k % 100 < 11 || k % 100 > 13) {
    if (k % 10 == 1) suffix = "st";
    if (k % 10 == 2) suffix = "nd";
    if (k % 10 == 3) suffix = "rd";
  }
  return fmt::format("{}{}", k, suffix);
}

std::string_view DirectionName(Direction direction) {
  switch (direction) {
    case Direction::kForward:
      return "forward";
    case Direction::kBack:
      return "back";
    case Direction::kReverse:
      return "reverse";
    case Direction::kInward:
      return "inward";
  }
  return "?";
}

std::string_view PositionName(Position position) {
  switch (position) {
    case Position::kStraight:
      return "straight";
    case Position::kPike:
      return "pike";
    case Position::kTuck:
      return "tuck";
    case Position::kFree:
      return "free";
  }
  return "?";
}

bool DiveCodeOptions::IsValid(std::string* error) const {
  if (fig_direction && *fig_direction != Direction::kForward &&
      *fig_direction != Direction::kBack) {
    if (error)
      *error = fmt::format(
          "fig_direction must be forward or back; got {}: reverse and inward need a board to "
          "face, which a trampoline has not",
          DirectionName(*fig_direction));
    return false;
  }
  return true;
}

int DiveCode::SomersaultSign() const {
  return direction == Direction::kForward || direction == Direction::kInward ? 1 : -1;
}

std::string DiveCode::Canonical() const {
  if (notation == Notation::kFig) {
    std::string out = std::to_string(quarter_somersaults);
    for (int t : half_twists_per_somersault) out += static_cast<char>('0' + t);
    const char symbol = position == Position::kStraight ? '/'
                        : position == Position::kPike   ? '<'
                                                        : 'o';
    return out + symbol;
  }
  const int direction_digit = static_cast<int>(direction) + 1;
  std::string out;
  if (armstand) {
    out = fmt::format("6{}{}", direction_digit, quarter_somersaults / 2);
  } else if (half_twists > 0) {
    out = fmt::format("5{}{}", direction_digit, quarter_somersaults / 2);
  } else {
    out = fmt::format("{}{}{}", direction_digit, flying ? 1 : 0, quarter_somersaults / 2);
  }
  if (half_twists > 0) out += std::to_string(half_twists);
  return out + static_cast<char>('A' + static_cast<int>(position));
}

std::string DiveCode::Describe() const {
  const int q = quarter_somersaults;
  std::string rotation;
  if (notation == Notation::kWorldAquatics && q == 2) {
    rotation = "dive";
  } else if (q == 4) {
    rotation = "somersault";
  } else {
    rotation = Turns(q) + (q < 4 ? " somersault" : " somersaults");
  }
  std::string out = fmt::format("{}{}{} {}", flying ? "flying " : "", armstand ? "armstand " : "",
                                DirectionName(direction), rotation);
  if (half_twists > 0) {
    out += " with " + TwistPhrase(half_twists);
    if (half_twists_per_somersault.size() > 1) {
      std::string split;
      for (size_t i = 0; i < half_twists_per_somersault.size(); ++i) {
        const int t = half_twists_per_somersault[i];
        split += (i > 0 ? " + " : "") + (t == 0 ? std::string("0") : Turns(2 * t));
      }
      out += " (" + split + ")";
    }
  }
  out += fmt::format(", {}", PositionName(position));
  if (notation == Notation::kFig) {
    const std::string name = FigName(*this);
    if (!name.empty()) out += ": " + name;
  }
  return out;
}

DiveCode ParseDiveCode(std::string_view code, const DiveCodeOptions& options) {
  std::string why;
  if (!options.IsValid(&why)) throw DiveCodeError(-1, why);
  DiveCode d;
  std::optional<Failure> failure = Read(code, options, &d);
  if (!failure) return d;
  std::string message =
      code.empty() ? failure->reason : fmt::format("{}: {}", Shown(code), failure->reason);
  // a near form that reads, else the completions of a code without its position
  DiveCode scratch;
  std::string suggestion;
  for (const std::string& form : NearForms(code)) {
    if (!Read(form, options, &scratch)) {
      suggestion = form;
      break;
    }
  }
  if (suggestion.empty() && !code.empty() && IsDigit(code.back()))
    suggestion = Completions(code, options);
  if (!suggestion.empty()) message += fmt::format("; did you mean {}?", suggestion);
  throw DiveCodeError(failure->index, message);
}

}  // namespace salto::design
