#include "common/base/cli.h"

#include <algorithm>
#include <cctype>
#include <cstdio>
#include <memory>
#include <stdexcept>

#include "common/base/version.h"

namespace volpaint::cli {

namespace {

// Help as the volpaint programs always printed it: the Usage line first (help2man's SYNOPSIS),
// the summary, then each group; a default and "(repeatable)" follow the help text, so the left
// column holds only the flag and its value's name.
class HelpFormat : public CLI::Formatter {
  public:
    std::string make_help(const CLI::App* app, std::string name,
                          CLI::AppFormatMode mode) const override {
        const std::string positionals = make_positionals(app);
        return make_usage(app, name) + app->get_description() + "\n\n" + positionals +
               (positionals.empty() ? "" : "\n") + make_groups(app, mode);
    }
    // Groups one blank line apart (make_groups puts it between them).
    std::string make_group(std::string group, bool is_positional,
                           std::vector<const CLI::Option*> opts) const override {
        std::string out = group + ":\n";
        for (const CLI::Option* opt : opts) out += make_option(opt, is_positional);
        return out;
    }
    std::string make_usage(const CLI::App* app, std::string name) const override {
        std::string out = "Usage: " + name;
        for (const CLI::Option* opt : app->get_options({}))
            if (opt->get_positional()) out += " [" + opt->get_name() + "]";
        return out + " [options]\n";
    }
    std::string make_option_opts(const CLI::Option* opt) const override {
        return opt->get_type_size() == 0 ? "" : " " + opt->get_type_name();
    }
    std::string make_option_desc(const CLI::Option* opt) const override {
        std::string out = opt->get_description();
        if (!opt->get_default_str().empty()) out += " (default: " + opt->get_default_str() + ")";
        if (opt->get_expected_max() == CLI::detail::expected_max_vector_size &&
            !opt->get_allow_extra_args())
            out += " (repeatable)";
        return out;
    }
};

std::size_t edit_distance(const std::string& a, const std::string& b) {
    std::vector<std::size_t> row(b.size() + 1);
    for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
    for (std::size_t i = 1; i <= a.size(); ++i) {
        std::size_t diagonal = row[0];
        row[0] = i;
        for (std::size_t j = 1; j <= b.size(); ++j) {
            const std::size_t above = row[j];
            row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] != b[j - 1])});
            diagonal = above;
        }
    }
    return row[b.size()];
}

std::string without_dashes_or_value(const std::string& arg) {
    const std::size_t start = arg.find_first_not_of('-');
    const std::string name = start == std::string::npos ? "" : arg.substr(start);
    return name.substr(0, name.find('='));
}

// "; did you mean --a, --b or --c?" for the flags nearest `arg`, or `otherwise` when none is.
std::string did_you_mean(const CLI::App& app, const std::string& arg,
                         const std::string& otherwise) {
    const std::vector<std::string> near = nearest_flags(app, arg);
    std::string out;
    for (std::size_t i = 0; i < near.size(); ++i)
        out += (i == 0 ? "; did you mean " : i + 1 == near.size() ? " or " : ", ") + near[i];
    return near.empty() ? otherwise : out + "?";
}

// "unknown flag --strokez; did you mean --strokes?", or "unexpected argument 'x'".
std::string leftover_message(const CLI::App& app, const std::vector<std::string>& leftovers) {
    const std::string& first = leftovers.front();
    if (first.rfind("-", 0) != 0) return "unexpected argument '" + first + "' (see --help)";
    return "unknown flag --" + without_dashes_or_value(first) +
           did_you_mean(app, first, " (see --help)");
}

// CLI11 reads "-headless" as the short flags -h -e -a ..., so a long flag typed with one dash
// would print the help (-h) and exit 0: refuse it and name the flag it was meant to be.
void refuse_single_dash_words(const CLI::App& app, const std::vector<std::string>& args) {
    for (const std::string& arg : args) {
        if (arg.size() <= 2 || arg[0] != '-' || !std::isalpha(static_cast<unsigned char>(arg[1])))
            continue;
        throw std::invalid_argument("unknown flag " + arg + " (long flags take two dashes)" +
                                    did_you_mean(app, "-" + arg, ""));
    }
}

// CLI11's own words for a mistake, which already name the flag.
std::invalid_argument as_invalid_argument(const CLI::ParseError& e) {
    return std::invalid_argument(e.what());
}

}  // namespace

Program::Program(const std::string& program, const std::string& summary) : app_(summary, program) {
    app_.formatter(std::make_shared<HelpFormat>());
    app_.get_formatter()->column_width(31);
    app_.set_version_flag("--version", program + " " + version_text(),
                          "print the version and exit");
    app_.set_help_flag("-h,--help", "show this help and exit");
    app_.option_defaults()->multi_option_policy(CLI::MultiOptionPolicy::TakeLast);
    app_.option_defaults()->always_capture_default();
}

void Program::group(const std::string& heading) {
    app_.option_defaults()->group(heading);
}

bool Program::parse(int argc, const char* const* argv) {
    return parse(std::vector<std::string>(argv + std::min(argc, 1), argv + argc));
}

bool Program::parse(const std::vector<std::string>& args) {
    refuse_single_dash_words(app_, args);
    // CLI11 takes the arguments last first.
    std::vector<std::string> reversed(args.rbegin(), args.rend());
    try {
        app_.parse(reversed);
    } catch (const CLI::CallForHelp&) {
        std::fputs(help().c_str(), stdout);
        return false;
    } catch (const CLI::CallForVersion& e) {
        std::printf("%s\n", e.what());
        return false;
    } catch (const CLI::ExtrasError&) {
        throw std::invalid_argument(leftover_message(app_, app_.remaining()));
    } catch (const CLI::ParseError& e) {
        throw as_invalid_argument(e);
    }
    return true;
}

std::string Program::help() const {
    return app_.help();
}

CLI::Option* repeatable(Program& cli, const std::string& name, std::vector<std::string>& field,
                        const std::string& value_name, const std::string& help) {
    return cli.app()
        .add_option("--" + name, field, help)
        ->type_name(value_name)
        ->allow_extra_args(false)  // `--strokes a.json FILE`: FILE stays the positional
        ->default_str("");
}

CLI::Option* word(Program& cli, const std::string& name, const std::vector<std::string>& words,
                  const std::string& current, std::function<void(const std::string&)> set,
                  const std::string& help) {
    return cli.app()
        .add_option_function<std::string>("--" + name, std::move(set), help)
        ->check(CLI::IsMember(words).description(""))  // the words are the value's name
        ->type_name(CLI::detail::join(words, "|"))
        ->default_str(current);
}

CLI::Option* parsed(Program& cli, const std::string& name, const std::string& value_name,
                    std::function<void(const std::string&)> set, const std::string& help) {
    return cli.app()
        .add_option_function<std::string>("--" + name, std::move(set), help)
        ->type_name(value_name);
}

CLI::Option* flag(Program& cli, const std::string& name, bool& field, const std::string& help) {
    return cli.app().add_flag("--" + name, field, help)->default_str("");
}

namespace {

// A check of the number in a flag's text; `refusal` says what it must be.
CLI::Validator number_check(std::function<bool(double)> fits, std::string refusal) {
    return CLI::Validator(
        [fits = std::move(fits), refusal = std::move(refusal)](std::string& text) {
            try {
                std::size_t used = 0;
                const double v = std::stod(text, &used);
                if (used == text.size()) return fits(v) ? std::string() : refusal + ", got " + text;
            } catch (const std::exception&) {
            }
            return "expects a number, got '" + text + "'";
        },
        "");
}

}  // namespace

CLI::Validator positive() {
    return number_check([](double v) { return v > 0; }, "must be positive");
}

CLI::Validator at_least(double min) {
    return number_check([min](double v) { return v >= min; },
                        "must be at least " + CLI::detail::to_string(min));
}

std::vector<std::string> nearest_flags(const CLI::App& app, const std::string& unknown) {
    const std::string name = without_dashes_or_value(unknown);
    // Within a third of the name's letters (at least 2): "--strokez", not "--a" for "--b".
    const std::size_t near_enough = std::max<std::size_t>(2, name.size() / 3);
    std::size_t best = near_enough + 1;
    std::vector<std::string> out;
    for (const CLI::Option* opt : app.get_options({}))
        for (const std::string& known : opt->get_lnames()) {
            const std::size_t d = edit_distance(name, known);
            if (d > best) continue;
            if (d < best) out.clear();
            best = d;
            out.push_back("--" + known);
        }
    return out;
}

}  // namespace volpaint::cli
