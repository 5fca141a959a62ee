// APREPRO expression subset (after the SEACAS APREPRO manual, SAND2008-2866): recursive descent.
#include "hexloom/journal/aprepro.hpp"

#include <fmt/format.h>

#include <cctype>
#include <cmath>
#include <algorithm>
#include <iterator>
#include <set>

#include "hexloom/core/error.hpp"

namespace hexloom::journal {

namespace {

double num(const Value& v, const char* what) {
  if (auto* d = std::get_if<double>(&v)) return *d;
  throw JournalError(fmt::format("aprepro: {} needs a number, got string \"{}\"", what, std::get<std::string>(v)));
}

// ---- APREPRO unit systems ----
// Each system has a unit of length, mass, time and temperature; Units('<system>') defines every unit variable as
// its size in the system's units (so `12.0*km` is 12000 in 'si' and 1.2e6 in 'cgs'). Sizes are the exact SI
// definitions (inch 0.0254 m, pound mass 0.45359237 kg, standard gravity 9.80665 m/s^2, ...).
struct UnitSystem {
  const char* name;
  double length, mass, time, temperature;  ///< the system's unit of each, in SI units (m, kg, s, K)
};
constexpr double kLbm = 0.45359237, kGravity = 9.80665, kFt = 0.3048, kIn = 0.0254;
constexpr double kLbf = kLbm * kGravity;  // 4.4482216152605 N
const UnitSystem kSystems[] = {
    {"si", 1, 1, 1, 1},
    {"cgs", 0.01, 1e-3, 1, 1},
    {"cgs-ev", 0.01, 1e-3, 1, 11604.51812},  // temperature in eV (1 eV / k_B in kelvin)
    {"shock", 0.01, 1e-3, 1e-6, 1},         // cm, g, microsecond: pressure in Mbar, energy in 1e12 erg
    {"ft-lbf-s", kFt, kLbf / kFt, 1, 5.0 / 9.0},   // mass in slugs, temperature in degrees Rankine
    {"ft-lbm-s", kFt, kLbm, 1, 5.0 / 9.0},         // force in poundals
    {"in-lbf-s", kIn, kLbf / kIn, 1, 5.0 / 9.0},   // mass in lbf s^2/in
};
struct UnitDef {
  const char* name;
  double si;                   ///< size in SI units
  int length, mass, time, temperature;  ///< dimension exponents
};
const UnitDef kUnits[] = {
    // length
    {"m", 1, 1, 0, 0, 0}, {"meter", 1, 1, 0, 0, 0}, {"cm", 1e-2, 1, 0, 0, 0}, {"centimeter", 1e-2, 1, 0, 0, 0},
    {"mm", 1e-3, 1, 0, 0, 0}, {"millimeter", 1e-3, 1, 0, 0, 0}, {"um", 1e-6, 1, 0, 0, 0},
    {"micrometer", 1e-6, 1, 0, 0, 0}, {"nm", 1e-9, 1, 0, 0, 0}, {"km", 1e3, 1, 0, 0, 0},
    {"kilometer", 1e3, 1, 0, 0, 0}, {"in", kIn, 1, 0, 0, 0}, {"inch", kIn, 1, 0, 0, 0}, {"ft", kFt, 1, 0, 0, 0},
    {"foot", kFt, 1, 0, 0, 0}, {"yd", 0.9144, 1, 0, 0, 0}, {"yard", 0.9144, 1, 0, 0, 0},
    {"mi", 1609.344, 1, 0, 0, 0}, {"mile", 1609.344, 1, 0, 0, 0}, {"mil", kIn * 1e-3, 1, 0, 0, 0},
    // time
    {"s", 1, 0, 0, 1, 0}, {"sec", 1, 0, 0, 1, 0}, {"second", 1, 0, 0, 1, 0}, {"ms", 1e-3, 0, 0, 1, 0},
    {"us", 1e-6, 0, 0, 1, 0}, {"ns", 1e-9, 0, 0, 1, 0}, {"minute", 60, 0, 0, 1, 0}, {"hr", 3600, 0, 0, 1, 0},
    {"hour", 3600, 0, 0, 1, 0}, {"day", 86400, 0, 0, 1, 0}, {"yr", 365.25 * 86400, 0, 0, 1, 0},
    {"year", 365.25 * 86400, 0, 0, 1, 0},
    // mass
    {"kg", 1, 0, 1, 0, 0}, {"kilogram", 1, 0, 1, 0, 0}, {"g", 1e-3, 0, 1, 0, 0}, {"gram", 1e-3, 0, 1, 0, 0},
    {"mg", 1e-6, 0, 1, 0, 0}, {"lbm", kLbm, 0, 1, 0, 0}, {"slug", kLbf / kFt, 0, 1, 0, 0},
    {"lbfs2pin", kLbf / kIn, 0, 1, 0, 0},
    // temperature
    {"degK", 1, 0, 0, 0, 1}, {"kelvin", 1, 0, 0, 0, 1}, {"degR", 5.0 / 9.0, 0, 0, 0, 1},
    {"rankine", 5.0 / 9.0, 0, 0, 0, 1},
    // velocity, acceleration
    {"mps", 1, 1, 0, -1, 0}, {"fps", kFt, 1, 0, -1, 0}, {"ips", kIn, 1, 0, -1, 0}, {"kph", 1 / 3.6, 1, 0, -1, 0},
    {"mph", 1609.344 / 3600, 1, 0, -1, 0}, {"ga", kGravity, 1, 0, -2, 0},
    // force
    {"N", 1, 1, 1, -2, 0}, {"newton", 1, 1, 1, -2, 0}, {"dyne", 1e-5, 1, 1, -2, 0}, {"lbf", kLbf, 1, 1, -2, 0},
    {"kip", 1e3 * kLbf, 1, 1, -2, 0}, {"kgf", kGravity, 1, 1, -2, 0}, {"pdl", kLbm * kFt, 1, 1, -2, 0},
    {"poundal", kLbm * kFt, 1, 1, -2, 0},
    // pressure, stress
    {"Pa", 1, -1, 1, -2, 0}, {"pascal", 1, -1, 1, -2, 0}, {"kPa", 1e3, -1, 1, -2, 0}, {"MPa", 1e6, -1, 1, -2, 0},
    {"GPa", 1e9, -1, 1, -2, 0}, {"bar", 1e5, -1, 1, -2, 0}, {"kbar", 1e8, -1, 1, -2, 0},
    {"Mbar", 1e11, -1, 1, -2, 0}, {"atm", 101325, -1, 1, -2, 0}, {"torr", 101325.0 / 760, -1, 1, -2, 0},
    {"psi", kLbf / (kIn * kIn), -1, 1, -2, 0}, {"ksi", 1e3 * kLbf / (kIn * kIn), -1, 1, -2, 0},
    {"psf", kLbf / (kFt * kFt), -1, 1, -2, 0},
    // energy, power
    {"J", 1, 2, 1, -2, 0}, {"joule", 1, 2, 1, -2, 0}, {"erg", 1e-7, 2, 1, -2, 0}, {"ftlbf", kLbf * kFt, 2, 1, -2, 0},
    {"calorie", 4.184, 2, 1, -2, 0}, {"kcal", 4184, 2, 1, -2, 0}, {"W", 1, 2, 1, -3, 0}, {"watt", 1, 2, 1, -3, 0},
    {"kW", 1e3, 2, 1, -3, 0}, {"hp", 550 * kLbf * kFt, 2, 1, -3, 0},
    // volume
    {"liter", 1e-3, 3, 0, 0, 0}, {"gal", 3.785411784e-3, 3, 0, 0, 0},
};

bool is_unit_name(const std::string& n) {
  return std::any_of(std::begin(kUnits), std::end(kUnits), [&](const UnitDef& u) { return n == u.name; });
}

/// Units('<system>'): define the unit variables. The system name is case-insensitive; 'in-lbf' is 'in-lbf-s'.
bool define_units(const std::string& system, std::map<std::string, Value>& vars, std::string& err) {
  std::string want;
  for (char c : system) want += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  if (want == "in-lbf" || want == "ft-lbf" || want == "ft-lbm") want += "-s";
  const UnitSystem* sys = nullptr;
  for (const UnitSystem& u : kSystems)
    if (want == u.name) sys = &u;
  if (!sys) {
    std::string names;
    for (const UnitSystem& u : kSystems) {
      if (!names.empty()) names += ", ";
      names += fmt::format("'{}'", u.name);
    }
    err = fmt::format("aprepro: Units('{}'): unknown unit system (known: {})", system, names);
    return false;
  }
  for (const UnitDef& u : kUnits)
    vars[u.name] = u.si / (std::pow(sys->length, u.length) * std::pow(sys->mass, u.mass) *
                           std::pow(sys->time, u.time) * std::pow(sys->temperature, u.temperature));
  return true;
}

class Parser {
 public:
  Parser(const std::string& s, std::map<std::string, Value>& vars, std::map<std::string, Aprepro::Function>& funcs)
      : s_(s), vars_(vars), funcs_(funcs) {}

  Value parse() {
    Value v = assignment();
    skip();
    if (p_ != s_.size()) fail(fmt::format("unexpected '{}'", s_.substr(p_)));
    return v;
  }

 private:
  [[noreturn]] void fail(const std::string& m) const {
    throw JournalError(fmt::format("aprepro: {} in '{{{}}}'", m, s_));
  }
  void skip() {
    while (p_ < s_.size() && std::isspace(static_cast<unsigned char>(s_[p_]))) ++p_;
  }
  bool eat(const char* tok) {
    skip();
    std::size_t n = std::char_traits<char>::length(tok);
    if (s_.compare(p_, n, tok) == 0) {
      // do not split '==' into '=' or '<=' into '<'
      if (n == 1 && (tok[0] == '=' || tok[0] == '<' || tok[0] == '>' || tok[0] == '!') && p_ + 1 < s_.size() &&
          s_[p_ + 1] == '=')
        return false;
      if (n == 1 && tok[0] == '*' && p_ + 1 < s_.size() && s_[p_ + 1] == '*') return false;
      p_ += n;
      return true;
    }
    return false;
  }
  static bool ident_start(char c) { return std::isalpha(static_cast<unsigned char>(c)) || c == '_'; }
  static bool ident_char(char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_'; }

  Value assignment() {
    skip();
    std::size_t save = p_;
    if (p_ < s_.size() && ident_start(s_[p_])) {
      std::size_t b = p_;
      while (p_ < s_.size() && ident_char(s_[p_])) ++p_;
      std::string name = s_.substr(b, p_ - b);
      if (eat("=")) {
        Value v = assignment();
        vars_[name] = v;
        return v;
      }
    }
    p_ = save;
    return ternary();
  }
  Value ternary() {
    Value c = logic_or();
    if (eat("?")) {
      Value a = assignment();
      if (!eat(":")) fail("expected ':'");
      Value b = assignment();
      return num(c, "'?'") != 0 ? a : b;
    }
    return c;
  }
  Value logic_or() {
    Value a = logic_and();
    while (eat("||")) { Value b = logic_and(); a = (num(a, "||") != 0 || num(b, "||") != 0) ? 1.0 : 0.0; }
    return a;
  }
  Value logic_and() {
    Value a = comparison();
    while (eat("&&")) { Value b = comparison(); a = (num(a, "&&") != 0 && num(b, "&&") != 0) ? 1.0 : 0.0; }
    return a;
  }
  Value comparison() {
    Value a = additive();
    for (;;) {
      const char* ops[] = {"==", "!=", "<=", ">=", "<", ">"};
      int op = -1;
      for (int i = 0; i < 6 && op < 0; ++i)
        if (eat(ops[i])) op = i;
      if (op < 0) return a;
      Value b = additive();
      bool r;
      if (a.index() != b.index()) fail("comparison of a string with a number");
      if (auto* sa = std::get_if<std::string>(&a)) {
        const std::string& sb = std::get<std::string>(b);
        int c = sa->compare(sb);
        r = op == 0 ? c == 0 : op == 1 ? c != 0 : op == 2 ? c <= 0 : op == 3 ? c >= 0 : op == 4 ? c < 0 : c > 0;
      } else {
        double x = std::get<double>(a), y = std::get<double>(b);
        r = op == 0 ? x == y : op == 1 ? x != y : op == 2 ? x <= y : op == 3 ? x >= y : op == 4 ? x < y : x > y;
      }
      a = r ? 1.0 : 0.0;
    }
  }
  Value additive() {
    Value a = term();
    for (;;) {
      if (eat("+")) {
        Value b = term();
        if (a.index() == 1 && b.index() == 1) a = std::get<std::string>(a) + std::get<std::string>(b);
        else a = num(a, "'+'") + num(b, "'+'");
      } else if (eat("-")) {
        Value b = term();
        a = num(a, "'-'") - num(b, "'-'");
      } else {
        return a;
      }
    }
  }
  Value term() {
    Value a = unary();
    for (;;) {
      // `0.125~in`: APREPRO's unit operator, a product at the level of '*'
      if (eat("*")) a = num(a, "'*'") * num(unary(), "'*'");
      else if (eat("~")) a = num(a, "'~'") * num(unary(), "'~' (units)");
      else if (eat("/")) {
        double d = num(unary(), "'/'");
        if (d == 0) fail("division by zero");
        a = num(a, "'/'") / d;
      } else if (eat("%")) a = std::fmod(num(a, "'%'"), num(unary(), "'%'"));
      else return a;
    }
  }
  Value unary() {
    if (eat("-")) return -num(unary(), "unary '-'");
    if (eat("+")) return num(unary(), "unary '+'");
    if (eat("!")) return num(unary(), "'!'") == 0 ? 1.0 : 0.0;
    return power();
  }
  Value power() {
    Value a = primary();
    if (eat("^") || eat("**")) return std::pow(num(a, "'^'"), num(unary(), "'^'"));
    return a;
  }
  Value primary() {
    skip();
    if (p_ >= s_.size()) fail("unexpected end of expression");
    char c = s_[p_];
    if (c == '(') {
      ++p_;
      Value v = assignment();
      if (!eat(")")) fail("expected ')'");
      return v;
    }
    if (c == '"' || c == '\'') {
      std::size_t e = s_.find(c, p_ + 1);
      if (e == std::string::npos) fail("unterminated string");
      std::string v = s_.substr(p_ + 1, e - p_ - 1);
      p_ = e + 1;
      return v;
    }
    if (std::isdigit(static_cast<unsigned char>(c)) || c == '.') {
      const char* b = s_.c_str() + p_;
      char* e = nullptr;
      double v = std::strtod(b, &e);
      if (e == b) fail("bad number");
      p_ += static_cast<std::size_t>(e - b);
      // Fortran exponent: 1.0d3
      if (p_ < s_.size() && (s_[p_] == 'd' || s_[p_] == 'D')) {
        const char* b2 = s_.c_str() + p_ + 1;
        char* e2 = nullptr;
        long ex = std::strtol(b2, &e2, 10);
        if (e2 != b2) { v *= std::pow(10.0, ex); p_ += 1 + static_cast<std::size_t>(e2 - b2); }
      }
      return v;
    }
    if (ident_start(c)) {
      std::size_t b = p_;
      while (p_ < s_.size() && ident_char(s_[p_])) ++p_;
      std::string name = s_.substr(b, p_ - b);
      if (eat("(")) {
        std::vector<Value> args;
        if (!eat(")")) {
          do { args.push_back(assignment()); } while (eat(","));
          if (!eat(")")) fail("expected ')' after arguments of " + name);
        }
        return call(name, args);
      }
      auto it = vars_.find(name);
      if (it == vars_.end()) {
        if (is_unit_name(name))
          fail(fmt::format("undefined variable '{}' (a unit: call Units('si') or another unit system first)", name));
        fail(fmt::format("undefined variable '{}'", name));
      }
      return it->second;
    }
    fail(fmt::format("unexpected '{}'", c));
  }
  Value call(const std::string& name, const std::vector<Value>& a) {
    auto f = funcs_.find(name);
    if (f != funcs_.end()) return f->second(a);
    if (name == "Units" || name == "units") {
      if (a.size() != 1 || a[0].index() != 1) fail(fmt::format("{}() takes one string, e.g. Units('si')", name));
      std::string err;
      if (!define_units(std::get<std::string>(a[0]), vars_, err)) fail(err);
      return std::string();
    }
    auto need = [&](std::size_t n) {
      if (a.size() != n) fail(fmt::format("{}() takes {} argument{}, got {}", name, n, n == 1 ? "" : "s", a.size()));
    };
    using F1 = double (*)(double);
    static const std::map<std::string, F1> f1 = {
        {"sin", [](double x) { return std::sin(x); }},   {"cos", [](double x) { return std::cos(x); }},
        {"tan", [](double x) { return std::tan(x); }},   {"asin", [](double x) { return std::asin(x); }},
        {"acos", [](double x) { return std::acos(x); }}, {"atan", [](double x) { return std::atan(x); }},
        {"sqrt", [](double x) { return std::sqrt(x); }}, {"abs", [](double x) { return std::fabs(x); }},
        {"exp", [](double x) { return std::exp(x); }},   {"log", [](double x) { return std::log(x); }},
        {"ln", [](double x) { return std::log(x); }},    {"log10", [](double x) { return std::log10(x); }},
        {"floor", [](double x) { return std::floor(x); }}, {"ceil", [](double x) { return std::ceil(x); }},
        {"int", [](double x) { return std::trunc(x); }}, {"nint", [](double x) { return std::round(x); }},
        {"sind", [](double x) { return std::sin(x * M_PI / 180); }},
        {"cosd", [](double x) { return std::cos(x * M_PI / 180); }},
        {"tand", [](double x) { return std::tan(x * M_PI / 180); }},
        {"sinh", [](double x) { return std::sinh(x); }}, {"cosh", [](double x) { return std::cosh(x); }},
        {"tanh", [](double x) { return std::tanh(x); }}};
    if (auto it = f1.find(name); it != f1.end()) {
      need(1);
      double x = num(a[0], name.c_str());
      if ((name == "sqrt") && x < 0) fail("sqrt of a negative number");
      if ((name == "log" || name == "ln" || name == "log10") && x <= 0) fail(name + " of a non-positive number");
      return it->second(x);
    }
    if (name == "pow") { need(2); return std::pow(num(a[0], "pow"), num(a[1], "pow")); }
    if (name == "atan2") { need(2); return std::atan2(num(a[0], "atan2"), num(a[1], "atan2")); }
    if (name == "hypot") { need(2); return std::hypot(num(a[0], "hypot"), num(a[1], "hypot")); }
    if (name == "max" || name == "min") {
      need(2);
      double x = num(a[0], name.c_str()), y = num(a[1], name.c_str());
      return name == "max" ? std::max(x, y) : std::min(x, y);
    }
    if (name == "tostring") { need(1); return Aprepro::format(a[0]); }
    fail(fmt::format("unknown function '{}'", name));
  }

  const std::string& s_;
  std::size_t p_ = 0;
  std::map<std::string, Value>& vars_;
  std::map<std::string, Aprepro::Function>& funcs_;
};

}  // namespace

Aprepro::Aprepro() { clear(); }

void Aprepro::clear() {
  vars_.clear();
  vars_["PI"] = M_PI;
  vars_["PI_2"] = M_PI / 2;
  vars_["TWO_PI"] = 2 * M_PI;
  vars_["E"] = M_E;
  vars_["DEG"] = 180.0 / M_PI;
  vars_["RAD"] = M_PI / 180.0;
}

const Value* Aprepro::find(const std::string& name) const {
  auto it = vars_.find(name);
  return it == vars_.end() ? nullptr : &it->second;
}

Value Aprepro::evaluate(const std::string& expr) { return Parser(expr, vars_, funcs_).parse(); }

std::string Aprepro::format(const Value& v) {
  if (auto* d = std::get_if<double>(&v)) return fmt::format("{:.10g}", *d);
  return std::get<std::string>(v);
}

std::string Aprepro::substitute(const std::string& line) {
  std::string out;
  std::size_t i = 0;
  while (i < line.size()) {
    char c = line[i];
    if (c == '\\' && i + 1 < line.size() && (line[i + 1] == '{' || line[i + 1] == '}')) {
      out += line[i + 1];
      i += 2;
      continue;
    }
    bool dollar = c == '$' && i + 1 < line.size() && line[i + 1] == '{';
    if (c == '{' || dollar) {
      std::size_t b = i + (dollar ? 2 : 1);
      int depth = 1;
      std::size_t j = b;
      char quote = 0;
      for (; j < line.size(); ++j) {
        char d = line[j];
        if (quote) { if (d == quote) quote = 0; continue; }
        if (d == '"' || d == '\'') quote = d;
        else if (d == '{') ++depth;
        else if (d == '}' && --depth == 0) break;
      }
      if (j >= line.size()) throw JournalError("aprepro: '{' without matching '}'");
      out += format(evaluate(line.substr(b, j - b)));
      i = j + 1;
      continue;
    }
    out += c;
    ++i;
  }
  return out;
}

}  // namespace hexloom::journal
