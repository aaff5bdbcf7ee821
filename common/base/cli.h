#pragma once
// The volpaint programs' command lines on CLI11 (which parses, converts and checks): an App with
// the programs' common conventions, and the few helpers their flag sets share.
//   - --help (-h) prints "Usage: PROGRAM ..." first (help2man makes the man page's SYNOPSIS from
//     it), then the options by group, each default and "(repeatable)" after its help text;
//   - --version prints "PROGRAM <version_text()>";
//   - an option given twice keeps its last value; `--name VALUE` and `--name=VALUE` alike;
//   - a mistake is a std::invalid_argument naming the flag; an unknown flag also names the
//     nearest known ones ("unknown flag --strokez; did you mean --strokes?").
#include <CLI/CLI.hpp>
#include <functional>
#include <string>
#include <vector>

namespace volpaint::cli {

// An App for `program` with the conventions above; declare options on it, then parse().
class Program {
  public:
    Program(const std::string& program, const std::string& summary);
    Program(const Program&) = delete;
    Program& operator=(const Program&) = delete;

    CLI::App& app() { return app_; }
    const CLI::App& app() const { return app_; }
    // --help lists the options declared from here on under `heading`.
    void group(const std::string& heading);

    // Returns false when --help or --version was given (and printed to stdout). Throws
    // std::invalid_argument naming the flag and the reason.
    bool parse(int argc, const char* const* argv);
    bool parse(const std::vector<std::string>& args);  // the arguments after the program name

    std::string help() const;

  private:
    CLI::App app_;
};

// `--name VALUE` bound to `field`, its current value shown as the default when not empty.
template <class T>
CLI::Option* value(Program& cli, const std::string& name, T& field, const std::string& value_name,
                   const std::string& help) {
    return cli.app().add_option("--" + name, field, help)->type_name(value_name);
}

// `--name VALUE`, repeatable: every occurrence's value in order, one value per occurrence.
CLI::Option* repeatable(Program& cli, const std::string& name, std::vector<std::string>& field,
                        const std::string& value_name, const std::string& help);

// `--name WORD`: one of `words`, handed to `set` (which converts it into the options struct);
// `current` is shown as the default.
CLI::Option* word(Program& cli, const std::string& name, const std::vector<std::string>& words,
                  const std::string& current, std::function<void(const std::string&)> set,
                  const std::string& help);

// `--name TEXT`: the text handed to `set`, which parses it and throws std::invalid_argument
// naming the flag for bad text.
CLI::Option* parsed(Program& cli, const std::string& name, const std::string& value_name,
                    std::function<void(const std::string&)> set, const std::string& help);

// A switch (`--name`) setting `field` to true.
CLI::Option* flag(Program& cli, const std::string& name, bool& field, const std::string& help);

// Checks for a number flag, refusing with "--name: must be ... , got 'text'"; kept out of
// --help's value names (the help text says the range).
CLI::Validator positive();
CLI::Validator at_least(double min);

// The known long flags of `app` nearest to `unknown` (with or without its leading dashes) by
// edit distance, closest first; none when nothing is near enough to be the flag meant.
std::vector<std::string> nearest_flags(const CLI::App& app, const std::string& unknown);

}  // namespace volpaint::cli
