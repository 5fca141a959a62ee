#pragma once
/// @file aprepro.hpp
/// The APREPRO subset used in CUBIT journals: `{expr}` substitution, `#{x = 2}` definitions,
/// arithmetic, comparison, logic, math functions, string variables, model queries (`Id("volume")`) and the unit
/// systems (`Units('si')` defines m, km, in, ft, s, kg, N, Pa, ...; `0.125~in` multiplies by the unit).
/// An undefined variable is an error (CUBIT only warns and uses 0, which hides typos).
#include <functional>
#include <map>
#include <string>
#include <variant>
#include <vector>

namespace hexloom::journal {

using Value = std::variant<double, std::string>;

class Aprepro {
 public:
  Aprepro();
  /// Evaluate one expression (may assign: `x = 2`, `s = "abc"`). Throws JournalError.
  Value evaluate(const std::string& expr);
  /// Replace every `{expr}` / `${expr}` in a line by its value. Quoted text is substituted too, as APREPRO does.
  std::string substitute(const std::string& line);
  void set(const std::string& name, Value v) { vars_[name] = std::move(v); }
  [[nodiscard]] const Value* find(const std::string& name) const;
  void clear();
  /// Functions supplied by the session (Id("volume"), NumVolumes(), ...): name -> f(args).
  using Function = std::function<Value(const std::vector<Value>&)>;
  void define_function(const std::string& name, Function f) { funcs_[name] = std::move(f); }
  /// Format a number as APREPRO prints it (%.10g).
  static std::string format(const Value& v);

 private:
  std::map<std::string, Value> vars_;
  std::map<std::string, Function> funcs_;
};

}  // namespace hexloom::journal
