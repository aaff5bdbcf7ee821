#include "common/base/command_line.h"

#include <algorithm>
#include <cstdio>
#include <sstream>
#include <stdexcept>

#include "common/base/version.h"

namespace volpaint {

CommandLine::CommandLine(std::string program, std::string summary)
    : program_(std::move(program)), summary_(std::move(summary)) {
    flag("help", "show this help and exit");
    flag("version", "print the version and exit");
}

void CommandLine::option(const std::string& name, const std::string& value_name,
                         const std::string& help, std::optional<std::string> default_value,
                         bool repeatable) {
    order_.push_back(name);
    specs_[name] = Spec{value_name, help, std::move(default_value), true, repeatable};
}

void CommandLine::option_with_values(const std::string& name, int count,
                                     const std::string& value_names, const std::string& help,
                                     bool repeatable) {
    order_.push_back(name);
    specs_[name] = Spec{value_names, help, std::nullopt, true, repeatable, count};
}

void CommandLine::positional(const std::string& name, const std::string& help) {
    positional_ = name;
    Spec spec{name, help, std::nullopt};
    spec.positional = true;
    specs_[name] = spec;
}

void CommandLine::flag(const std::string& name, const std::string& help) {
    order_.push_back(name);
    specs_[name] = Spec{"", help, std::nullopt, false, false};
}

const CommandLine::Spec& CommandLine::spec_of(const std::string& name) const {
    const auto it = specs_.find(name);
    if (it == specs_.end())
        throw std::invalid_argument("unknown option --" + name + " (see --help)");
    return it->second;
}

bool CommandLine::parse(int argc, const char* const* argv) {
    return parse(std::vector<std::string>(argv + std::min(argc, 1), argv + argc));
}

bool CommandLine::parse(const std::vector<std::string>& args) {
    const std::size_t n = args.size();
    for (std::size_t i = 0; i < n; ++i) {
        std::string arg = args[i] == "-h" ? "--help" : args[i];
        if (arg.rfind("--", 0) != 0) {
            if (positional_.empty() || values_.contains(positional_))
                throw std::invalid_argument("unexpected argument '" + arg + "' (see --help)");
            values_[positional_] = {arg};
            continue;
        }
        arg = arg.substr(2);
        std::optional<std::string> inline_value;
        if (const auto eq = arg.find('='); eq != std::string::npos) {
            inline_value = arg.substr(eq + 1);
            arg = arg.substr(0, eq);
        }
        const Spec& spec = spec_of(arg);
        if (spec.positional)
            throw std::invalid_argument("unknown option --" + arg + " (see --help)");
        if (!spec.takes_value) {
            if (inline_value) throw std::invalid_argument("--" + arg + " takes no value");
            values_[arg] = {"1"};
            continue;
        }
        auto& slot = values_[arg];
        if (!spec.repeatable) slot.clear();
        if (spec.count > 1) {
            if (inline_value || i + spec.count >= n)
                throw std::invalid_argument("--" + arg + " needs " + std::to_string(spec.count) +
                                            " values: " + spec.value_name);
            for (int k = 0; k < spec.count; ++k) slot.push_back(args[++i]);
            continue;
        }
        if (!inline_value) {
            if (i + 1 >= n) throw std::invalid_argument("--" + arg + " needs a value");
            inline_value = args[++i];
        }
        slot.push_back(*inline_value);
    }
    if (has("help")) {
        std::fputs(help().c_str(), stdout);
        return false;
    }
    if (has("version")) {
        std::printf("%s %s\n", program_.c_str(), version_text().c_str());
        return false;
    }
    return true;
}

bool CommandLine::has(const std::string& name) const {
    spec_of(name);
    return values_.contains(name);
}

std::string CommandLine::get(const std::string& name) const {
    const Spec& spec = spec_of(name);
    if (const auto it = values_.find(name); it != values_.end()) return it->second.back();
    if (spec.default_value) return *spec.default_value;
    throw std::invalid_argument("--" + name + " is required");
}

std::vector<std::string> CommandLine::get_all(const std::string& name) const {
    spec_of(name);
    const auto it = values_.find(name);
    return it == values_.end() ? std::vector<std::string>{} : it->second;
}

double CommandLine::get_double(const std::string& name) const {
    const std::string text = get(name);
    try {
        std::size_t used = 0;
        const double v = std::stod(text, &used);
        if (used == text.size()) return v;
    } catch (const std::exception&) {
    }
    throw std::invalid_argument("--" + name + " expects a number, got '" + text + "'");
}

int CommandLine::get_int(const std::string& name) const {
    const double v = get_double(name);
    if (v != static_cast<int>(v))
        throw std::invalid_argument("--" + name + " expects an integer, got '" + get(name) + "'");
    return static_cast<int>(v);
}

std::string CommandLine::help() const {
    std::ostringstream out;
    // "Usage:" as GNU programs spell it: help2man makes the man page's SYNOPSIS from that line.
    out << "Usage: " << program_ << (positional_.empty() ? "" : " " + positional_) << " [options]\n"
        << summary_ << "\n\n";
    if (!positional_.empty())
        out << "  " << positional_ << ": " << specs_.at(positional_).help << "\n\n";
    out << "Options:\n";
    for (const auto& name : order_) {
        const Spec& s = specs_.at(name);
        std::string left = "--" + name + (s.takes_value ? " " + s.value_name : "");
        out << "  " << left;
        for (std::size_t i = left.size(); i < 28; ++i) out << ' ';
        out << ' ' << s.help;
        if (s.default_value) out << " (default: " << *s.default_value << ")";
        if (s.repeatable) out << " (repeatable)";
        out << '\n';
    }
    return out.str();
}

}  // namespace volpaint
