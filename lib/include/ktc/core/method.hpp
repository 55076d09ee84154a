#pragma once
/// \file method.hpp
/// A method described once, as data: its name, its options (key, help, kind, a reference into the
/// options struct, whose default-constructed value is the default) and its result's columns (name,
/// help, a getter). The apps' options and columns, Python's keywords, defaults and result keys, and
/// the docs' option tables follow from the description (docs/design.md, "Methods described once";
/// docs/extending.md, "A new MD method"). Typed: a reference is a function of the options struct,
/// a getter a function of the result, both checked by the compiler; no macro layer.
///
/// Naming: an option's key is its Python keyword and, with '_' written '-', the apps' --key (unless
/// the option names its app option: MethodOption::app_name); a column's name is the apps' header word and
/// the Python result's key — for a column per species or pair (MethodColumn::span) a template
/// whose NAME (species) or A_B (pairs) the species' names replace (ktc/core/method_columns.hpp).
#include <ktc/core/error.hpp>

#include <cstdint>
#include <functional>
#include <limits>
#include <string>
#include <type_traits>
#include <utility>
#include <variant>
#include <vector>

namespace ktc {

/// The front ends' key of what an InvalidArgument names (its argument): an options field by its
/// path without the struct ("opt.t_max" → "t_max", "opt.state.steps" and "state.steps" → "steps",
/// "opt.target.error" → "target_error"), a field or argument whose key differs from its C++ name
/// by its key ("rel_tol" → "rtol", "order_tol" → "tol", "mass" → "m", "boltzmann" → "k_B",
/// "state.particles" → "N", "fit.rel_tol" → "fit_tol", "chi_table.abs_tol" → "rtol",
/// "number_density" → "n"; an equation of state's "eos.K" → "K"; the table in method.cpp);
/// anything else ("T", "pot") as it is. The apps write a key as its description's
/// app_option (ktc::app_option_for_key), Python as the keyword (docs/design.md, "Names").
std::string option_key(const std::string& argument);

/// The apps' option for the key `key`: "--t-max" for "t_max"; for a flag that is on by default,
/// the option that turns it off, "--no-key". Decided here once: the apps register their options
/// with it, ktc._ktc.methods() lists it, the docs and the fault suite read it from there.
std::string app_option_name(const std::string& key, bool flag_on_by_default = false);

/// What an option's value is: how the apps parse it, Python converts it and the fault suite
/// generates its bad values.
enum class OptionKind {
  real,      ///< any finite number
  positive,  ///< a number > 0
  nonnegative,
  count,  ///< a whole number ≥ 1
  whole,  ///< a whole number ≥ 0
  seed,   ///< an unsigned 64-bit integer
  flag,   ///< on or off
  text,   ///< a word or name (e.g. the species' name in an export's files)
};
const char* to_string(OptionKind k) noexcept;

/// A reference to one field of an options struct O (a function so that nested fields, such as
/// GreenKuboOptions::state.dt, are as easy as direct ones).
template <class O>
using OptionRef = std::variant<std::function<double&(O&)>, std::function<int&(O&)>, std::function<long&(O&)>,
                               std::function<std::uint64_t&(O&)>, std::function<bool&(O&)>,
                               std::function<std::string&(O&)>>;

/// One option of a method over the options struct O.
template <class O>
struct MethodOption {
  MethodOption(std::string key_, std::string help_, OptionKind kind_, OptionRef<O> ref_, bool time_ = false)
      : key(std::move(key_)), help(std::move(help_)), kind(kind_), ref(std::move(ref_)), time(time_),
        app_option(app_option_name(key, kind == OptionKind::flag && on_by_default(ref))) {}
  /// The apps take it as `name` rather than --key (e.g. --order-tol for Python's tol).
  MethodOption& app_name(std::string name) {
    app_option = std::move(name);
    return *this;
  }
  /// The apps take it among their common options, as `name` (e.g. --units for k_B,
  /// --max-evaluations): add_method_options leaves it to them.
  MethodOption& common_option(std::string name) {
    app_option = std::move(name), common = true;
    return *this;
  }
  std::string key;  ///< Python keyword; the apps' --key with '_' as '-' unless app_name says otherwise
  std::string help;
  OptionKind kind;
  OptionRef<O> ref;
  bool time;  ///< a time (in the potential's time scale τ; its SI default is scaled by τ)
  /// The apps' option: app_option_name(key) (a flag on by default: its --no-key), or app_name's.
  std::string app_option;
  bool common = false;  ///< one of the apps' common options (app_option), not added per method

 private:
  static bool on_by_default(const OptionRef<O>& r) {
    O defaults;
    const auto* flag = std::get_if<std::function<bool&(O&)>>(&r);
    return flag && (*flag)(defaults);
  }
};

/// The field `member` of O (or `member` of the struct O::*outer).
template <class O, class T>
OptionRef<O> field(T O::*member) {
  return std::function<T&(O&)>([member](O& o) -> T& { return o.*member; });
}
template <class O, class S, class T>
OptionRef<O> field(S O::*outer, T S::*member) {
  return std::function<T&(O&)>([outer, member](O& o) -> T& { return (o.*outer).*member; });
}
template <class O, class S, class U, class T>
OptionRef<O> field(S O::*outer, U S::*middle, T U::*member) {
  return std::function<T&(O&)>([outer, middle, member](O& o) -> T& { return ((o.*outer).*middle).*member; });
}

/// What a column's getter returns: a number, a count, a status, or a word (one of the column's
/// `words`, e.g. the `stop` column's). Each front end spells these its own way: the apps print
/// statuses and words as text, Python returns them as codes (a status's enum value, a word's index
/// in `words`) that its package turns back into strings.
template <class R>
using ColumnGetter = std::variant<double (*)(const R&), long (*)(const R&), Status (*)(const R&), const char* (*)(const R&)>;

/// Which columns one description stands for: one, or one per species or pair of a mixture (its name a
/// template: NAME the species', A_B the pair's names; ktc/core/method_columns.hpp expands them).
enum class ColumnSpan {
  one,
  species,        ///< NAME: every species
  pairs,          ///< A_B: every unlike pair, A before B
  ordered_pairs,  ///< A_B: every ordered unlike pair (A_B and B_A)
  all_pairs,      ///< A_B: every pair A ≤ B, the like pairs A_A included
  binary,         ///< A_B: the first and second species, of a two-species mixture only
};
const char* to_string(ColumnSpan s) noexcept;

/// One column of a method's result R (for a templated column, R is what its getter reads at one
/// species or pair: the caller's view of the result there).
template <class R>
struct MethodColumn {
  MethodColumn(std::string name_, std::string help_, ColumnGetter<R> get_, std::vector<std::string> words_ = {})
      : name(std::move(name_)), help(std::move(help_)), get(get_), words(std::move(words_)) {}
  /// One column per species or pair (`name` a template).
  MethodColumn& per(ColumnSpan s) {
    span = s;
    return *this;
  }
  /// Expanded in the same loop over the species or pairs as the column before it (a value's
  /// `_error` beside it: nD_A_B, nD_A_B_error, … for each pair in turn).
  MethodColumn& beside_previous() {
    beside = true;
    return *this;
  }
  /// Present only in the results where `when` holds (e.g. D_A_B only with a pressure).
  MethodColumn& only_if(bool (*when_)(const R&)) {
    when = when_;
    return *this;
  }
  std::string name;
  std::string help;
  ColumnGetter<R> get;
  std::vector<std::string> words;  ///< a word column's values, in the order of their codes
  ColumnSpan span = ColumnSpan::one;
  bool beside = false;
  bool (*when)(const R&) = nullptr;  ///< nullptr: always present
};

/// A method: name, one-line summary, options over O and the columns of its result R.
template <class O, class R>
struct Method {
  std::string name;
  std::string summary;
  std::vector<MethodOption<O>> options;
  std::vector<MethodColumn<R>> columns;
  /// The app (and its mode) that offers it, for the docs: "ktc-viscosity", "ktc-mixture --enskog";
  /// empty: Python only. (A state-point method's is its ktc-md-transport subcommand.)
  std::string app = {};

  /// The option called `key`, or nullptr.
  const MethodOption<O>* option(const std::string& key) const {
    for (const MethodOption<O>& o : options)
      if (o.key == key) return &o;
    return nullptr;
  }
  /// The column names, in order.
  std::vector<std::string> column_names() const {
    std::vector<std::string> out;
    for (const MethodColumn<R>& c : columns) out.push_back(c.name);
    return out;
  }
};

/// The value of option `o` in `opts` as a double (a flag is 0 or 1; a text has none: NaN): the
/// default, read from O{}.
template <class O>
double option_value(const MethodOption<O>& o, const O& opts) {
  O copy = opts;
  return std::visit([&](const auto& ref) {
    const auto& v = ref(copy);
    if constexpr (std::is_same_v<std::decay_t<decltype(v)>, std::string>) return std::numeric_limits<double>::quiet_NaN();
    else return static_cast<double>(v);
  }, o.ref);
}

}  // namespace ktc
