#include "pneuma/base/units.hpp"

#include "pneuma/base/text.hpp"

#include <cctype>
#include <charconv>
#include <cmath>
#include <numbers>

namespace pneuma {

namespace {


constexpr Dimension dim(int m, int kg, int s, int A = 0, int K = 0, int mol = 0, int cd = 0, int rad = 0) {
  return Dimension{{static_cast<std::int8_t>(m), static_cast<std::int8_t>(kg), static_cast<std::int8_t>(s),
                    static_cast<std::int8_t>(A), static_cast<std::int8_t>(K), static_cast<std::int8_t>(mol),
                    static_cast<std::int8_t>(cd), static_cast<std::int8_t>(rad)}};
}

struct Symbol {
  std::string_view name;
  Dimension dim;
  double factor;
  int pow10;
  bool prefixable;
};

constexpr double kPi = std::numbers::pi;

// The gram carries the prefixes of mass (kg = k + g); min, h, d, deg, psi take none.
constexpr Symbol kSymbols[] = {
    {"m", dim(1, 0, 0), 1, 0, true},
    {"g", dim(0, 1, 0), 1, -3, true},
    {"s", dim(0, 0, 1), 1, 0, true},
    {"A", dim(0, 0, 0, 1), 1, 0, true},
    {"K", dim(0, 0, 0, 0, 1), 1, 0, true},
    {"mol", dim(0, 0, 0, 0, 0, 1), 1, 0, true},
    {"cd", dim(0, 0, 0, 0, 0, 0, 1), 1, 0, true},
    {"rad", dim(0, 0, 0, 0, 0, 0, 0, 1), 1, 0, true},
    {"Hz", dim(0, 0, -1), 1, 0, true},
    {"N", dim(1, 1, -2), 1, 0, true},
    {"Pa", dim(-1, 1, -2), 1, 0, true},
    {"J", dim(2, 1, -2), 1, 0, true},
    {"W", dim(2, 1, -3), 1, 0, true},
    {"C", dim(0, 0, 1, 1), 1, 0, true},
    {"V", dim(2, 1, -3, -1), 1, 0, true},
    {"Ohm", dim(2, 1, -3, -2), 1, 0, true},
    {"\xCE\xA9", dim(2, 1, -3, -2), 1, 0, true},  // Ω
    {"l", dim(3, 0, 0), 1, -3, true},
    {"L", dim(3, 0, 0), 1, -3, true},
    {"bar", dim(-1, 1, -2), 1, 5, true},
    {"min", dim(0, 0, 1), 60, 0, false},
    {"h", dim(0, 0, 1), 3600, 0, false},
    {"d", dim(0, 0, 1), 86400, 0, false},
    {"deg", dim(0, 0, 0, 0, 0, 0, 0, 1), kPi / 180, 0, false},
    {"\xC2\xB0", dim(0, 0, 0, 0, 0, 0, 0, 1), kPi / 180, 0, false},  // °
    {"rev", dim(0, 0, 0, 0, 0, 0, 0, 1), 2 * kPi, 0, false},
    {"rpm", dim(0, 0, -1, 0, 0, 0, 0, 1), 2 * kPi / 60, 0, false},
    {"psi", dim(-1, 1, -2), 6894.757293168361, 0, false},  // lbf/in², exact by definition
    {"atm", dim(-1, 1, -2), 101325, 0, false},
    {"%", dim(0, 0, 0), 1, -2, false},
};

struct Prefix {
  std::string_view name;
  int pow10;
};
constexpr Prefix kPrefixes[] =
    {
        {"Y", 24}, {"Z", 21},  {"E", 18},        {"P", 15},        {"T", 12},  {"G", 9},
        {"M", 6},  {"k", 3},   {"h", 2},         {"da", 1},        {"d", -1},  {"c", -2},
        {"m", -3}, {"u", -6},  {"\xC2\xB5", -6}, {"\xCE\xBC", -6},  // µ (micro sign), μ (mu)
        {"n", -9}, {"p", -12}, {"f", -15},       {"a", -18},       {"z", -21}, {"y", -24},
};

struct Named {
  Dimension dim;
  std::string_view name;
};
constexpr Named kNames[] = {
    {dim(0, 0, 0), "dimensionless"},
    {dim(1, 0, 0), "length"},
    {dim(0, 1, 0), "mass"},
    {dim(0, 0, 1), "time"},
    {dim(0, 0, 0, 1), "current"},
    {dim(0, 0, 0, 0, 1), "temperature"},
    {dim(0, 0, 0, 0, 0, 0, 0, 1), "angle"},
    {dim(0, 0, -1), "frequency"},
    {dim(1, 0, -1), "velocity"},
    {dim(1, 0, -2), "acceleration"},
    {dim(0, 0, -1, 0, 0, 0, 0, 1), "angular velocity"},
    {dim(1, 1, -2), "force"},
    {dim(-1, 1, -2), "pressure"},
    {dim(2, 1, -2), "torque or energy"},
    {dim(2, 1, -3), "power"},
    {dim(2, 1, -3, -1), "voltage"},
    {dim(2, 0, 0), "area"},
    {dim(3, 0, 0), "volume"},
    {dim(0, 1, -2), "stiffness"},
    {dim(0, 1, -1), "damping or mass flow"},
    {dim(-2, 1, -2), "cubic stiffness"},
    {dim(2, 1, -2, 0, 0, 0, 0, -1), "rotational stiffness"},
    {dim(2, 1, -1, 0, 0, 0, 0, -1), "rotational damping"},
    {dim(2, 1, 0), "moment of inertia"},
    {dim(-3, 1, 0), "density"},
    {dim(4, -1, 1), "sonic conductance"},
    {dim(2, 0, -2, 0, -1), "specific gas constant"},
};

constexpr int kMaxExponent = 60;  // far beyond any physical unit, well inside int8_t
// The power of ten and the factor are bounded too: a dimensionless quotient ("Ym/m",
// "psi/Pa") raised to powers of powers has no dimension to bound it, and its power of ten
// would pass int (nine nested ^9 of "Ym/m" is 24·9^8) long before any check of the result.
constexpr int kMaxPow10 = 400;  // beyond any double (1e308) on both sides

// a·b^sign; false (a unchanged) when an exponent, the power of ten or the factor would
// leave its bounds
bool times(Unit& a, const Unit& b, int sign) {
  Dimension d;
  for (std::size_t k = 0; k < d.e.size(); ++k) {
    const int e = a.dim.e[k] + sign * b.dim.e[k];
    if (e > kMaxExponent || e < -kMaxExponent) return false;
    d.e[k] = static_cast<std::int8_t>(e);
  }
  const int p = a.pow10 + sign * b.pow10;  // both within ±kMaxPow10: no overflow
  const double f = sign > 0 ? a.factor * b.factor : a.factor / b.factor;
  if (p > kMaxPow10 || p < -kMaxPow10 || !std::isfinite(f) || f == 0.0) return false;
  a.dim = d;
  a.factor = f;
  a.pow10 = p;
  return true;
}

bool is_space(char c) { return c == ' ' || c == '\t'; }

// Recursive descent over the grammar of the header; errors set why_ and stop.
class Parser {
 public:
  explicit Parser(std::string_view s) : s_(s) {}

  std::optional<Unit> run(std::string& why) {
    skip();
    Unit u;
    if (i_ < s_.size() && !expr(u, 0)) {
      why = std::move(why_);
      return std::nullopt;
    }
    skip();
    if (i_ < s_.size()) {
      why = "unexpected '" + std::string(s_.substr(i_, 1)) + "' in unit '" + std::string(s_) + "'";
      return std::nullopt;
    }
    return u;
  }

 private:
  void skip() {
    while (i_ < s_.size() && is_space(s_[i_])) ++i_;
  }
  bool at(std::string_view t) const { return s_.substr(i_, t.size()) == t; }
  bool fail(std::string msg) {
    why_ = std::move(msg);
    return false;
  }

  bool expr(Unit& out, int depth) {
    if (depth > 8) return fail("unit '" + std::string(s_) + "' nests too deep");
    if (!term(out, depth)) return false;
    bool divided = false;
    for (;;) {
      skip();
      int sign = 0;
      if (at("*"))
        sign = 1, i_ += 1;
      else if (at("\xC2\xB7"))
        sign = 1, i_ += 2;  // ·
      else if (at("/"))
        sign = -1, i_ += 1;
      else
        return true;
      if (sign > 0 && divided)
        return fail("unit '" + std::string(s_) + "' is ambiguous: a '*' after a '/'; write a/(b*c) or a*c/b");
      divided = divided || sign < 0;
      skip();
      Unit rhs;
      if (!term(rhs, depth)) return false;
      if (!times(out, rhs, sign)) return fail("unit '" + std::string(s_) + "' has too large a power");
    }
  }

  bool term(Unit& out, int depth) {
    if (!factor(out, depth)) return false;
    int n = 1;
    if (at("\xC2\xB2"))
      n = 2, i_ += 2;  // ²
    else if (at("\xC2\xB3"))
      n = 3, i_ += 2;  // ³
    else if (at("^")) {
      ++i_;
      const bool paren = at("(");
      if (paren) ++i_;
      int v = 0;
      auto [p, ec] = std::from_chars(s_.data() + i_, s_.data() + s_.size(), v);
      if (ec != std::errc() || v < -9 || v > 9 || v == 0)
        return fail("unit '" + std::string(s_) + "': '^' takes a whole power from -9 to 9, not 0");
      i_ = static_cast<std::size_t>(p - s_.data());
      if (paren && !at(")")) return fail("unit '" + std::string(s_) + "': missing ')' after the power");
      if (paren) ++i_;
      n = v;
    }
    if (n == 1) return true;
    const Unit base = out;
    out = Unit{};
    for (int k = 0; k < std::abs(n); ++k)
      if (!times(out, base, n > 0 ? 1 : -1)) return fail("unit '" + std::string(s_) + "' has too large a power");
    return true;
  }

  bool factor(Unit& out, int depth) {
    if (i_ >= s_.size()) return fail("unit '" + std::string(s_) + "' ends where a unit is expected");
    if (at("(")) {
      ++i_;
      skip();
      if (!expr(out, depth + 1)) return false;
      skip();
      if (!at(")")) return fail("unit '" + std::string(s_) + "': missing ')'");
      ++i_;
      return true;
    }
    if (at("1") && (i_ + 1 == s_.size() || !std::isdigit(static_cast<unsigned char>(s_[i_ + 1])))) {
      ++i_;
      out = Unit{};
      return true;
    }
    const std::size_t start = i_;
    while (i_ < s_.size() && symbol_char()) ++i_;
    if (i_ == start)
      return fail("unexpected '" + std::string(s_.substr(i_, 1)) + "' in unit '" + std::string(s_) + "'");
    const std::string_view sym = s_.substr(start, i_ - start);
    if (i_ < s_.size() && std::isdigit(static_cast<unsigned char>(s_[i_])))
      return fail("unit '" + std::string(s_) + "': write a power with '^' (" + std::string(sym) + "^" + s_[i_] + ")");
    if (auto u = lookup(sym)) {
      out = *u;
      return true;
    }
    std::string msg = "unknown unit '" + std::string(sym) + "'";
    for (std::size_t cut = 1; cut < sym.size(); ++cut)  // "Nm": a product without its '*'
      if (lookup(sym.substr(0, cut)) && lookup(sym.substr(cut))) {
        msg += " (a product is written with '*': " + std::string(sym.substr(0, cut)) + "*" +
               std::string(sym.substr(cut)) + ")";
        break;
      }
    return fail(msg);
  }

  bool symbol_char() const {
    const auto c = static_cast<unsigned char>(s_[i_]);
    if (c == 0xC2 && i_ + 1 < s_.size()) {
      const auto d = static_cast<unsigned char>(s_[i_ + 1]);
      if (d == 0xB7 || d == 0xB2 || d == 0xB3) return false;  // ·, ², ³
    }
    return std::isalpha(c) || c == '%' || c == '_' || c >= 0x80;
  }

  static std::optional<Unit> lookup(std::string_view sym) {
    for (const auto& s : kSymbols)
      if (s.name == sym) return Unit{s.dim, s.factor, s.pow10};
    for (const auto& p : kPrefixes)
      if (sym.size() > p.name.size() && sym.substr(0, p.name.size()) == p.name)
        for (const auto& s : kSymbols)
          if (s.prefixable && s.name == sym.substr(p.name.size())) return Unit{s.dim, s.factor, s.pow10 + p.pow10};
    return std::nullopt;
  }

  std::string_view s_;
  std::size_t i_ = 0;
  std::string why_;
};

double pow10(int e) {
  static constexpr double exact[] = {1e0,  1e1,  1e2,  1e3,  1e4,  1e5,  1e6,  1e7,  1e8,  1e9,  1e10, 1e11,
                                     1e12, 1e13, 1e14, 1e15, 1e16, 1e17, 1e18, 1e19, 1e20, 1e21, 1e22};
  if (e >= 0 && e <= 22) return exact[e];
  return std::pow(10.0, e);
}

// x × factor × 10^e, dividing by an exact power of ten rather than multiplying by an
// inexact one: 100 mm is 0.1 m to the last bit.
double scaled(double x, double factor, int e) {
  x *= factor;
  return e >= 0 ? x * pow10(e) : x / pow10(-e);
}

std::string si_form(const Dimension& d) {
  static constexpr std::string_view base[] = {"m", "kg", "s", "A", "K", "mol", "cd", "rad"};
  static constexpr std::size_t order[] = {1, 0, 2, 3, 4, 5, 6, 7};  // kg first, as in kg*m/s^2
  std::string num, den;
  int nden = 0;
  for (std::size_t k : order) {
    const int e = d.e[k];
    if (e == 0) continue;
    std::string& to = e > 0 ? num : den;
    if (e < 0) ++nden;
    to += (to.empty() ? "" : "*") + std::string(base[k]);
    if (std::abs(e) != 1) to += "^" + std::to_string(std::abs(e));
  }
  if (num.empty() && den.empty()) return "1";
  if (den.empty()) return num;
  return (num.empty() ? "1" : num) + "/" + (nden > 1 ? "(" + den + ")" : den);
}

}  // namespace

std::optional<Unit> parse_unit(std::string_view text, std::string& why) { return Parser(trim_blanks(text)).run(why); }

std::string describe_dimension(const Dimension& d) {
  for (const auto& n : kNames)
    if (n.dim == d) return std::string(n.name);
  return si_form(d);
}

double unit_ratio(const Unit& from, const Unit& to) {
  return scaled(1.0, from.factor / to.factor, from.pow10 - to.pow10);
}

bool same_unit(const Unit& a, const Unit& b) { return a.dim == b.dim && std::abs(unit_ratio(a, b) - 1.0) <= 1e-12; }

bool known_unit(std::string_view unit) {
  std::string why;
  return parse_unit(unit, why).has_value();
}

std::optional<Quantity> parse_quantity(std::string_view text) {
  text = trim_blanks(text);
  if (!text.empty() && text.front() == '+') text.remove_prefix(1);
  double v = 0.0;
  const char* first = text.data();
  const char* last = text.data() + text.size();
  auto [ptr, ec] = std::from_chars(first, last, v);
  if (ec != std::errc() || ptr == first) {
    // from_chars does not accept "inf"/"nan" spelled in YAML style
    if (text == ".inf" || text == "inf") return Quantity{HUGE_VAL, ""};
    if (text == "-.inf" || text == "-inf") return Quantity{-HUGE_VAL, ""};
    return std::nullopt;
  }
  return Quantity{v, std::string(trim_blanks(std::string_view(ptr, static_cast<std::size_t>(last - ptr))))};
}

std::optional<double> convert_to(std::string_view text, const Unit& target, std::string_view target_name,
                                 std::string& why) {
  auto q = parse_quantity(text);
  if (!q) {
    why = "expected a number";
    if (!target_name.empty()) why += " in " + std::string(target_name);
    return std::nullopt;
  }
  if (q->unit.empty() || q->unit == target_name) return q->value;
  std::string bad;
  const auto from = parse_unit(q->unit, bad);
  if (!from) {
    why = bad + "; expected " +
          (target_name.empty() ? std::string("a plain number")
                               : "a " + describe_dimension(target.dim) + " such as " + std::string(target_name));
    return std::nullopt;
  }
  if (!(from->dim == target.dim)) {
    why = "unit '" + q->unit + "' (" + describe_dimension(from->dim) + ") does not convert to " +
          (target_name.empty() ? std::string("a plain number")
                               : "'" + std::string(target_name) + "' (" + describe_dimension(target.dim) + ")");
    return std::nullopt;
  }
  return scaled(q->value, from->factor / target.factor, from->pow10 - target.pow10);
}

std::optional<double> convert_to(std::string_view text, std::string_view target_unit, std::string& why) {
  const auto target = parse_unit(target_unit, why);
  if (!target) return std::nullopt;
  return convert_to(text, *target, target_unit, why);
}

}  // namespace pneuma
