#include "trellis/cli/AppSetup.hpp"

#include <sys/ioctl.h>
#include <unistd.h>

#include <algorithm>
#include <cstdlib>
#include <memory>
#include <sstream>

#include "trellis/core/Yaml.hpp"

namespace trellis::cli {

namespace {

// Columns of the terminal help goes to; COLUMNS, else 80 for pipes and files.
std::size_t terminalWidth() {
  winsize size{};
  if (isatty(STDOUT_FILENO) && ioctl(STDOUT_FILENO, TIOCGWINSZ, &size) == 0 && size.ws_col > 0)
    return size.ws_col;
  if (const char* columns = std::getenv("COLUMNS")) {
    const long value = std::atol(columns);
    if (value > 0) return static_cast<std::size_t>(value);
  }
  return 80;
}

// Greedy word wrap of one paragraph's words to `width` columns.
std::string wrapWords(const std::string& words, std::size_t width) {
  std::istringstream in(words);
  std::string word, out;
  std::size_t used = 0;
  while (in >> word) {
    if (used > 0 && used + 1 + word.size() > width) {
      out += '\n';
      used = 0;
    } else if (used > 0) {
      out += ' ';
      ++used;
    }
    out += word;
    used += word.size();
  }
  return out;
}

// Re-flows `text` to `width` columns: consecutive plain lines are one paragraph (the help texts
// break their lines by hand for 100 columns); blank lines and lines that start with a space
// (examples, commands to copy) are kept as they are.
std::string wrap(const std::string& text, std::size_t width) {
  std::istringstream lines(text);
  std::string line, paragraph, out;
  auto flush = [&] {
    if (!paragraph.empty()) out += wrapWords(paragraph, width) + '\n';
    paragraph.clear();
  };
  while (std::getline(lines, line)) {
    if (line.empty() || line[0] == ' ') {
      flush();
      out += line + '\n';
    } else {
      paragraph += (paragraph.empty() ? "" : " ") + line;
    }
  }
  flush();
  // CLI11's parts end with a newline only when they had one.
  if (!out.empty() && (text.empty() || text.back() != '\n')) out.pop_back();
  return out;
}

// A subcommand's first paragraph: its summary in the parent's list.
std::string summaryOf(const std::string& description) {
  return description.substr(0, description.find("\n\n"));
}

class WrappingFormatter : public CLI::Formatter {
 public:
  WrappingFormatter() {
    width_ = std::max<std::size_t>(60, terminalWidth());
    column_width(std::min<std::size_t>(30, width_ / 3));
  }
  std::string make_description(const CLI::App* app) const override {
    return wrap(CLI::Formatter::make_description(app), width_ - 1);
  }
  std::string make_option_desc(const CLI::Option* option) const override {
    return wrap(CLI::Formatter::make_option_desc(option), descriptionWidth());
  }
  std::string make_subcommand(const CLI::App* sub) const override {
    std::stringstream out;
    CLI::detail::format_help(out, sub->get_display_name(true), wrap(summaryOf(sub->get_description()), descriptionWidth()),
                             get_column_width());
    return out.str();
  }

 private:
  std::size_t descriptionWidth() const { return width_ - get_column_width() - 1; }
  std::size_t width_;
};

const CLI::App* subcommandNamed(const CLI::App& app, const std::string& name) {
  for (const CLI::App* sub : app.get_subcommands([](const CLI::App*) { return true; }))
    if (sub->check_name(name)) return sub;
  return nullptr;
}

}  // namespace

void setUpApp(CLI::App& app, const std::string& version) {
  app.formatter(std::make_shared<WrappingFormatter>());
  app.set_version_flag("--version", version, "Print the version and exit");
}

std::string suggestionFor(const CLI::App& app, const std::vector<std::string>& arguments) {
  const CLI::App* command = &app;
  bool leafReached = false;  // past a command without subcommands, words are values
  for (const std::string& argument : arguments) {
    if (argument.rfind("--", 0) == 0 && argument.size() > 2) {
      // Options of the command and of its parents (CLI11 passes unknown ones up).
      const std::string name = argument.substr(2, argument.find('=') - 2);
      std::vector<std::string> names;
      for (const CLI::App* level = command; level; level = level->get_parent())
        for (const CLI::Option* option : level->get_options())
          for (const std::string& known : option->get_lnames()) names.push_back(known);
      if (std::find(names.begin(), names.end(), name) != names.end()) continue;
      const std::string nearest = nearestName(name, names);
      return nearest.empty() ? "" : " (did you mean --" + nearest + "?)";
    }
    if (argument.empty() || argument[0] == '-' || leafReached) continue;
    const auto subs = command->get_subcommands([](const CLI::App*) { return true; });
    if (subs.empty()) {
      leafReached = true;
    } else if (const CLI::App* sub = subcommandNamed(*command, argument)) {
      command = sub;
    } else {
      std::vector<std::string> names;
      for (const CLI::App* candidate : subs) names.push_back(candidate->get_name());
      const std::string nearest = nearestName(argument, names);
      return nearest.empty() ? "" : " (did you mean '" + nearest + "'?)";
    }
  }
  return "";
}

}  // namespace trellis::cli
