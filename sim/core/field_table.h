#pragma once
// One table per options struct, so that each config key is spelled once: every entry names a
// key of the struct's YAML form, the member it fills, the rule its value obeys and the comment
// the written file gives it; nested maps (profile:, frame:, ...) are sections with tables of
// their own. Parsing, the unknown-key check and writing (tools/config/field_table_yaml.h) and
// the rule checks of the struct's IsValid (CheckFields below) all walk the same table.
// No YAML here: the libraries validate with it, only the config layer reads files.
//
//   const FieldTable<LinkBudget> table = {
//       Field("tx_power_dbm", &LinkBudget::tx_power_dbm, AnyValue(), "per TX, dBm"),
//       Field("temperature_k", &LinkBudget::temperature_k, Above(0), "noise temperature, K")};

#include <Eigen/Core>
#include <cmath>
#include <cstdint>
#include <functional>
#include <limits>
#include <memory>
#include <optional>
#include <sstream>
#include <string>
#include <type_traits>
#include <utility>
#include <variant>
#include <vector>

namespace millimap {

// What a number (or each number of a list) must be. Text() is what an error says of it.
struct FieldRule {
  enum class Kind { kAny, kInterval, kPowerOfTwo, kFinite };
  Kind kind = Kind::kAny;
  double lo = -std::numeric_limits<double>::infinity();
  double hi = std::numeric_limits<double>::infinity();
  bool lo_open = false, hi_open = false;
  std::string note;  // unit or source after the rule text, e.g. "ksps (AWR1443 ADC)"

  // NaN holds only for kAny.
  bool Holds(double v) const {
    switch (kind) {
      case Kind::kAny:
        return true;
      case Kind::kFinite:
        return std::isfinite(v);
      case Kind::kPowerOfTwo: {
        if (!(v >= lo) || v != std::floor(v) || v > 1e18) return false;
        const auto n = static_cast<long long>(v);
        return n > 0 && (n & (n - 1)) == 0;
      }
      case Kind::kInterval:
        return (lo_open ? v > lo : v >= lo) && (hi_open ? v < hi : v <= hi);
    }
    return false;
  }

  // "must be > 0", "must be in [76, 81) GHz", "must be a power of two >= 8".
  std::string Text() const {
    std::ostringstream s;
    s << "must be ";
    if (kind == Kind::kFinite) s << "a finite number";
    if (kind == Kind::kPowerOfTwo) s << "a power of two >= " << lo;
    if (kind == Kind::kInterval) {
      if (std::isinf(hi)) {
        s << (lo_open ? "> " : ">= ") << lo;
      } else if (std::isinf(lo)) {
        s << (hi_open ? "< " : "<= ") << hi;
      } else {
        s << "in " << (lo_open ? "(" : "[") << lo << ", " << hi << (hi_open ? ")" : "]");
      }
    }
    if (!note.empty()) s << " " << note;
    return s.str();
  }
};

inline FieldRule AnyValue() { return {}; }
inline FieldRule Finite() {
  FieldRule rule;
  rule.kind = FieldRule::Kind::kFinite;
  return rule;
}
// lo < v (or <=) and v < hi (or <=).
inline FieldRule Interval(double lo, bool lo_open, double hi, bool hi_open, std::string note) {
  FieldRule rule;
  rule.kind = FieldRule::Kind::kInterval;
  rule.lo = lo;
  rule.lo_open = lo_open;
  rule.hi = hi;
  rule.hi_open = hi_open;
  rule.note = std::move(note);
  return rule;
}
inline constexpr double kNoBound = std::numeric_limits<double>::infinity();
// > lo, >= lo, <= hi.
inline FieldRule Above(double lo, std::string note = "") {
  return Interval(lo, true, kNoBound, false, std::move(note));
}
inline FieldRule AtLeast(double lo, std::string note = "") {
  return Interval(lo, false, kNoBound, false, std::move(note));
}
inline FieldRule AtMost(double hi, std::string note = "") {
  return Interval(-kNoBound, false, hi, false, std::move(note));
}
// An interval in mathematical notation: `brackets` is "[]", "[)", "(]" or "()".
inline FieldRule Within(const char* brackets, double lo, double hi, std::string note = "") {
  return Interval(lo, brackets[0] == '(', hi, brackets[1] == ')', std::move(note));
}
inline FieldRule PowerOfTwoAtLeast(int lo) {
  FieldRule rule;
  rule.kind = FieldRule::Kind::kPowerOfTwo;
  rule.lo = lo;
  return rule;
}

// A member written as a word, e.g. an enum: `read` false means the word is not one of
// `choices`, and the error says "unknown <what> '<word>'; expected <choices>".
template <typename S>
struct FieldWord {
  std::function<std::string(const S&)> write;
  std::function<bool(const std::string&, S*)> read;
  std::string what;     // "CFAR mode"
  std::string choices;  // "CA, CAGO, CASO or OS"
};

// A reference to a member of S of type T (through nested members once lifted into a section).
template <typename S, typename T>
using FieldAccess = std::function<T&(S&)>;

// An optional number is absent until given (its rule holds for an absent one).
template <typename S>
using FieldRef = std::variant<FieldAccess<S, bool>, FieldAccess<S, int>, FieldAccess<S, int64_t>,
                              FieldAccess<S, uint64_t>, FieldAccess<S, double>,
                              FieldAccess<S, std::optional<double>>, FieldAccess<S, std::string>,
                              FieldAccess<S, Eigen::Vector3d>, FieldAccess<S, std::vector<int>>,
                              FieldAccess<S, std::vector<double>>,
                              FieldAccess<S, std::vector<Eigen::Vector3d>>, FieldWord<S>>;

// T of a FieldAccess<S, T>.
template <typename Access>
struct AccessedType;
template <typename S, typename T>
struct AccessedType<std::function<T&(S&)>> {
  using type = T;
};

template <typename S>
struct FieldEntry;
template <typename S>
using FieldTable = std::vector<FieldEntry<S>>;

template <typename S>
struct FieldEntry {
  std::string key;
  FieldRef<S> ref;  // a value (unused for a section)
  FieldRule rule;   // on a number, or on each number of a list
  std::string comment;
  std::shared_ptr<const FieldTable<S>> section;  // a nested map: its entries, lifted into S
  // Null: always. Otherwise the entry is written and its rules checked only when true (an
  // optional list that is empty, a section that is switched off).
  std::function<bool(const S&)> in_use;
  // A map without the key is an error when the entry is in use (Required below).
  bool required = false;

  // The member, from a const struct: the accessors only form references.
  template <typename T>
  static const T& Get(const FieldAccess<S, T>& access, const S& s) {
    return access(const_cast<S&>(s));
  }
};

// `T` itself, where a template argument must not be deduced (a lambda for a std::function).
template <typename T>
struct FieldSame {
  using type = T;
};
template <typename S>
using FieldInUse = typename FieldSame<std::function<bool(const S&)>>::type;

template <typename S, typename T>
FieldEntry<S> Field(std::string key, T S::*member, FieldRule rule, std::string comment,
                    FieldInUse<S> in_use = nullptr) {
  FieldEntry<S> e;
  e.key = std::move(key);
  e.ref = FieldAccess<S, T>([member](S& s) -> T& { return s.*member; });
  e.rule = std::move(rule);
  e.comment = std::move(comment);
  e.in_use = std::move(in_use);
  return e;
}

template <typename S>
FieldEntry<S> WordField(std::string key, FieldWord<S> word, std::string comment) {
  FieldEntry<S> e;
  e.key = std::move(key);
  e.ref = std::move(word);
  e.comment = std::move(comment);
  return e;
}

// A member of enum type E written as one of `words`: EnumField("target", &T::target,
// {{"lidar", kLidar}, {"truth", kTruth}}, "target", "..."). An unknown word's error lists them.
template <typename S, typename E>
FieldEntry<S> EnumField(std::string key, E S::*member, std::vector<std::pair<std::string, E>> words,
                        std::string what, std::string comment) {
  std::string choices;
  for (size_t i = 0; i < words.size(); ++i) {
    if (i > 0) choices += i + 1 == words.size() ? " or " : ", ";
    choices += words[i].first;
  }
  FieldWord<S> word;
  word.write = [member, words](const S& s) {
    for (const auto& [text, value] : words) {
      if (s.*member == value) return text;
    }
    return std::string("?");
  };
  word.read = [member, words](const std::string& text, S* s) {
    for (const auto& [w, value] : words) {
      if (w == text) {
        s->*member = value;
        return true;
      }
    }
    return false;
  };
  word.what = std::move(what);
  word.choices = std::move(choices);
  return WordField<S>(std::move(key), std::move(word), std::move(comment));
}

// `entry`, whose key a map must have while the entry is in use (judged on what was read before
// it: a section that a kind: word read first switches on).
template <typename S>
FieldEntry<S> Required(FieldEntry<S> entry) {
  entry.required = true;
  return entry;
}

// `table` of the struct at `member` of P, as entries of P.
template <typename P, typename S>
FieldTable<P> Lift(const FieldTable<S>& table, S P::*member) {
  FieldTable<P> lifted;
  for (const FieldEntry<S>& e : table) {
    FieldEntry<P> l;
    l.key = e.key;
    l.rule = e.rule;
    l.comment = e.comment;
    l.required = e.required;
    std::visit(
        [&](const auto& ref) {
          using Ref = std::decay_t<decltype(ref)>;
          if constexpr (std::is_same_v<Ref, FieldWord<S>>) {
            l.ref = FieldWord<P>{
                [ref, member](const P& p) { return ref.write(p.*member); },
                [ref, member](const std::string& w, P* p) { return ref.read(w, &(p->*member)); },
                ref.what, ref.choices};
          } else {
            using T = typename AccessedType<Ref>::type;
            l.ref = FieldAccess<P, T>([ref, member](P& p) -> T& { return ref(p.*member); });
          }
        },
        e.ref);
    if (e.section) l.section = std::make_shared<const FieldTable<P>>(Lift(*e.section, member));
    if (e.in_use) {
      l.in_use = [in_use = e.in_use, member](const P& p) { return in_use(p.*member); };
    }
    lifted.push_back(std::move(l));
  }
  return lifted;
}

// A nested map `key:` holding the struct at `member`, described by `table`.
template <typename P, typename S>
FieldEntry<P> Section(std::string key, S P::*member, const FieldTable<S>& table,
                      std::string comment, FieldInUse<P> in_use = nullptr) {
  FieldEntry<P> e;
  e.key = std::move(key);
  e.comment = std::move(comment);
  e.section = std::make_shared<const FieldTable<P>>(Lift(table, member));
  e.in_use = std::move(in_use);
  return e;
}

// A nested map `key:` whose entries are members of S itself (loss: {bce, dice} of a struct
// that holds bce and dice).
template <typename S>
FieldEntry<S> Group(std::string key, FieldTable<S> entries, std::string comment) {
  FieldEntry<S> e;
  e.key = std::move(key);
  e.comment = std::move(comment);
  e.section = std::make_shared<const FieldTable<S>>(std::move(entries));
  return e;
}

// The entries of `table` at the same level as P's own, each key with `prefix` before it (the
// flat `simulation:` map: "beam_" + "spacing_deg").
template <typename P, typename S>
FieldTable<P> Inline(const std::string& prefix, S P::*member, const FieldTable<S>& table) {
  FieldTable<P> lifted = Lift(table, member);
  for (FieldEntry<P>& e : lifted) e.key = prefix + e.key;
  return lifted;
}

// Concatenates tables of the same struct, in order.
template <typename S>
FieldTable<S> Join(std::initializer_list<FieldTable<S>> parts) {
  FieldTable<S> all;
  for (const FieldTable<S>& part : parts) all.insert(all.end(), part.begin(), part.end());
  return all;
}

namespace field_table_detail {
inline bool ValuesHold(const FieldRule& rule, bool) { return rule.kind == FieldRule::Kind::kAny; }
inline bool ValuesHold(const FieldRule& rule, double v) { return rule.Holds(v); }
inline bool ValuesHold(const FieldRule& rule, int v) { return rule.Holds(v); }
inline bool ValuesHold(const FieldRule& rule, int64_t v) {
  return rule.Holds(static_cast<double>(v));
}
inline bool ValuesHold(const FieldRule& rule, uint64_t v) {
  return rule.Holds(static_cast<double>(v));
}
inline bool ValuesHold(const FieldRule& rule, const std::optional<double>& v) {
  return !v || rule.Holds(*v);
}
inline bool ValuesHold(const FieldRule& rule, const std::string&) {
  return rule.kind == FieldRule::Kind::kAny;
}
inline bool ValuesHold(const FieldRule& rule, const Eigen::Vector3d& v) {
  for (int i = 0; i < 3; ++i) {
    if (!rule.Holds(v[i])) return false;
  }
  return true;
}
template <typename T>
bool ValuesHold(const FieldRule& rule, const std::vector<T>& list) {
  for (const T& v : list) {
    if (!ValuesHold(rule, v)) return false;
  }
  return true;
}
template <typename T>
constexpr bool kIsList = false;
template <typename T>
constexpr bool kIsList<std::vector<T>> = true;
template <>
constexpr bool kIsList<Eigen::Vector3d> = true;
}  // namespace field_table_detail

// The rules of `table` on `s`, in table order: false with `error` "profile.adc_samples: must
// be in [16, 1024]" ("... values must be ..." for a list) at the first that fails. `prefix`
// goes before each key ("cfar_range.").
template <typename S>
bool CheckFields(const FieldTable<S>& table, const S& s, std::string* error,
                 const std::string& prefix = "") {
  for (const FieldEntry<S>& e : table) {
    if (e.in_use && !e.in_use(s)) continue;
    if (e.section) {
      if (!CheckFields(*e.section, s, error, prefix + e.key + ".")) return false;
      continue;
    }
    if (e.rule.kind == FieldRule::Kind::kAny) continue;
    bool holds = true, list = false;
    std::visit(
        [&](const auto& ref) {
          using Ref = std::decay_t<decltype(ref)>;
          if constexpr (!std::is_same_v<Ref, FieldWord<S>>) {
            using T = typename AccessedType<Ref>::type;
            const T& value = FieldEntry<S>::Get(ref, s);
            holds = field_table_detail::ValuesHold(e.rule, value);
            list = field_table_detail::kIsList<T>;
          }
        },
        e.ref);
    if (!holds) {
      if (error != nullptr)
        *error = prefix + e.key + ": " + (list ? "values " : "") + e.rule.Text();
      return false;
    }
  }
  return true;
}

}  // namespace millimap
