#pragma once
/// @file tokens.hpp
/// Tokens of one journal command, and the cursor command handlers read their arguments with.
#include <initializer_list>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace hexloom::journal {

struct Token {
  std::string text;     ///< as written (quotes removed for strings)
  bool quoted = false;  ///< came from '...' or "..."
  [[nodiscard]] bool is_number() const;
  [[nodiscard]] double number() const;  ///< C or Fortran form (1d3); throws if not a number
  [[nodiscard]] std::string lower() const;
};

/// Split a command (APREPRO already substituted, comment already removed) into tokens. Commas
/// separate like blanks (outside quotes); '(' and ')' are tokens of their own. Throws JournalError on an unterminated string.
std::vector<Token> tokenize(std::string_view line);

/// Remove a trailing `#` comment (outside quotes). @return the command part.
std::string strip_comment(std::string_view line);

/// Case-insensitive: is `tok` a prefix of `word` (and non-empty)?
bool is_prefix(std::string_view tok, std::string_view word);

/// Levenshtein distance, for "did you mean" suggestions.
std::size_t edit_distance(std::string_view a, std::string_view b);

/// Argument cursor over the tokens after the command words.
class Args {
 public:
  Args(std::vector<Token> toks, std::string command) : toks_(std::move(toks)), command_(std::move(command)) {}
  [[nodiscard]] bool done() const { return pos_ >= toks_.size(); }
  [[nodiscard]] const Token& peek(std::size_t ahead = 0) const;
  [[nodiscard]] bool has(std::size_t ahead = 0) const { return pos_ + ahead < toks_.size(); }
  const Token& next();
  void back() { if (pos_ > 0) --pos_; }
  [[nodiscard]] std::size_t position() const { return pos_; }
  void seek(std::size_t p) { pos_ = p; }
  /// If the next token abbreviates exactly one of `words`, consume it and return its index; -1 if none.
  /// Throws when it abbreviates several (and none exactly). Quoted tokens never match.
  int choose(std::initializer_list<std::string_view> words);
  /// Consume the next token if it abbreviates `word`.
  bool accept(std::string_view word) { return choose({word}) == 0; }
  /// Require the keyword.
  void expect(std::string_view word);
  /// Next token as a number; `what` names it in the error.
  double number(std::string_view what);
  int integer(std::string_view what);
  /// Optional number: consumed only when the next token is numeric.
  std::optional<double> maybe_number();
  /// Next token as a (quoted or bare) string.
  std::string string(std::string_view what);
  /// Error for an unexpected token (or trailing garbage).
  [[noreturn]] void unexpected(std::string_view expected = {}) const;
  /// Throw unless all tokens were consumed.
  void finish() const;
  [[nodiscard]] const std::string& command() const { return command_; }
  [[nodiscard]] const std::vector<Token>& tokens() const { return toks_; }

 private:
  std::vector<Token> toks_;
  std::size_t pos_ = 0;
  std::string command_;
};

}  // namespace hexloom::journal
