#include "hexloom/journal/tokens.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdlib>

#include "hexloom/core/error.hpp"

namespace hexloom::journal {

namespace {
/// Length of a typographic opening quote at `i` (‘ or “, as printed in the CUBIT manual), else 0;
/// `close` receives the matching closing quote.
std::size_t typographic_open(std::string_view line, std::size_t i, std::string_view& close) {
  if (line.compare(i, 3, "\u2018") == 0) { close = "\u2019"; return 3; }
  if (line.compare(i, 3, "\u201C") == 0) { close = "\u201D"; return 3; }
  return 0;
}

bool parse_number(const std::string& s, double& out) {
  if (s.empty()) return false;
  std::string t = s;
  // Fortran exponent letters d/D become e
  for (char& c : t)
    if (c == 'd' || c == 'D') c = 'e';
  const char* b = t.c_str();
  char* e = nullptr;
  out = std::strtod(b, &e);
  if (e != b + t.size()) return false;
  // reject words like "inf"/"nan" and hex forms
  char c0 = t[0] == '-' || t[0] == '+' ? (t.size() > 1 ? t[1] : 0) : t[0];
  return std::isdigit(static_cast<unsigned char>(c0)) || c0 == '.';
}
}  // namespace

bool Token::is_number() const {
  double d;
  return !quoted && parse_number(text, d);
}
double Token::number() const {
  double d = 0;
  if (quoted || !parse_number(text, d)) throw JournalError(fmt::format("'{}' is not a number", text));
  return d;
}
std::string Token::lower() const {
  std::string s = text;
  for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

std::string strip_comment(std::string_view line) {
  char quote = 0;
  for (std::size_t i = 0; i < line.size(); ++i) {
    char c = line[i];
    if (quote) {
      if (c == quote) quote = 0;
    } else if (c == '"' || c == '\'') {
      quote = c;
    } else if (std::string_view close; typographic_open(line, i, close) > 0) {
      std::size_t e = line.find(close, i + 3);
      if (e == std::string_view::npos) return std::string(line);
      i = e + close.size() - 1;
    } else if (c == '#') {
      return std::string(line.substr(0, i));
    }
  }
  return std::string(line);
}

std::vector<Token> tokenize(std::string_view line) {
  std::vector<Token> out;
  std::size_t i = 0;
  while (i < line.size()) {
    char c = line[i];
    if (std::isspace(static_cast<unsigned char>(c)) || c == ',') { ++i; continue; }
    if (c == '(' || c == ')') {  // parentheses of entity lists: `face in (surface with not is_merged)`
      out.push_back({std::string(1, c), false});
      ++i;
      continue;
    }
    if (c == '"' || c == '\'') {
      std::size_t e = line.find(c, i + 1);
      if (e == std::string_view::npos) throw JournalError(fmt::format("unterminated string starting at {}", line.substr(i)));
      out.push_back({std::string(line.substr(i + 1, e - i - 1)), true});
      i = e + 1;
      continue;
    }
    if (std::string_view close; typographic_open(line, i, close) > 0) {
      std::size_t e = line.find(close, i + 3);
      if (e == std::string_view::npos) throw JournalError(fmt::format("unterminated string starting at {}", line.substr(i)));
      out.push_back({std::string(line.substr(i + 3, e - i - 3)), true});
      i = e + close.size();
      continue;
    }
    std::size_t b = i;
    std::string_view unused;
    while (i < line.size() && !std::isspace(static_cast<unsigned char>(line[i])) && line[i] != ',' && line[i] != '"' &&
           line[i] != '\'' && line[i] != '(' && line[i] != ')' && typographic_open(line, i, unused) == 0)
      ++i;
    out.push_back({std::string(line.substr(b, i - b)), false});
  }
  return out;
}

bool is_prefix(std::string_view tok, std::string_view word) {
  if (tok.empty() || tok.size() > word.size()) return false;
  for (std::size_t i = 0; i < tok.size(); ++i)
    if (std::tolower(static_cast<unsigned char>(tok[i])) != std::tolower(static_cast<unsigned char>(word[i]))) return false;
  return true;
}

std::size_t edit_distance(std::string_view a, std::string_view b) {
  std::vector<std::size_t> d(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) d[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t prev = d[0];
    d[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      std::size_t cur = d[j];
      bool same = std::tolower(static_cast<unsigned char>(a[i - 1])) == std::tolower(static_cast<unsigned char>(b[j - 1]));
      d[j] = std::min({d[j] + 1, d[j - 1] + 1, prev + (same ? 0 : 1)});
      prev = cur;
    }
  }
  return d[b.size()];
}

const Token& Args::peek(std::size_t ahead) const {
  static const Token empty;
  return pos_ + ahead < toks_.size() ? toks_[pos_ + ahead] : empty;
}
const Token& Args::next() {
  if (done()) unexpected();
  return toks_[pos_++];
}

int Args::choose(std::initializer_list<std::string_view> words) {
  if (done() || peek().quoted) return -1;
  const std::string& t = peek().text;
  int found = -1, count = 0, i = 0;
  std::vector<std::string_view> hits;
  for (std::string_view w : words) {
    if (t.size() == w.size() && is_prefix(t, w)) { found = i; count = 1; hits = {w}; break; }
    if (is_prefix(t, w)) { found = i; ++count; hits.push_back(w); }
    ++i;
  }
  if (count == 0) return -1;
  if (count > 1) {
    std::string list;
    for (auto h : hits) { if (!list.empty()) list += ", "; list += std::string(h); }
    throw JournalError(fmt::format("{}: '{}' is ambiguous ({})", command_, t, list));
  }
  ++pos_;
  return found;
}

void Args::expect(std::string_view word) {
  if (!accept(word)) unexpected(fmt::format("'{}'", word));
}

double Args::number(std::string_view what) {
  if (done()) throw JournalError(fmt::format("{}: missing value for {}", command_, what));
  const Token& t = peek();
  if (!t.is_number()) throw JournalError(fmt::format("{}: {} must be a number, got '{}'", command_, what, t.text));
  ++pos_;
  return t.number();
}

int Args::integer(std::string_view what) {
  double d = number(what);
  if (d != std::floor(d) || std::abs(d) > 2e9) {
    --pos_;
    throw JournalError(fmt::format("{}: {} must be an integer, got '{}'", command_, what, peek().text));
  }
  return static_cast<int>(d);
}

std::optional<double> Args::maybe_number() {
  if (!done() && peek().is_number()) return toks_[pos_++].number();
  return std::nullopt;
}

std::string Args::string(std::string_view what) {
  if (done()) throw JournalError(fmt::format("{}: missing {}", command_, what));
  return toks_[pos_++].text;
}

void Args::unexpected(std::string_view expected) const {
  if (done())
    throw JournalError(expected.empty() ? fmt::format("{}: incomplete command", command_)
                                        : fmt::format("{}: missing {}", command_, expected));
  throw JournalError(expected.empty() ? fmt::format("{}: unexpected '{}'", command_, peek().text)
                                      : fmt::format("{}: expected {}, got '{}'", command_, expected, peek().text));
}

void Args::finish() const {
  if (!done()) unexpected();
}

}  // namespace hexloom::journal
