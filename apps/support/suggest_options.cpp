// The command line's unknown options and subcommands, with the closest names: see suggest_options.hpp.
#include "suggest_options.hpp"

#include <ktc/potential/potential_spec.hpp>
#include <ktc/core/suggest.hpp>

#include <algorithm>
#include <optional>
#include <vector>

namespace ktc::app {
namespace {

/// What the command line names that `where` does not have.
struct Unknown {
  std::string word;
  const CLI::App* where = nullptr;
  bool option = true;  ///< an option (else a subcommand)
};

bool is_number(const std::string& s) {
  double x = 0;
  return parse_finite_number(s, x);
}

/// The option `name` of `app` or of the apps it is inside (CLI11's fallthrough).
const CLI::Option* find_option(const CLI::App* app, const std::string& name) {
  for (; app; app = app->get_parent())
    if (const CLI::Option* o = app->get_option_no_throw(name)) return o;
  return nullptr;
}

std::vector<const CLI::App*> subcommands(const CLI::App* app) {
  return app->get_subcommands([](const CLI::App* s) { return !s->get_name().empty(); });
}

const CLI::App* find_subcommand(const CLI::App* app, const std::string& word) {
  for (const CLI::App* s : subcommands(app))
    if (s->check_name(word)) return s;
  return nullptr;
}

/// The first word of argv that names no option, value or subcommand where it stands.
std::optional<Unknown> first_unknown(const CLI::App& cli, int argc, char** argv) {
  const CLI::App* app = &cli;
  int values = 0;  // values the last option may still take
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--") return std::nullopt;
    if (a.size() > 1 && a[0] == '-' && !is_number(a)) {
      const std::string name = a.substr(0, a.find('='));
      const CLI::Option* o = find_option(app, name);
      if (!o) return Unknown{name, app, true};
      values = name.size() == a.size() ? std::max(0, o->get_items_expected_max()) : 0;
      continue;
    }
    if (values > 0) {
      --values;
      continue;
    }
    if (const CLI::App* sub = find_subcommand(app, a)) app = sub;
    else if (!subcommands(app).empty() && app->get_subcommands().empty()) return Unknown{a, app, false};
  }
  return std::nullopt;
}

std::string app_name(const std::string& prog, const CLI::App* app) {
  std::string name;
  for (; app && app->get_parent(); app = app->get_parent()) name = " " + app->get_name() + name;
  return prog + name;
}

std::vector<std::string> option_names(const CLI::App* app) {
  std::vector<std::string> names;
  for (; app; app = app->get_parent())
    for (const CLI::Option* o : app->get_options()) {
      for (const std::string& l : o->get_lnames()) names.push_back("--" + l);
      for (const std::string& s : o->get_snames()) names.push_back("-" + s);
    }
  return names;
}

/// " (an option of ktc-md-transport shear)" when a sibling subcommand has the option.
std::string elsewhere(const std::string& prog, const Unknown& u) {
  const CLI::App* parent = u.where->get_parent();
  if (!parent) return "";
  std::vector<std::string> in;
  for (const CLI::App* s : subcommands(parent))
    if (s != u.where && s->get_option_no_throw(u.word)) in.push_back(app_name(prog, s));
  return in.empty() ? "" : " (it is an option of " + word_list(in) + ")";
}

std::string explain(const std::string& prog, const Unknown& u) {
  std::vector<std::string> names;
  std::string text;
  if (u.option) {
    names = option_names(u.where);
    text = u.word + " is not an option of " + app_name(prog, u.where) + elsewhere(prog, u);
  } else {
    for (const CLI::App* s : subcommands(u.where)) names.push_back(s->get_name());
    text = quote_input(u.word) + " is not a subcommand of " + app_name(prog, u.where) + " (" + word_list(names) + ")";
  }
  const std::string hint = did_you_mean(u.word, names, false);
  return text + (hint.empty() ? "" : "; " + hint);
}

}  // namespace

std::string parse_error_message(const std::string& prog, const CLI::App& cli, const CLI::ParseError& e, int argc,
                                char** argv) {
  const bool unexpected = dynamic_cast<const CLI::ExtrasError*>(&e) || dynamic_cast<const CLI::RequiredError*>(&e);
  if (unexpected)
    if (const auto u = first_unknown(cli, argc, argv)) return explain(prog, *u);
  std::string m = e.what();
  std::replace(m.begin(), m.end(), '\n', ' ');
  return m;
}

}  // namespace ktc::app
