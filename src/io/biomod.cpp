#include "salto/io/biomod.hpp"

#include <fmt/format.h>

#include <Eigen/Geometry>
#include <Eigen/SVD>
#include <algorithm>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <numbers>
#include <optional>
#include <set>

#include "detail/edit_distance.hpp"

namespace salto::io {
namespace {

// biorbd's mass of a segment without a `mass` line, kg.
constexpr double kDefaultMass = 1e-8;
// Limits that keep any input to bounded work (docs/bodies-biomod.md).
constexpr size_t kMaxFileBytes = size_t{8} << 20;  // the real models are a few kilobytes
// room for the writer's massless joint segments of a body of 1000 segments
constexpr int kMaxSegments = 4000;
constexpr int kMaxExpressionDepth = 64;  // nesting of parentheses and signs in one number
// Every number of a model: far beyond any body (kg, m, kg m^2, rad), small enough that the mass
// properties (products of a few such numbers) stay finite.
constexpr double kMaxMagnitude = 1e9;  // the messages say "1e9"
constexpr size_t kMaxShown = 40;       // bytes of a found token a message shows
// An RT rotation block is used as written when |R^T R - 1| (Frobenius) is within
// BodyModel::Build's slack; up to kOrthonormalRepair it is replaced by the nearest orthogonal
// matrix (biorbd accepts a squared norm within 1e-4 of 3); beyond, it is no rotation.
constexpr double kOrthonormalAsWritten = 1e-9;
constexpr double kOrthonormalRepair = 1e-4;
// The writer treats two unit axes as perpendicular (one segment frame holds both) when
// |a . b| is below this, and as parallel when |a x b| is: rounding of axes built from signed
// permutations or cross products, far below anything that moves a mass property at 1e-12.
constexpr double kAxisSlack = 1e-14;

std::string Shortest(double x) { return fmt::format("{}", x); }

std::string Lower(std::string s) {
  for (char& c : s)
    if (c >= 'A' && c <= 'Z') c = static_cast<char>(c - 'A' + 'a');
  return s;
}

bool IsSpace(char c) {
  return c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '\v' || c == '\f';
}

// A token as a message quotes it: cut to kMaxShown bytes (DiveFileError escapes the rest).
std::string Shown(const std::string& s) {
  return "'" + (s.size() > kMaxShown ? s.substr(0, kMaxShown) + "..." : s) + "'";
}

// "; did you mean 'x'?" for the closest of `known` within two edits, or nothing.
std::string Suggestion(const std::string& word, const std::vector<std::string>& known) {
  if (word.size() > 64) return "";
  std::string best;
  size_t best_d = 3;
  for (const auto& k : known) {
    const size_t d = detail::EditDistance(word, k);
    if (d < best_d) best_d = d, best = k;
  }
  return best.empty() ? "" : "; did you mean '" + best + "'?";
}

std::string Join(const std::vector<std::string>& items) {
  std::string out;
  for (const auto& s : items) out += (out.empty() ? "" : ", ") + s;
  return out;
}

// The signed axis named by a BiomodOptions entry, or nothing.
std::optional<Eigen::Vector3d> SignedAxis(const std::string& s) {
  static const std::map<std::string, Eigen::Vector3d> axes = {
      {"x", Eigen::Vector3d::UnitX()}, {"-x", -Eigen::Vector3d::UnitX()},
      {"y", Eigen::Vector3d::UnitY()}, {"-y", -Eigen::Vector3d::UnitY()},
      {"z", Eigen::Vector3d::UnitZ()}, {"-z", -Eigen::Vector3d::UnitZ()}};
  const auto it = axes.find(s);
  if (it == axes.end()) return std::nullopt;
  return it->second;
}

// M (salto <- model): its rows are the model's forward, left and up axes, so M v lists a model
// vector's forward, left and up components. M is a signed permutation with det +1.
Eigen::Matrix3d AxesMap(const BiomodOptions& options, const std::string& file) {
  const auto forward = SignedAxis(options.forward);
  if (!forward)
    throw DiveFileError(file, 0, "forward",
                        Shown(options.forward) +
                            " is not a signed axis; expected one of x, -x, "
                            "y, -y, z, -z");
  const auto left = SignedAxis(options.left);
  if (!left)
    throw DiveFileError(file, 0, "left",
                        Shown(options.left) +
                            " is not a signed axis; expected one of x, -x, y, "
                            "-y, z, -z");
  if (forward->dot(*left) != 0)
    throw DiveFileError(file, 0, "left",
                        Shown(options.left) + " is not perpendicular to forward " +
                            Shown(options.forward) + "; the left axis must be another axis");
  Eigen::Matrix3d M;
  M.row(0) = forward->transpose();
  M.row(1) = left->transpose();
  M.row(2) = forward->cross(*left).transpose();
  return M;
}

// ---------------------------------------------------------------------------------------------
// Tokens: biorbd reads whitespace-separated words; a word that starts with // ends the line, one
// that starts with /* opens a comment closed by the next */.

struct Token {
  std::string text;
  int line = 0;
};

std::vector<Token> Tokenize(const std::string& text, const std::string& file) {
  std::vector<Token> tokens;
  int line = 1;
  const size_t n = text.size();
  size_t i = 0;
  while (i < n) {
    const char c = text[i];
    if (c == '\n') {
      ++line, ++i;
    } else if (IsSpace(c)) {
      ++i;
    } else if (c == '/' && i + 1 < n && text[i + 1] == '/') {
      while (i < n && text[i] != '\n') ++i;
    } else if (c == '/' && i + 1 < n && text[i + 1] == '*') {
      const int start = line;
      i += 2;
      while (i + 1 < n && !(text[i] == '*' && text[i + 1] == '/')) line += text[i++] == '\n';
      if (i + 1 >= n) throw DiveFileError(file, start, "comment", "/* is never closed by */");
      i += 2;
    } else {
      size_t j = i;
      while (j < n && !IsSpace(text[j])) ++j;
      tokens.push_back({text.substr(i, j - i), line});
      i = j;
    }
  }
  return tokens;
}

// ---------------------------------------------------------------------------------------------
// Numbers. Every number of a .bioMod file is an expression: + - * / ( ), decimal literals with
// e exponents, the constant pi and $variables. This is a small recursive-descent parser written
// here because no Debian library reads biorbd's expression syntax. It evaluates in full double
// precision with the usual precedence, and alongside it the value biorbd gets: biorbd prints
// variables, pi and the result of every operator (an e exponent included) with std::to_string,
// which keeps 6 decimals, and reads that back. biorbd also evaluates every + before any -, so
// "a-b+c" is a-(b+c) there: such an expression is refused rather than read two ways.

struct Value {
  double exact = 0;   // salto's value
  double biorbd = 0;  // biorbd's, with its rounding
  bool plain = true;  // a literal that biorbd reads exactly
};

double Round6(double x) {
  const std::string s = std::to_string(x);  // what biorbd does: "%f"
  double y = 0;
  std::from_chars(s.data(), s.data() + s.size(), y);
  return y;
}

struct ExpressionError {
  std::string problem;
};

class Expression {
 public:
  // `variables` is null where biorbd reads the number without them.
  Expression(const std::string& text, const std::map<std::string, Value>* variables)
      : s_(text), variables_(variables) {}

  Value Evaluate() {
    const Value v = Sum(0);
    if (i_ != s_.size())
      Fail("unexpected " + Shown(s_.substr(i_, 1)) + " at position " + std::to_string(i_ + 1));
    return v;
  }

 private:
  [[noreturn]] void Fail(const std::string& problem) const { throw ExpressionError{problem}; }
  bool Peek(char c) const { return i_ < s_.size() && s_[i_] == c; }

  static Value Combine(const Value& a, const Value& b, char op) {
    Value v;
    v.plain = false;
    switch (op) {
      case '+':
        v.exact = a.exact + b.exact, v.biorbd = a.biorbd + b.biorbd;
        break;
      case '-':
        v.exact = a.exact - b.exact, v.biorbd = a.biorbd - b.biorbd;
        break;
      case '*':
        v.exact = a.exact * b.exact, v.biorbd = a.biorbd * b.biorbd;
        break;
      default:
        v.exact = a.exact / b.exact, v.biorbd = a.biorbd / b.biorbd;
        break;
    }
    v.biorbd = Round6(v.biorbd);
    return v;
  }

  Value Sum(int depth) {
    Value v = Product(depth);
    bool subtracted = false;
    while (Peek('+') || Peek('-')) {
      const char op = s_[i_++];
      if (op == '+' && subtracted)
        Fail(
            "a + after a - (as in a-b+c) is read by biorbd as a-(b+c), against the usual "
            "order; write parentheses");
      subtracted = subtracted || op == '-';
      v = Combine(v, Product(depth), op);
    }
    return v;
  }

  Value Product(int depth) {
    Value v = Signed(depth);
    while (Peek('*') || Peek('/')) {
      const char op = s_[i_++];
      v = Combine(v, Signed(depth), op);
    }
    return v;
  }

  Value Signed(int depth) {
    if (depth > kMaxExpressionDepth) Fail("nested more than 64 deep");
    if (Peek('-') || Peek('+')) {
      const bool minus = s_[i_++] == '-';
      Value v = Signed(depth + 1);
      if (minus) v.exact = -v.exact, v.biorbd = -v.biorbd;
      return v;
    }
    return Primary(depth);
  }

  Value Primary(int depth) {
    if (i_ >= s_.size()) Fail("a number is missing at the end");
    const char c = s_[i_];
    if (c == '(') {
      ++i_;
      Value v = Sum(depth + 1);
      if (!Peek(')')) Fail("( is not closed by )");
      ++i_;
      v.plain = false;
      v.biorbd = Round6(v.biorbd);
      return v;
    }
    if (c == '$') {
      size_t j = i_ + 1;
      while (j < s_.size() && (std::isalnum(static_cast<unsigned char>(s_[j])) || s_[j] == '_'))
        ++j;
      const std::string name = s_.substr(i_, j - i_);
      if (!variables_) Fail("variables cannot stand here: biorbd reads this number without them");
      const auto it = variables_->find(name);
      if (it == variables_->end())
        Fail("unknown variable " + Shown(name) +
             (variables_->empty() ? " (no variables are defined above)"
                                  : " (defined above: " + Names() + ")"));
      i_ = j;
      Value v = it->second;
      v.plain = false;
      v.biorbd = Round6(v.biorbd);
      return v;
    }
    if ((c == 'p' || c == 'P') && i_ + 1 < s_.size() && (s_[i_ + 1] == 'i' || s_[i_ + 1] == 'I')) {
      i_ += 2;
      return {std::numbers::pi, Round6(std::numbers::pi), false};
    }
    return Literal();
  }

  // A decimal literal: digits with at most one point, then an optional exponent.
  Value Literal() {
    const size_t start = i_;
    size_t digits = 0;
    while (i_ < s_.size() && std::isdigit(static_cast<unsigned char>(s_[i_]))) ++i_, ++digits;
    if (Peek('.')) {
      ++i_;
      while (i_ < s_.size() && std::isdigit(static_cast<unsigned char>(s_[i_]))) ++i_, ++digits;
    }
    if (digits == 0) Fail("expected a number, pi or a $variable at " + Shown(s_.substr(start, 8)));
    const size_t mantissa_end = i_;
    char exponent_letter = 0;
    if (Peek('e') || Peek('E')) {
      exponent_letter = s_[i_++];
      if (Peek('+') || Peek('-')) ++i_;
      size_t exponent_digits = 0;
      while (i_ < s_.size() && std::isdigit(static_cast<unsigned char>(s_[i_])))
        ++i_, ++exponent_digits;
      if (exponent_digits == 0)
        Fail("the exponent of " + Shown(s_.substr(start, i_ - start)) + " has no digits");
    }
    Value v;
    const char* first = s_.data() + start;
    const auto r = std::from_chars(first, s_.data() + i_, v.exact);
    if (r.ec != std::errc() || r.ptr != s_.data() + i_)
      Fail(Shown(s_.substr(start, i_ - start)) + " is out of range");
    v.biorbd = v.exact;
    if (exponent_letter == 'e') {
      // biorbd: mantissa times pow(10, exponent), printed to 6 decimals
      double mantissa = 0, exponent = 0;
      std::from_chars(first, s_.data() + mantissa_end, mantissa);
      const char* e = s_.data() + mantissa_end + 1;
      if (*e == '+') ++e;
      std::from_chars(e, s_.data() + i_, exponent);
      v.biorbd = Round6(mantissa * std::pow(10.0, exponent));
      v.plain = false;
    }
    return v;
  }

  std::string Names() const {
    std::vector<std::string> names;
    for (const auto& [name, value] : *variables_) names.push_back(name);
    if (names.size() > 8) names.resize(8), names.push_back("...");
    return Join(names);
  }

  const std::string& s_;
  const std::map<std::string, Value>* variables_;
  size_t i_ = 0;
};

// ---------------------------------------------------------------------------------------------
// The model as written: segments in file order, every number evaluated.

struct RawSegment {
  std::string name;
  int line = 0;                      // of the `segment` keyword
  int parent = -1;                   // index in file order, -1 for the world
  std::map<std::string, int> lines;  // keyword (lower case) -> line
  Eigen::Matrix4d rt = Eigen::Matrix4d::Identity();
  std::string translations, rotations;  // lower-case letters, or "q"
  double mass = kDefaultMass;
  bool mass_given = false;
  Eigen::Vector3d com = Eigen::Vector3d::Zero();
  Eigen::Matrix3d inertia = Eigen::Matrix3d::Zero();
  bool mesh = false, limits = false;

  int dofs() const {
    return static_cast<int>(translations.size()) +
           (rotations == "q" ? 3 : static_cast<int>(rotations.size()));
  }
  std::string key(const std::string& keyword = "") const {
    return "segment " + name + (keyword.empty() ? "" : ": " + keyword);
  }
  int line_of(const std::string& keyword) const {
    const auto it = lines.find(keyword);
    return it == lines.end() ? line : it->second;
  }
};

struct RawModel {
  int version = 0;
  std::vector<RawSegment> segments;
  int markers = 0;
  std::map<std::string, int> skipped_blocks;  // keyword -> count
  std::vector<std::string> notes;             // from reading (repaired rotations)
  int expressions = 0, expression_line = 0, rounded = 0;
  double rounding = 0;  // the largest |salto - biorbd| of one number
};

const std::vector<std::string> kTopKeywords = {
    "version",  "gravity",     "root_actuated", "external_forces", "variables",   "segment",
    "marker",   "imu",         "customrt",      "contact",         "softcontact", "loopconstraint",
    "actuator", "musclegroup", "muscle",        "viapoint",        "ligament",    "passivetorque",
    "mimu"};
// Blocks salto has no use for, skipped to their end keyword (end + the block's keyword).
const std::set<std::string> kSkippedBlocks = {
    "imu",         "customrt", "contact",  "softcontact", "loopconstraint", "actuator",
    "musclegroup", "muscle",   "viapoint", "ligament",    "passivetorque",  "mimu"};
const std::vector<std::string> kSegmentKeywords = {
    "parent",         "rtinmatrix", "rt",           "translations", "rotations",
    "ranges",         "rangesq",    "rangesqdot",   "rangesqddot",  "jointdampings",
    "mass",           "com",        "centerofmass", "inertia",      "inertiamatrix",
    "inertia_xxyyzz", "mesh",       "patch",        "meshfile",     "meshscale",
    "meshrt",         "meshcolor",  "endsegment"};
const std::vector<std::string> kMarkerKeywords = {"parent",     "position",     "technical",
                                                  "anatomical", "axestoremove", "endmarker"};

// Elementary rotation about frame axis k (0, 1, 2) by angle a, rad.
Eigen::Matrix3d AxisRotation(int k, double a) {
  return Eigen::AngleAxisd(a, Eigen::Vector3d::Unit(k)).toRotationMatrix();
}

class Reader {
 public:
  Reader(const std::string& text, std::string file)
      : file_(std::move(file)), tokens_(Tokenize(text, file_)) {}

  RawModel Read() {
    if (tokens_.empty())
      Fail(1, "version",
           "the file is empty; a .bioMod model starts with "
           "'version N'");
    const Token& first = tokens_[pos_++];
    if (Lower(first.text) != "version")
      Fail(first.line, "version",
           "found " + Shown(first.text) + "; a .bioMod model starts with 'version N' (1 to 4)");
    const Token& v = Next("version", "a version number", first.line);
    if (v.text != "1" && v.text != "2" && v.text != "3" && v.text != "4")
      Fail(v.line, "version", "version " + Shown(v.text) + " is not one biorbd reads (1 to 4)");
    model_.version = v.text[0] - '0';
    while (pos_ < tokens_.size()) {
      const Token& t = tokens_[pos_++];
      const std::string k = Lower(t.text);
      if (k == "segment") {
        Segment(t);
      } else if (k == "marker") {
        Marker(t);
      } else if (k == "variables") {
        Variables(t);
      } else if (k == "gravity") {
        for (int i = 0; i < 3; ++i) Number("gravity", t.line);
      } else if (k == "root_actuated" || k == "external_forces") {
        const Token& f = Next(k, "0 or 1", t.line);
        if (f.text != "0" && f.text != "1")
          Fail(f.line, k, "found " + Shown(f.text) + "; expected 0 or 1");
      } else if (k == "mimu" && model_.version >= 4) {
        Fail(t.line, k, "MIMU is no longer a keyword from version 4 on: write IMU (as biorbd)");
      } else if (kSkippedBlocks.count(k)) {
        Skip(t, k);
      } else if (k == "version") {
        Fail(t.line, "version", "given twice; only the first line says the version");
      } else {
        Fail(t.line, "(file)",
             "unknown keyword " + Shown(t.text) + Suggestion(k, kTopKeywords) +
                 " (known at the top level: " + Join(kTopKeywords) + ")");
      }
    }
    return std::move(model_);
  }

 private:
  [[noreturn]] void Fail(int line, const std::string& key, const std::string& problem) const {
    throw DiveFileError(file_, line, key, problem);
  }

  // The next token; at the end of the file, a message at `line` saying what was expected.
  const Token& Next(const std::string& key, const std::string& expected, int line) {
    if (pos_ >= tokens_.size())
      Fail(tokens_.empty() ? line : std::max(line, tokens_.back().line), key,
           "expected " + expected + ", found the end of the file");
    return tokens_[pos_++];
  }

  // One number; `variables` false where biorbd reads it without them.
  double Number(const std::string& key, int line, bool variables = true,
                const std::string& what = "a number") {
    return NumberValue(key, line, variables, what).exact;
  }

  Value NumberValue(const std::string& key, int line, bool variables, const std::string& what) {
    const Token& t = Next(key, what, line);
    Value v;
    try {
      v = Expression(t.text, variables ? &variables_ : nullptr).Evaluate();
    } catch (const ExpressionError& e) {
      Fail(t.line, key, "found " + Shown(t.text) + " where " + what + " belongs: " + e.problem);
    }
    if (!std::isfinite(v.exact)) Fail(t.line, key, Shown(t.text) + " is not a finite number");
    if (std::abs(v.exact) > kMaxMagnitude)
      Fail(t.line, key, Shown(t.text) + " is larger than 1e9 in magnitude, far beyond any body");
    if (!v.plain) {
      if (model_.expressions++ == 0) model_.expression_line = t.line;
      if (v.biorbd != v.exact) {
        ++model_.rounded;
        model_.rounding = std::max(model_.rounding, std::abs(v.biorbd - v.exact));
      }
    }
    return v;
  }

  // `count` numbers after `keyword`; a keyword among them means the list is short.
  std::vector<double> Numbers(const std::string& key, int line, int count, const std::string& what,
                              bool variables = true) {
    std::vector<double> out;
    for (int i = 0; i < count; ++i) {
      if (pos_ < tokens_.size()) {
        const std::string k = Lower(tokens_[pos_].text);
        if (std::find(kSegmentKeywords.begin(), kSegmentKeywords.end(), k) !=
                kSegmentKeywords.end() ||
            std::find(kTopKeywords.begin(), kTopKeywords.end(), k) != kTopKeywords.end() ||
            k == "endmarker")
          Fail(tokens_[pos_].line, key,
               what + " needs " + std::to_string(count) + " numbers; found " + std::to_string(i) +
                   " before " + Shown(tokens_[pos_].text));
      }
      out.push_back(Number(key, line, variables,
                           "number " + std::to_string(i + 1) + " of " + std::to_string(count)));
    }
    return out;
  }

  // An Euler RT: rx ry rz SEQ tx ty tz, the rotation the product in SEQ order (mobile axes).
  Eigen::Matrix4d EulerRt(const std::string& key, int line) {
    const std::vector<double> angles = Numbers(key, line, 3, "an Euler RT (rx ry rz SEQ tx ty tz)");
    const Token& seq = Next(key, "a rotation sequence such as xyz", line);
    const std::string s = Lower(seq.text);
    if (s.size() != 3 || s.find_first_not_of("xyz") != std::string::npos)
      Fail(seq.line, key,
           "bad RT sequence " + Shown(seq.text) +
               ": an Euler RT names three axes of x, y, z (such as xyz), one per angle");
    const std::vector<double> t = Numbers(key, line, 3, "an Euler RT (rx ry rz SEQ tx ty tz)");
    Eigen::Matrix4d rt = Eigen::Matrix4d::Identity();
    Eigen::Matrix3d R = Eigen::Matrix3d::Identity();
    for (int i = 0; i < 3; ++i) R = R * AxisRotation(s[i] - 'x', angles[i]);
    rt.topLeftCorner<3, 3>() = R;
    rt.topRightCorner<3, 1>() = Eigen::Vector3d(t[0], t[1], t[2]);
    return rt;
  }

  // A 4x4 RT written row by row.
  Eigen::Matrix4d MatrixRt(const std::string& key, int line) {
    const std::vector<double> v = Numbers(key, line, 16, "a 4x4 RT");
    Eigen::Matrix4d rt;
    for (int r = 0; r < 4; ++r)
      for (int c = 0; c < 4; ++c) rt(r, c) = v[4 * r + c];
    if (rt(3, 0) != 0 || rt(3, 1) != 0 || rt(3, 2) != 0 || rt(3, 3) != 1)
      Fail(line, key,
           "the last row of a 4x4 RT is " + Shortest(rt(3, 0)) + " " + Shortest(rt(3, 1)) + " " +
               Shortest(rt(3, 2)) + " " + Shortest(rt(3, 3)) +
               ", not 0 0 0 1 (biorbd reads the matrix row by row: is it transposed?)");
    return rt;
  }

  // The rotation block must be orthogonal (a rotation, or a reflection handled later).
  void CheckRotation(Eigen::Matrix4d* rt, const RawSegment& s, int line) {
    const Eigen::Matrix3d R = rt->topLeftCorner<3, 3>();
    const double error = (R.transpose() * R - Eigen::Matrix3d::Identity()).norm();
    if (error <= kOrthonormalAsWritten) return;
    if (!(error <= kOrthonormalRepair))
      Fail(line, s.key("rt"),
           fmt::format("the RT's rotation block is not a rotation: |R^T R - 1| = {:.3g}", error));
    Eigen::JacobiSVD<Eigen::Matrix3d> svd(R, Eigen::ComputeFullU | Eigen::ComputeFullV);
    rt->topLeftCorner<3, 3>() = svd.matrixU() * svd.matrixV().transpose();
    model_.notes.push_back(fmt::format(
        "segment {} (line {}): its RT's rotation block is orthonormal only to {:.2g}; salto "
        "uses the nearest orthogonal matrix",
        s.name, line, error));
  }

  // A list of distinct axes of x, y, z (a `translations` or `rotations` line), lower case.
  std::string Axes(const RawSegment& s, const std::string& keyword, int line, bool quaternion) {
    const Token& t = Next(s.key(keyword), "a list of axes such as xyz", line);
    const std::string a = Lower(t.text);
    if (quaternion && a == "q") return a;
    std::set<char> seen;
    const bool letters = a.find_first_not_of("xyz") == std::string::npos;
    for (char c : a) seen.insert(c);
    if (!letters || seen.size() != a.size())
      Fail(t.line, s.key(keyword),
           "found " + Shown(t.text) + "; expected distinct axes of x, y, z in order (such as " +
               (quaternion ? "zy, xyz or q for a quaternion)" : "xyz)"));
    return a;
  }

  void Segment(const Token& keyword) {
    RawSegment s;
    s.line = keyword.line;
    s.name = Next("segment", "a segment name", keyword.line).text;
    for (const auto& other : model_.segments)
      if (other.name == s.name)
        Fail(keyword.line, s.key(),
             "a segment of this name is defined above, at line " + std::to_string(other.line));
    if (static_cast<int>(model_.segments.size()) >= kMaxSegments)
      Fail(keyword.line, s.key(), "more than " + std::to_string(kMaxSegments) + " segments");
    bool rt_in_matrix = model_.version < 3, rt_set = false, inertia_set = false;
    bool limits_set = false, mesh_set = false;
    int mesh_kind = -1;  // 0 inline points, 1 a file
    int limits_line = 0;
    while (true) {
      if (pos_ >= tokens_.size())
        Fail(s.line, s.key(), "never closed: no endsegment before the end of the file");
      const Token& t = tokens_[pos_++];
      const std::string k = Lower(t.text);
      if (k == "endsegment") break;
      const std::string key = s.key(k);
      if (k == "segment" || k == "marker" || k == "variables" || k == "version")
        Fail(t.line, s.key(),
             "not closed: found " + Shown(t.text) + " before endsegment (segment opened at line " +
                 std::to_string(s.line) + ")");
      const bool once = k == "parent" || k == "rt" || k == "translations" || k == "rotations" ||
                        k == "mass" || k == "com" || k == "centerofmass" || k == "rtinmatrix";
      if (once && s.lines.count(k))
        Fail(t.line, key,
             "given twice in this segment (first at line " + std::to_string(s.lines[k]) + ")");
      s.lines[k] = t.line;
      if (k == "parent") {
        const Token& p = Next(key, "a parent segment name", t.line);
        int parent = -1;
        for (size_t i = 0; i < model_.segments.size(); ++i)
          if (model_.segments[i].name == p.text) parent = static_cast<int>(i);
        if (parent < 0 && Lower(p.text) != "root" && Lower(p.text) != "base") {
          std::vector<std::string> names;
          for (const auto& other : model_.segments) names.push_back(other.name);
          Fail(p.line, key,
               "parent " + Shown(p.text) + " is not a segment defined above" +
                   Suggestion(p.text, names) + " (root or base for the world)");
        }
        s.parent = parent;
      } else if (k == "rtinmatrix") {
        if (rt_set) Fail(t.line, key, "RTinMatrix must come before RT, whose form it selects");
        const Token& f = Next(key, "0 or 1", t.line);
        if (f.text != "0" && f.text != "1")
          Fail(f.line, key, "found " + Shown(f.text) + "; expected 0 or 1");
        rt_in_matrix = f.text == "1";
      } else if (k == "rt") {
        s.rt = rt_in_matrix ? MatrixRt(key, t.line) : EulerRt(key, t.line);
        CheckRotation(&s.rt, s, t.line);
        rt_set = true;
      } else if (k == "translations" || k == "rotations") {
        if (limits_set)
          Fail(t.line, key,
               k + " must come before the ranges and damping lines (line " +
                   std::to_string(limits_line) + "), which count the degrees of freedom");
        (k == "translations" ? s.translations : s.rotations) = Axes(s, k, t.line, k == "rotations");
      } else if (k == "ranges" || k == "rangesq" || k == "rangesqdot" || k == "rangesqddot" ||
                 k == "jointdampings") {
        const int rotations = s.rotations == "q" ? (k == "ranges" || k == "rangesq" ? 4 : 3)
                                                 : static_cast<int>(s.rotations.size());
        const int count = static_cast<int>(s.translations.size()) + rotations;
        Numbers(key, t.line, k == "jointdampings" ? count : 2 * count,
                k == "jointdampings" ? "jointDampings (one per degree of freedom)"
                                     : k + " (a min max pair per degree of freedom)",
                false);
        if (!limits_set) limits_line = t.line;
        limits_set = true;
        s.limits = true;
      } else if (k == "mass") {
        s.mass = Number(key, t.line);
        s.mass_given = true;
        if (s.mass < 0) Fail(t.line, key, "mass " + Shortest(s.mass) + " kg is negative");
      } else if (k == "com" || k == "centerofmass") {
        const auto v = Numbers(key, t.line, 3, "the centre of mass");
        s.com = Eigen::Vector3d(v[0], v[1], v[2]);
        s.lines["com"] = t.line;
      } else if (k == "inertia" || k == "inertiamatrix" || k == "inertia_xxyyzz") {
        if (inertia_set)
          Fail(t.line, key,
               "the inertia is given twice (by inertia, inertiamatrix or "
               "inertia_xxyyzz) in this segment");
        inertia_set = true;
        s.lines["inertia"] = t.line;
        if (k == "inertia_xxyyzz") {
          const auto v = Numbers(key, t.line, 3, "inertia_xxyyzz");
          s.inertia = Eigen::Vector3d(v[0], v[1], v[2]).asDiagonal();
        } else {
          const auto v = Numbers(key, t.line, 9, "the inertia (3x3, row by row)");
          for (int r = 0; r < 3; ++r)
            for (int c = 0; c < 3; ++c) s.inertia(r, c) = v[3 * r + c];
        }
      } else if (k == "mesh" || k == "patch") {
        if (mesh_kind == 1) Fail(t.line, key, "inline mesh points cannot be mixed with a meshfile");
        mesh_kind = 0;
        if (k == "mesh") {
          Numbers(key, t.line, 3, "a mesh point");
          mesh_set = true;
        } else {
          for (int i = 0; i < 3; ++i) {
            const Token& v = Next(key, "a vertex index", t.line);
            if (v.text.empty() || v.text.size() > 9 ||
                v.text.find_first_not_of("0123456789") != std::string::npos)
              Fail(v.line, key, "found " + Shown(v.text) + "; expected a vertex index");
          }
        }
        s.mesh = true;
      } else if (k == "meshfile") {
        if (mesh_kind == 0) Fail(t.line, key, "a meshfile cannot be mixed with inline mesh points");
        mesh_kind = 1;
        const Token& f = Next(key, "a mesh file path", t.line);
        const std::string ext = Lower(std::filesystem::path(f.text).extension().string());
        if (ext != ".stl" && ext != ".obj" && ext != ".ply" && ext != ".vtp" && ext != ".biomesh")
          Fail(f.line, key,
               Shown(f.text) + " is not a mesh file biorbd reads (.stl .obj .ply .vtp .bioMesh)");
        mesh_set = true;
        s.mesh = true;
      } else if (k == "meshscale" || k == "meshrt" || k == "meshcolor") {
        if (k != "meshcolor" && !mesh_set)
          Fail(t.line, key, k + " must follow a mesh or meshfile line");
        if (k == "meshrt") {
          EulerRt(key, t.line);
        } else {
          Numbers(key, t.line, 3, k);
        }
      } else {
        Fail(t.line, s.key(),
             "unknown keyword " + Shown(t.text) + Suggestion(k, kSegmentKeywords) +
                 " (known in a segment: " + Join(kSegmentKeywords) + ")");
      }
    }
    model_.segments.push_back(std::move(s));
  }

  void Marker(const Token& keyword) {
    const std::string name = Next("marker", "a marker name", keyword.line).text;
    const std::string prefix = "marker " + name;
    while (true) {
      if (pos_ >= tokens_.size())
        Fail(keyword.line, prefix, "never closed: no endmarker before the end of the file");
      const Token& t = tokens_[pos_++];
      const std::string k = Lower(t.text);
      if (k == "endmarker") break;
      const std::string key = prefix + ": " + k;
      if (k == "parent") {
        const Token& p = Next(key, "a segment name", t.line);
        bool found = false;
        std::vector<std::string> names;
        for (const auto& s : model_.segments) found |= s.name == p.text, names.push_back(s.name);
        if (!found && Lower(p.text) != "root")
          Fail(p.line, key,
               "parent " + Shown(p.text) + " is not a segment defined above" +
                   Suggestion(p.text, names));
      } else if (k == "position") {
        Numbers(key, t.line, 3, "the marker position");
      } else if (k == "technical" || k == "anatomical") {
        const Token& f = Next(key, "0 or 1", t.line);
        if (f.text != "0" && f.text != "1")
          Fail(f.line, key, "found " + Shown(f.text) + "; expected 0 or 1");
      } else if (k == "axestoremove") {
        Next(key, "a list of axes", t.line);
      } else if (k == "segment" || k == "marker") {
        Fail(t.line, prefix,
             "not closed: found " + Shown(t.text) + " before endmarker (marker opened at line " +
                 std::to_string(keyword.line) + ")");
      } else {
        Fail(t.line, prefix,
             "unknown keyword " + Shown(t.text) + Suggestion(k, kMarkerKeywords) +
                 " (known in a marker: " + Join(kMarkerKeywords) + ")");
      }
    }
    ++model_.markers;
  }

  void Variables(const Token& keyword) {
    while (true) {
      if (pos_ >= tokens_.size())
        Fail(keyword.line, "variables", "never closed: no endvariables before the end of the file");
      const Token& t = tokens_[pos_++];
      if (Lower(t.text) == "endvariables") break;
      const bool name_ok = t.text.size() > 1 && t.text[0] == '$' &&
                           std::all_of(t.text.begin() + 1, t.text.end(), [](char c) {
                             return std::isalnum(static_cast<unsigned char>(c)) || c == '_';
                           });
      if (!name_ok)
        Fail(t.line, "variables",
             "found " + Shown(t.text) + "; expected a $name (letters, digits, _) or endvariables");
      if (const auto it = variable_lines_.find(t.text); it != variable_lines_.end())
        Fail(t.line, "variables: " + t.text,
             "defined twice (first at line " + std::to_string(it->second) + ")");
      // biorbd reads a variable's value without the variables defined before it
      variables_[t.text] = NumberValue("variables: " + t.text, t.line, false, "its value");
      variable_lines_[t.text] = t.line;
    }
  }

  void Skip(const Token& keyword, const std::string& k) {
    const std::string end = "end" + k;
    while (true) {
      if (pos_ >= tokens_.size())
        Fail(keyword.line, k, "never closed: no " + end + " before the end of the file");
      const std::string t = Lower(tokens_[pos_++].text);
      if (t == end || (k == "mimu" && t == "endimu")) break;
    }
    ++model_.skipped_blocks[k];
  }

  std::string file_;
  std::vector<Token> tokens_;
  size_t pos_ = 0;
  std::map<std::string, Value> variables_;
  std::map<std::string, int> variable_lines_;
  RawModel model_;
};

// ---------------------------------------------------------------------------------------------
// From the model as written to salto's segments.

// A segment of the body being formed, in salto's axes, its frame proper.
struct Node {
  int raw = 0;  // its segment in the file (the one with the mass after a merge)
  int parent = -1;
  Eigen::Matrix3d R_PJ0 = Eigen::Matrix3d::Identity();
  Eigen::Vector3d p_PoSo_P = Eigen::Vector3d::Zero();   // m
  double mass = 0;                                      // kg
  Eigen::Vector3d p_SoScm_S = Eigen::Vector3d::Zero();  // m
  Eigen::Matrix3d I_Scm_S = Eigen::Matrix3d::Zero();    // kg m^2
  std::vector<Eigen::Vector3d> axes;
  std::vector<std::string> names;
  bool alive = true;
};

std::string DofNames(const RawSegment& s) {
  std::vector<std::string> names;
  for (char c : s.translations) names.push_back(s.name + "_Trans" + char(c - 'a' + 'A'));
  if (s.rotations == "q") {
    names.push_back(s.name + "'s quaternion");
  } else {
    for (char c : s.rotations) names.push_back(s.name + "_Rot" + char(c - 'a' + 'A'));
  }
  return Join(names);
}

std::string Dofs(const RawSegment& s) {
  std::string out;
  if (!s.translations.empty()) out += "translations " + s.translations;
  if (!s.rotations.empty())
    out += (out.empty() ? "" : ", ") +
           (s.rotations == "q" ? std::string("a quaternion") : "rotations " + s.rotations);
  return out.empty() ? "no degrees of freedom" : out;
}

BiomodBody Convert(const RawModel& model, const std::string& file, const Eigen::Matrix3d& M) {
  const auto& raw = model.segments;
  const int n = static_cast<int>(raw.size());
  BiomodBody body;
  auto fail = [&](int line, const std::string& key, const std::string& problem) {
    throw DiveFileError(file, line, key, problem);
  };
  if (n == 0) fail(1, "(file)", "the model has no segment");
  std::vector<std::vector<int>> children(n);
  for (int i = 0; i < n; ++i)
    if (raw[i].parent >= 0) children[raw[i].parent].push_back(i);

  // segments fixed to the world (no degrees of freedom, on the world or on such a segment)
  std::vector<bool> fixed(n, false);
  std::vector<int> movers;  // segments with degrees of freedom hanging on the world
  for (int i = 0; i < n; ++i) {
    const bool on_world = raw[i].parent < 0 || fixed[raw[i].parent];
    if (on_world && raw[i].dofs() == 0) fixed[i] = true;
    if (on_world && raw[i].dofs() > 0) movers.push_back(i);
  }
  if (movers.empty())
    fail(raw[0].line, "(file)",
         "no segment moves freely: the free flight needs a segment on the world with "
         "degrees of freedom (translations and rotations)");
  if (movers.size() > 1)
    fail(raw[movers[1]].line, raw[movers[1]].key(),
         "segments " + raw[movers[0]].name + " (line " + std::to_string(raw[movers[0]].line) +
             ") and " + raw[movers[1]].name +
             " both hang on the world with degrees of freedom; salto flies one free body");

  // the free flight: massless segments with degrees of freedom down to the first with mass
  std::vector<int> chain;
  std::string translations, rotations;
  int free_dofs = 0;
  for (int s = movers[0];;) {
    const RawSegment& r = raw[s];
    for (char c : r.translations) {
      if (translations.find(c) != std::string::npos)
        fail(r.line_of("translations"), r.key("translations"),
             std::string("the free flight translates along ") + c + " twice");
      translations += c;
    }
    for (char c : r.rotations) {
      if (rotations.find(c) != std::string::npos || (c == 'q' && !rotations.empty()) ||
          rotations == "q")
        fail(r.line_of("rotations"), r.key("rotations"),
             "the free flight rotates about an axis twice (its rotations are x, y, z once "
             "each, or a quaternion q alone)");
      rotations += c;
    }
    free_dofs += r.dofs();
    if (free_dofs > 6)
      fail(r.line, r.key(),
           "the free flight has at most 6 degrees of freedom (3 translations, then 3 rotations "
           "or a quaternion); found " +
               std::to_string(free_dofs));
    chain.push_back(s);
    if (r.mass > 0) break;
    if (children[s].size() != 1)
      fail(r.line, r.key(),
           "has mass 0 and carries free-flight degrees of freedom but " +
               std::to_string(children[s].size()) +
               " child segments; salto needs such a frame to carry exactly one segment, the "
               "free-flying body");
    s = children[s][0];
  }
  const int root = chain.back();

  // the segments kept: the root and everything below it, in file order
  std::vector<int> node_of(n, -1);
  std::vector<Node> nodes;
  std::vector<bool> flip;  // the model frame is a reflection of the node's (z flipped)
  const Eigen::Matrix3d D = Eigen::Vector3d(1, 1, -1).asDiagonal();
  std::vector<std::string> reflected;
  for (int i = 0; i < n; ++i) {
    const RawSegment& r = raw[i];
    const bool kept = i == root || (r.parent >= 0 && node_of[r.parent] >= 0);
    if (!kept) continue;
    if (i != root) {
      if (!r.translations.empty())
        fail(r.line_of("translations"), r.key("translations"),
             "translations below the root " + raw[root].name +
                 ": salto's joints only rotate about their centre");
      if (r.rotations == "q")
        fail(r.line_of("rotations"), r.key("rotations"),
             "a quaternion joint below the root " + raw[root].name +
                 ": salto's joints are up to three rotations about axes (write rotations xyz)");
    }
    Node node;
    node.raw = i;
    node.mass = r.mass;
    bool own_flip = false, parent_flip = false;
    if (i != root) {
      node.parent = node_of[r.parent];
      parent_flip = flip[node.parent];
      const Eigen::Matrix3d R = r.rt.topLeftCorner<3, 3>();
      const bool reflection = R.determinant() < 0;
      own_flip = parent_flip != reflection;
      if (reflection) reflected.push_back(fmt::format("{} (line {})", r.name, r.line_of("rt")));
      node.R_PJ0 = (parent_flip ? D : Eigen::Matrix3d::Identity()) * R *
                   (own_flip ? D : Eigen::Matrix3d::Identity());
      node.p_PoSo_P = (parent_flip ? D : Eigen::Matrix3d::Identity()) * r.rt.topRightCorner<3, 1>();
      // D Rot(a, q) D = Rot(-D a, q) for the reflection D
      for (char c : r.rotations) {
        const Eigen::Vector3d a = Eigen::Vector3d::Unit(c - 'x');
        node.axes.push_back(own_flip ? Eigen::Vector3d(-D * a) : a);
        node.names.push_back(r.name + "_Rot" + char(c - 'x' + 'X'));
      }
    }
    const Eigen::Matrix3d F = own_flip ? D : Eigen::Matrix3d::Identity();
    node.p_SoScm_S = F * r.com;
    node.I_Scm_S = F * r.inertia * F;
    // into salto's axes
    node.R_PJ0 = M * node.R_PJ0 * M.transpose();
    node.p_PoSo_P = M * node.p_PoSo_P;
    node.p_SoScm_S = M * node.p_SoScm_S;
    node.I_Scm_S = M * node.I_Scm_S * M.transpose();
    for (auto& a : node.axes) a = M * a;
    node_of[i] = static_cast<int>(nodes.size());
    nodes.push_back(std::move(node));
    flip.push_back(own_flip);
  }

  // massless segments: without degrees of freedom folded into their parent; with rotations
  // merged into their only child
  std::vector<std::string> folded, merged;
  auto kids = [&](int k) {
    std::vector<int> out;
    for (size_t j = 0; j < nodes.size(); ++j)
      if (nodes[j].alive && nodes[j].parent == k) out.push_back(static_cast<int>(j));
    return out;
  };
  for (size_t k = 1; k < nodes.size(); ++k) {
    Node& m = nodes[k];
    const RawSegment& r = raw[m.raw];
    if (!(m.mass == 0) || !m.axes.empty()) continue;
    if (r.inertia != Eigen::Matrix3d::Zero())
      fail(r.line_of("inertia"), r.key("inertia"),
           "mass 0 with a non-zero inertia: salto's segments need a mass to carry inertia");
    std::vector<std::string> names;
    for (int c : kids(static_cast<int>(k))) {
      Node& child = nodes[c];
      child.p_PoSo_P = m.p_PoSo_P + m.R_PJ0 * child.p_PoSo_P;
      child.R_PJ0 = m.R_PJ0 * child.R_PJ0;
      child.parent = m.parent;
      names.push_back(raw[child.raw].name);
    }
    m.alive = false;
    folded.push_back(r.name + (names.empty()
                                   ? " (a leaf, dropped)"
                                   : " (into " + raw[nodes[m.parent].raw].name + ", its children " +
                                         Join(names) + " keep their place)"));
  }
  for (size_t k = 1; k < nodes.size(); ++k) {
    Node& m = nodes[k];
    if (!m.alive || !(m.mass == 0)) continue;
    const RawSegment& r = raw[m.raw];
    if (r.inertia != Eigen::Matrix3d::Zero())
      fail(r.line_of("inertia"), r.key("inertia"),
           "mass 0 with a non-zero inertia: salto's segments need a mass to carry inertia");
    const std::vector<int> c = kids(static_cast<int>(k));
    const int line = r.line_of("rotations");
    if (c.size() != 1)
      fail(line, r.key("rotations"),
           "has mass 0 and rotations but " + std::to_string(c.size()) +
               " child segments; salto merges a massless joint segment into its only child");
    Node& child = nodes[c[0]];
    const RawSegment& rc = raw[child.raw];
    if (child.p_PoSo_P != Eigen::Vector3d::Zero())
      fail(line, r.key("rotations"),
           "has mass 0 and rotations, and its child " + rc.name +
               " is offset from it (RT translation " + Shortest(child.p_PoSo_P.x()) + " " +
               Shortest(child.p_PoSo_P.y()) + " " + Shortest(child.p_PoSo_P.z()) +
               " in salto's axes); salto merges a massless joint segment only into a child at "
               "its joint centre");
    if (m.axes.size() + child.axes.size() > 3)
      fail(line, r.key("rotations"),
           "has mass 0 and " + std::to_string(m.axes.size()) + " rotations, its child " + rc.name +
               " " + std::to_string(child.axes.size()) +
               "; merged they would make a joint of more than 3 coordinates");
    // R_M Rot(a_M, q_M) R_C Rot(a_C, q_C) = R_M R_C Rot(R_C^T a_M, q_M) Rot(a_C, q_C)
    std::vector<Eigen::Vector3d> axes;
    for (const auto& a : m.axes) axes.push_back(child.R_PJ0.transpose() * a);
    axes.insert(axes.end(), child.axes.begin(), child.axes.end());
    std::vector<std::string> names = m.names;
    names.insert(names.end(), child.names.begin(), child.names.end());
    child.axes = axes;
    child.names = names;
    child.R_PJ0 = m.R_PJ0 * child.R_PJ0;
    child.p_PoSo_P = m.p_PoSo_P;
    child.parent = m.parent;
    m.alive = false;
    merged.push_back(r.name + " into " + rc.name);
  }

  // the specs, root first, then file order
  std::vector<int> spec_node;
  for (size_t k = 0; k < nodes.size(); ++k) {
    const Node& node = nodes[k];
    if (!node.alive) continue;
    SegmentSpec s;
    s.name = raw[node.raw].name;
    s.parent = node.parent < 0 ? "" : raw[nodes[node.parent].raw].name;
    s.mass = node.mass;
    s.p_SoScm_S = node.p_SoScm_S;
    s.I_Scm_S = node.I_Scm_S;
    s.p_PoSo_P = node.p_PoSo_P;
    s.R_PJ0 = node.R_PJ0;
    for (size_t j = 0; j < node.axes.size(); ++j)
      s.coordinates.push_back({node.names[j], node.axes[j]});
    body.segments.push_back(std::move(s));
    spec_node.push_back(static_cast<int>(k));
  }
  try {
    BodyModel::Build(body.segments);
  } catch (const ModelError& e) {
    const int k = e.segment();
    const RawSegment& r = raw[k >= 0 ? nodes[spec_node[k]].raw : root];
    std::string keyword = e.field();
    if (keyword.rfind("joint.coordinates", 0) == 0) keyword = "rotations";
    if (keyword.rfind("joint", 0) == 0) keyword = "rt";
    if (keyword == "name") keyword = "";
    if (k < 0) fail(r.line, "body", e.what());
    fail(keyword.empty() ? r.line : r.line_of(keyword), r.key(keyword), e.what());
  }

  // notes
  auto& notes = body.notes;
  for (int i = 0; i < n; ++i) {
    if (!fixed[i] || (raw[i].parent >= 0 && fixed[raw[i].parent])) continue;
    // the fixed segments on it (a free body on it is not left out: its RT is dropped)
    std::vector<std::string> below;
    std::vector<int> stack = children[i];
    while (!stack.empty()) {
      const int c = stack.back();
      stack.pop_back();
      if (!fixed[c]) continue;
      below.push_back(raw[c].name);
      stack.insert(stack.end(), children[c].begin(), children[c].end());
    }
    notes.push_back("segment " + raw[i].name + " (line " + std::to_string(raw[i].line) +
                    ") is fixed to the world (no degrees of freedom): left out, not part of the "
                    "body" +
                    (below.empty() ? "" : ", with the segments on it: " + Join(below)));
  }
  {
    const RawSegment& r = raw[root];
    std::vector<std::string> dofs;
    for (int s : chain)
      if (raw[s].dofs() > 0) dofs.push_back(DofNames(raw[s]));
    notes.push_back("segment " + r.name + " (line " + std::to_string(r.line) +
                    ") is salto's root, frame B: the free flight's degrees of freedom in the "
                    "model (" +
                    Join(dofs) +
                    ") are salto's free flight, and the root's RT is "
                    "dropped (salto's space frame is B at take-off)" +
                    (free_dofs < 6
                         ? "; salto's free flight has all 6, the model " + std::to_string(free_dofs)
                         : ""));
    for (size_t k = 0; k + 1 < chain.size(); ++k)
      notes.push_back("segment " + raw[chain[k]].name + " (line " +
                      std::to_string(raw[chain[k]].line) + ", mass 0, " + Dofs(raw[chain[k]]) +
                      ") is dropped: its degrees of freedom are part of the free flight");
  }
  for (const auto& s : reflected)
    notes.push_back("segment " + s +
                    ": the RT's rotation block is a reflection (determinant -1); salto flips "
                    "the z axis of the frames that inherit it to keep every frame proper "
                    "(centres of mass, inertias and axes re-expressed; mass properties "
                    "unchanged)");
  if (!merged.empty())
    notes.push_back(
        "massless joint segments merged into their child (coordinates kept in "
        "order, named as in the file): " +
        Join(merged));
  if (!folded.empty())
    notes.push_back("massless segments without degrees of freedom folded into their parent: " +
                    Join(folded));
  std::vector<std::string> default_mass;
  for (const Node& node : nodes)
    if (node.alive && !raw[node.raw].mass_given) default_mass.push_back(raw[node.raw].name);
  if (!default_mass.empty())
    notes.push_back("no mass line, so biorbd's default of 1e-8 kg (kept): " + Join(default_mass));
  int meshes = 0, limits = 0;
  for (const auto& r : raw) meshes += r.mesh, limits += r.limits;
  if (model.markers > 0)
    notes.push_back(std::to_string(model.markers) + " marker" + (model.markers > 1 ? "s" : "") +
                    " ignored (salto has no markers)");
  if (meshes > 0)
    notes.push_back("the meshes of " + std::to_string(meshes) + " segment" +
                    (meshes > 1 ? "s" : "") + " ignored (visual only)");
  if (limits > 0)
    notes.push_back("the ranges and joint dampings of " + std::to_string(limits) + " segment" +
                    (limits > 1 ? "s" : "") +
                    " ignored (salto's coordinates follow prescribed motions)");
  for (const auto& [k, count] : model.skipped_blocks)
    notes.push_back(std::to_string(count) + " " + k + " block" + (count > 1 ? "s" : "") +
                    " ignored");
  notes.insert(notes.end(), model.notes.begin(), model.notes.end());
  if (model.expressions > 0)
    notes.push_back(fmt::format(
        "{} number{} written as expressions or variables (first at line {}) evaluated in full "
        "double precision; biorbd rounds variables, pi and every operator result (e exponents "
        "too) to 6 decimals, which changes {} of them here{}",
        model.expressions, model.expressions > 1 ? "s" : "", model.expression_line,
        model.rounded == 0 ? std::string("none") : std::to_string(model.rounded),
        model.rounded == 0 ? "" : fmt::format(", by up to {:.3g}", model.rounding)));
  return body;
}

// ---------------------------------------------------------------------------------------------
// The writer.

// Shortest round-trip digits in positional notation: biorbd takes an e exponent for an operator
// and rounds its result to 6 decimals, but reads plain decimals exactly.
std::string Decimal(double x) {
  if (x == 0) return std::signbit(x) ? "-0" : "0";
  const std::string s = Shortest(x);
  const size_t e = s.find('e');
  if (e == std::string::npos) return s;
  const bool negative = s[0] == '-';
  const std::string mantissa = s.substr(negative ? 1 : 0, e - (negative ? 1 : 0));
  int exponent = 0;
  const char* first = s.data() + e + 1;
  if (*first == '+') ++first;
  std::from_chars(first, s.data() + s.size(), exponent);
  std::string digits;
  int point = 0;  // digits before the decimal point
  for (char c : mantissa) {
    if (c == '.') {
      point = static_cast<int>(digits.size());
    } else {
      digits += c;
    }
  }
  if (mantissa.find('.') == std::string::npos) point = static_cast<int>(digits.size());
  point += exponent;
  std::string out = negative ? "-" : "";
  const int size = static_cast<int>(digits.size());
  if (point <= 0) return out + "0." + std::string(-point, '0') + digits;
  if (point >= size) return out + digits + std::string(point - size, '0');
  return out + digits.substr(0, point) + "." + digits.substr(point);
}

// A name as one .bioMod word: letters, digits and _ . - kept, anything else _; never a name
// the reader takes for the world.
std::string WordName(const std::string& name) {
  std::string out;
  for (char c : name)
    out +=
        std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '.' || c == '-' ? c : '_';
  if (out.empty()) out = "segment";
  if (Lower(out) == "root" || Lower(out) == "base") out += "_";
  return out;
}

// Text for a // comment: one line, printable.
std::string CommentText(const std::string& s) {
  std::string out;
  for (char c : s) out += static_cast<unsigned char>(c) < 0x20 || c == 0x7F ? ' ' : c;
  return out;
}

// A rotation Q whose columns e_l of the chosen letters are the given pairwise perpendicular unit
// axes (Q e_l = u), and those letters; of the candidates the one nearest the identity, so that
// signed frame axes give a signed permutation (exact) and x, y, z give Q = 1.
std::pair<Eigen::Matrix3d, std::string> AxesFrame(const std::vector<Eigen::Vector3d>& u) {
  Eigen::Matrix3d best = Eigen::Matrix3d::Identity();
  std::string best_letters;
  double best_distance = 1e300;
  std::vector<int> perm = {0, 1, 2};
  do {
    Eigen::Matrix3d Q = Eigen::Matrix3d::Zero();
    if (u.size() == 1) {
      // the smallest rotation taking e_l to u (l = perm[0]); skip near-opposite axes
      const Eigen::Vector3d e = Eigen::Vector3d::Unit(perm[0]);
      const double c = e.dot(u[0]);
      if (c < -0.9 || perm[1] != (perm[0] + 1) % 3) continue;
      const Eigen::Vector3d v = e.cross(u[0]);
      Eigen::Matrix3d V;
      V << 0, -v.z(), v.y(), v.z(), 0, -v.x(), -v.y(), v.x(), 0;
      Q = Eigen::Matrix3d::Identity() + V + V * V / (1 + c);
    } else {
      Q.col(perm[0]) = u[0];
      Q.col(perm[1]) = u[1];
      if (u.size() == 3) {
        Q.col(perm[2]) = u[2];
        if (Q.determinant() < 0) continue;
      } else {
        // e_l3 = +-(e_l1 x e_l2): keep the sign that makes Q proper
        const double sign = Eigen::Vector3d::Unit(perm[0])
                                .cross(Eigen::Vector3d::Unit(perm[1]))
                                .dot(Eigen::Vector3d::Unit(perm[2]));
        Q.col(perm[2]) = sign * u[0].cross(u[1]);
      }
    }
    const double distance = (Q - Eigen::Matrix3d::Identity()).norm();
    if (distance < best_distance) {
      best_distance = distance;
      best = Q;
      best_letters.clear();
      for (size_t i = 0; i < u.size(); ++i) best_letters += static_cast<char>('x' + perm[i]);
    }
  } while (std::next_permutation(perm.begin(), perm.end()));
  return {best, best_letters};
}

void WriteMatrixRt(std::string* out, const Eigen::Matrix3d& R, const Eigen::Vector3d& p) {
  *out += "\trtinmatrix 1\n\trt\n";
  for (int r = 0; r < 3; ++r)
    *out += fmt::format("\t\t{} {} {} {}\n", Decimal(R(r, 0)), Decimal(R(r, 1)), Decimal(R(r, 2)),
                        Decimal(p(r)));
  *out += "\t\t0 0 0 1\n";
}

void WriteMassProperties(std::string* out, double mass, const Eigen::Vector3d& com,
                         const Eigen::Matrix3d& I) {
  *out += fmt::format("\tmass {}\n\tcom {} {} {}\n\tinertia\n", Decimal(mass), Decimal(com.x()),
                      Decimal(com.y()), Decimal(com.z()));
  for (int r = 0; r < 3; ++r)
    *out += fmt::format("\t\t{} {} {}\n", Decimal(I(r, 0)), Decimal(I(r, 1)), Decimal(I(r, 2)));
}

}  // namespace

BiomodBody ParseBiomod(const std::string& text, const std::string& name,
                       const BiomodOptions& options) {
  const Eigen::Matrix3d M = AxesMap(options, name);
  if (text.size() > kMaxFileBytes)
    throw DiveFileError(name, 0, "(file)",
                        "larger than 8 MiB; a .bioMod model is text of a few kilobytes");
  const RawModel model = Reader(text, name).Read();
  return Convert(model, name, M);
}

BiomodBody LoadBiomod(const std::string& path, const BiomodOptions& options) {
  std::error_code ec;
  std::ifstream in(path, std::ios::binary);
  if (!in || std::filesystem::is_directory(path, ec))
    throw DiveFileError(path, 0, "(file)", "cannot read this file");
  std::string text;
  std::vector<char> chunk(size_t{1} << 16);
  while (in) {
    in.read(chunk.data(), static_cast<std::streamsize>(chunk.size()));
    text.append(chunk.data(), static_cast<size_t>(in.gcount()));
    if (text.size() > kMaxFileBytes)
      throw DiveFileError(path, 0, "(file)",
                          "larger than 8 MiB; a .bioMod model is text of a few kilobytes");
  }
  return ParseBiomod(text, path, options);
}

std::string BiomodText(const BodyModel& body, const std::string& title,
                       const BiomodOptions& options) {
  const Eigen::Matrix3d M = AxesMap(options, "(options)");
  const Eigen::Matrix3d Mt = M.transpose();
  std::string out;
  {
    std::string line;
    for (char c : title + "\n") {
      if (c == '\n' || c == '\r') {
        out += "// " + CommentText(line) + "\n";
        line.clear();
      } else {
        line += c;
      }
    }
  }
  out += fmt::format(
      "// Written by salto in model axes forward {}, left {}. The root's translations and\n"
      "// rotations are salto's free flight; segments of mass 0 carry one rotation of a joint\n"
      "// whose axes no single frame holds. Coordinate names stand as comments.\n"
      "version 4\n",
      options.forward, options.left);

  const int n = body.num_segments();
  std::vector<std::string> names(n);
  std::set<std::string> used;
  auto unique = [&](const std::string& want) {
    std::string name = want;
    for (int k = 2; used.count(name); ++k) name = want + "_" + std::to_string(k);
    used.insert(name);
    return name;
  };
  std::vector<Eigen::Matrix3d> frame(n, Eigen::Matrix3d::Identity());  // Q: written = S Q
  for (int i = 0; i < n; ++i) {
    const Segment& s = body.segment(i);
    names[i] = unique(WordName(s.name));
    // the segment in the model's axes
    Eigen::Matrix3d R = Mt * s.R_PJ0 * M;
    Eigen::Vector3d p = Mt * s.p_PoSo_P;
    const Eigen::Vector3d com = Mt * s.p_SoScm_S;
    const Eigen::Matrix3d I = Mt * s.I_Scm_S * M;
    std::vector<Eigen::Vector3d> axes;
    for (const auto& a : s.axes) axes.push_back(Mt * a);
    out += "\n";
    if (s.parent < 0) {
      out += fmt::format(
          "segment {}\n\t// salto's root, frame B: these degrees of freedom are the free flight\n"
          "\ttranslations xyz\n\trotations xyz\n",
          names[i]);
      WriteMassProperties(&out, s.mass, com, I);
      out += "endsegment\n";
      continue;
    }
    // relative to the parent as written
    R = frame[s.parent].transpose() * R;
    p = frame[s.parent].transpose() * p;
    // consecutive coordinates whose axes are pairwise perpendicular share one frame
    std::vector<std::vector<int>> groups;
    for (int j = 0; j < static_cast<int>(axes.size()); ++j) {
      bool fits = !groups.empty();
      if (fits)
        for (int g : groups.back()) fits = fits && std::abs(axes[g].dot(axes[j])) <= kAxisSlack;
      if (fits) {
        groups.back().push_back(j);
      } else {
        groups.push_back({j});
      }
    }
    std::string parent = names[s.parent];
    Eigen::Matrix3d Q_previous = Eigen::Matrix3d::Identity();
    Eigen::Matrix3d R_next = R;  // RT rotation of the next written segment
    Eigen::Vector3d p_next = p;
    std::string letters, comment;
    for (size_t g = 0; g < groups.size(); ++g) {
      std::vector<Eigen::Vector3d> u;
      std::vector<std::string> coordinate_names;
      for (int j : groups[g]) {
        u.push_back(axes[j]);
        coordinate_names.push_back(CommentText(body.coordinate(s.first_coordinate + j).name));
      }
      const auto [Q, l] = AxesFrame(u);
      R_next = (g == 0 ? R : Q_previous.transpose()) * Q;
      letters = l;
      comment = Join(coordinate_names);
      if (g + 1 < groups.size()) {
        const std::string name = unique(names[i] + "_joint" + std::to_string(g + 1));
        out += fmt::format(
            "segment {}\n\t// mass 0: one part of the joint of {}, merged into it when read\n"
            "\tparent {}\n",
            name, names[i], parent);
        WriteMatrixRt(&out, R_next, p_next);
        out += fmt::format("\trotations {}  // {}\n\tmass 0\nendsegment\n\n", letters, comment);
        parent = name;
        p_next = Eigen::Vector3d::Zero();
      }
      Q_previous = Q;
    }
    frame[i] = Q_previous;
    const Eigen::Matrix3d& Q = Q_previous;
    out += fmt::format("segment {}\n\tparent {}\n", names[i], parent);
    WriteMatrixRt(&out, R_next, p_next);
    if (!letters.empty()) out += fmt::format("\trotations {}  // {}\n", letters, comment);
    WriteMassProperties(&out, s.mass, Q.transpose() * com, Q.transpose() * I * Q);
    out += "endsegment\n";
  }
  return out;
}

}  // namespace salto::io
