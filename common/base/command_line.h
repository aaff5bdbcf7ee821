#pragma once
// A small declarative flag parser shared by the volpaint programs: each flag is declared once with
// its help text, so --help and the parser can never disagree.
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace volpaint {

class CommandLine {
  public:
    CommandLine(std::string program, std::string summary);

    // Declares a flag taking a value (`--name VALUE` or `--name=VALUE`); `repeatable` keeps all.
    void option(const std::string& name, const std::string& value_name, const std::string& help,
                std::optional<std::string> default_value = std::nullopt, bool repeatable = false);
    // Declares a flag taking `count` values in a row (`--band LO HI`); get_all returns them.
    void option_with_values(const std::string& name, int count, const std::string& value_names,
                            const std::string& help, bool repeatable = false);
    // Declares the one argument given without a flag (`program HOST:PORT`); get(name) reads it.
    void positional(const std::string& name, const std::string& help);
    // Declares a boolean switch (`--name`).
    void flag(const std::string& name, const std::string& help);

    // Parses argv. Returns false when --help (or -h) or --version was given (the help, or the
    // program's name and version_text(), already printed to stdout).
    // Throws std::invalid_argument naming the flag for an unknown flag or a missing value.
    bool parse(int argc, const char* const* argv);
    bool parse(const std::vector<std::string>& args);  // the arguments after the program name

    bool has(const std::string& name) const;
    std::string get(const std::string& name) const;  // the value, or the default; throws if neither
    std::vector<std::string> get_all(const std::string& name) const;
    double get_double(const std::string& name) const;  // throws naming the flag if not a number
    int get_int(const std::string& name) const;

    std::string help() const;

  private:
    struct Spec {
        std::string value_name, help;
        std::optional<std::string> default_value;
        bool takes_value = true, repeatable = false;
        int count = 1;  // values per occurrence
        bool positional = false;
    };
    const Spec& spec_of(const std::string& name) const;

    std::string program_, summary_, positional_;
    std::vector<std::string> order_;
    std::map<std::string, Spec> specs_;
    std::map<std::string, std::vector<std::string>> values_;
};

}  // namespace volpaint
