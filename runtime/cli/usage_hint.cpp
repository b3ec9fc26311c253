#include "runtime/cli/usage_hint.h"

#include <vector>

#include "runtime/analysis/names.h"

namespace intgrl::cli {
namespace {

// The subcommand the user chose (the deepest parsed), or the app itself.
const CLI::App& ChosenCommand(const CLI::App& app) {
  const CLI::App* command = &app;
  for (;;) {
    std::vector<const CLI::App*> chosen = command->get_subcommands([](const CLI::App* s) { return s->parsed(); });
    if (chosen.empty()) return *command;
    command = chosen.front();
  }
}

// Every spelling of an option of `command` and of the commands above it
// (--help is the app's): "--method", "-o".
std::vector<std::string> OptionSpellings(const CLI::App& command) {
  std::vector<std::string> names;
  for (const CLI::App* c = &command; c != nullptr; c = c->get_parent()) {
    for (const CLI::Option* option : c->get_options()) {
      for (const std::string& n : option->get_lnames()) names.push_back("--" + n);
      for (const std::string& n : option->get_snames()) names.push_back("-" + n);
    }
  }
  return names;
}

std::vector<std::string> SubcommandNames(const CLI::App& app) {
  std::vector<std::string> names;
  for (const CLI::App* s : app.get_subcommands([](const CLI::App*) { return true; })) names.push_back(s->get_name());
  return names;
}

// "--metod=RK5" is the option "--metod".
std::string OptionPart(const std::string& argument) {
  return argument.substr(0, argument.find('='));
}

std::string HintFor(const std::string& argument, const CLI::App& app, const CLI::App& command) {
  if (argument.size() > 1 && argument[0] == '-') {
    const std::string option = OptionPart(argument);
    std::string hint = analysis::DidYouMean(option, OptionSpellings(command));
    if (hint.empty()) return "";
    return "unknown option " + option + hint;
  }
  if (&command != &app) return "";  // a stray positional: nothing to suggest
  std::string hint = analysis::DidYouMean(argument, SubcommandNames(app));
  return hint.empty() ? "" : "unknown command " + argument + hint;
}

}  // namespace

std::string UsageHint(const CLI::App& app, const CLI::ParseError& error) {
  if (dynamic_cast<const CLI::ExtrasError*>(&error) == nullptr &&
      dynamic_cast<const CLI::RequiredError*>(&error) == nullptr) {
    return "";
  }
  const CLI::App& command = ChosenCommand(app);
  std::string lines;
  for (const std::string& argument : app.remaining(true)) {
    std::string hint = HintFor(argument, app, command);
    if (!hint.empty()) lines += "intgrl: " + hint + "\n";
  }
  return lines;
}

}  // namespace intgrl::cli
