#pragma once
// An enum's names kept as one table, so that writing a value and reading it back agree and a new
// value is one line. Lookups are linear: tables hold a few entries and none sit in a hot loop.
#include <cstddef>
#include <optional>
#include <string>
#include <string_view>

namespace volpaint {

template <class E>
struct EnumName {
    E value;
    std::string_view name;
};

// The name of `value`, or `fallback` for a value the table lacks (e.g. one cast from a wire
// number).
template <class E, std::size_t N>
std::string name_of(const EnumName<E> (&names)[N], E value, std::string_view fallback = "unknown") {
    for (const EnumName<E>& n : names)
        if (n.value == value) return std::string(n.name);
    return std::string(fallback);
}

// The value called `name`, or nothing.
template <class E, std::size_t N>
std::optional<E> value_named(const EnumName<E> (&names)[N], std::string_view name) {
    for (const EnumName<E>& n : names)
        if (n.name == name) return n.value;
    return std::nullopt;
}

// "a, b or c": the names, for an error message that says what is accepted.
template <class E, std::size_t N>
std::string names_listed(const EnumName<E> (&names)[N]) {
    std::string out;
    for (std::size_t i = 0; i < N; ++i) {
        if (i > 0) out += i + 1 == N ? " or " : ", ";
        out += names[i].name;
    }
    return out;
}

}  // namespace volpaint
