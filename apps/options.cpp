// Checks of option values with messages a user can act on (apps/command.hpp).
#include <fmt/format.h>

#include <charconv>
#include <cmath>
#include <string>
#include <vector>

#include "command.hpp"

namespace salto::cli {
namespace {

// A value as a message shows it: quoted, cut after 60 bytes, control and non-ASCII bytes as
// \xNN, so that a message stays one printable line whatever the argument held.
std::string Shown(const std::string& text) {
  constexpr size_t kMaxShown = 60;
  std::string s = "'";
  for (size_t i = 0; i < text.size() && i < kMaxShown; ++i) {
    const unsigned char c = static_cast<unsigned char>(text[i]);
    if (c < 0x20 || c >= 0x7f)
      s += fmt::format("\\x{:02X}", c);
    else
      s += static_cast<char>(c);
  }
  if (text.size() > kMaxShown) s += "...";
  return s + "'";
}

std::string Trimmed(const std::string& text) {
  const size_t a = text.find_first_not_of(" \t");
  if (a == std::string::npos) return "";
  return text.substr(a, text.find_last_not_of(" \t") + 1 - a);
}

}  // namespace

CLI::Validator NumberIn(double lo, double hi) {
  return CLI::Validator(
      [lo, hi](std::string& input) {
        double x = 0;
        if (CLI::detail::lexical_cast(input, x) && x >= lo && x <= hi) return std::string();
        return fmt::format("found {}; expected a number from {} to {}", Shown(input), lo, hi);
      },
      fmt::format("in [{}, {}]", lo, hi));
}

CLI::Validator WholeNumberIn(int lo, int hi) {
  return CLI::Validator(
      [lo, hi](std::string& input) {
        // decimal only: CLI11 would read 010 as octal 8 and 0x10 as 16; the value passed on is
        // rewritten in plain decimal, so that CLI11's own conversion reads it as written
        const std::string text = Trimmed(input);
        // from_chars takes a minus sign but no plus sign: one leading + is skipped here
        const bool plus = text.starts_with('+') && !text.starts_with("+-");
        const char* begin = text.data() + (plus ? 1 : 0);
        const char* end = text.data() + text.size();
        int n = 0;
        const auto [stop, error] = std::from_chars(begin, end, n, 10);
        if (begin != end && error == std::errc() && stop == end && n >= lo && n <= hi) {
          input = std::to_string(n);
          return std::string();
        }
        return fmt::format("found {}; expected a whole number from {} to {}", Shown(input), lo, hi);
      },
      fmt::format("in [{}, {}]", lo, hi));
}

std::vector<double> ReadNumberList(const std::string& text, int count, const std::string& names,
                                   std::string* problem) {
  const std::string needs = fmt::format("needs {} numbers {} separated by commas", count, names);
  std::vector<std::string> items;
  for (size_t from = 0;;) {
    const size_t comma = text.find(',', from);
    items.push_back(Trimmed(text.substr(from, comma - from)));
    if (comma == std::string::npos) break;
    from = comma + 1;
  }
  if (static_cast<int>(items.size()) != count) {
    *problem = fmt::format("{}; found {} in {}", needs, items.size(), Shown(text));
    return {};
  }
  std::vector<double> numbers;
  for (size_t i = 0; i < items.size(); ++i) {
    double x = 0;
    if (items[i].empty()) {
      *problem = fmt::format("{}; number {} of {} is missing", needs, i + 1, Shown(text));
      return {};
    }
    if (!CLI::detail::lexical_cast(items[i], x)) {
      *problem = fmt::format("{}; {} in {} is not a number", needs, Shown(items[i]), Shown(text));
      return {};
    }
    if (!std::isfinite(x)) {
      *problem = fmt::format("{}; {} in {} is not finite", needs, Shown(items[i]), Shown(text));
      return {};
    }
    numbers.push_back(x);
  }
  return numbers;
}

CLI::Validator NumberList(int count, const std::string& names) {
  return CLI::Validator(
      [count, names](std::string& input) {
        std::string problem;
        ReadNumberList(input, count, names, &problem);
        return problem;
      },
      "");
}

}  // namespace salto::cli
