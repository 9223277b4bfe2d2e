#pragma once
// What every subcommand's help and parse errors share: help wrapped to the terminal's width,
// `--version`, and a "did you mean" for a mistyped subcommand or long option.
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

namespace trellis::cli {

// Installs the wrapping help formatter (on the app and, through inheritance, on every subcommand
// added after this call) and the --version flag.
void setUpApp(CLI::App& app, const std::string& version);

// " (did you mean 'generate'?)" for the first argument that names no subcommand or option of the
// command it was given to and lies close to one that does; "" otherwise.
std::string suggestionFor(const CLI::App& app, const std::vector<std::string>& arguments);

}  // namespace trellis::cli
